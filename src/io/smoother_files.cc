#include "railvbi/io/smoother_files.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "railvbi/io/csv_writer.h"
#include "railvbi/io/json_text.h"

namespace railvbi {

std::vector<std::string> SmootherFileNames() { return {"profile.csv", "solver.json", "run.yaml"}; }

std::string ModelFitJson(const ModelFit& fit) {
  std::ostringstream out;
  out << "{";
  for (const ChannelFit& c : fit.channels) {
    out << JsonString(c.channel) << ": {\"samples\": " << c.samples
        << ", \"reduced_chi_square\": " << JsonNumber(c.reduced_chi_square)
        << ", \"ljung_box\": " << JsonNumber(c.ljung_box) << ", \"lags\": " << c.lags
        << ", \"ljung_box_p\": " << JsonNumber(c.ljung_box_p) << "}, ";
  }
  out << "\"verdict\": " << JsonString(fit.verdict) << ", \"reason\": " << JsonString(fit.reason)
      << "}";
  return out.str();
}

namespace {

// One ceres::Solve's record (CeresSolveRecord) as a JSON object.
std::string CeresSolveJson(const CeresSolveRecord& s) {
  std::ostringstream out;
  out << "{\"stage\": " << JsonString(s.stage)
      << ", \"termination_type\": " << JsonString(s.termination_type)
      << ", \"usable\": " << (s.usable ? "true" : "false")
      << ", \"message\": " << JsonString(s.message)
      << ", \"initial_cost\": " << JsonNumber(s.initial_cost)
      << ", \"final_cost\": " << JsonNumber(s.final_cost)
      << ", \"successful_steps\": " << s.successful_steps
      << ", \"unsuccessful_steps\": " << s.unsuccessful_steps
      << ", \"total_time_s\": " << JsonNumber(s.time.total_s)
      << ", \"minimizer_time_s\": " << JsonNumber(s.time.minimizer_s)
      << ", \"residual_evaluation_time_s\": " << JsonNumber(s.time.residual_evaluation_s)
      << ", \"jacobian_evaluation_time_s\": " << JsonNumber(s.time.jacobian_evaluation_s)
      << ", \"iterations\": [";
  for (size_t i = 0; i < s.iterations.size(); ++i) {
    const CeresSolveRecord::Iteration& it = s.iterations[i];
    out << (i ? ", " : "") << "{\"iteration\": " << it.iteration
        << ", \"cost\": " << JsonNumber(it.cost)
        << ", \"relative_decrease\": " << JsonNumber(it.relative_decrease)
        << ", \"trust_region_radius\": " << JsonNumber(it.trust_region_radius)
        << ", \"step_is_successful\": " << (it.step_is_successful ? "true" : "false")
        << ", \"time_s\": " << JsonNumber(it.time_s) << "}";
  }
  out << "]}";
  return out.str();
}

}  // namespace

std::string SolverJson(const SolverReport& r) {
  std::ostringstream out;
  out << "{\n"
      << "  \"termination\": " << JsonString(r.termination) << ",\n"
      << "  \"termination_type\": " << JsonString(r.termination) << ",\n"
      << "  \"usable\": " << (r.usable ? "true" : "false") << ",\n"
      << "  \"converged\": " << (r.converged ? "true" : "false") << ",\n"
      << "  \"parameters_held\": " << (r.linear ? "true" : "false") << ",\n"
      << "  \"iterations\": " << r.iterations << ",\n"
      << "  \"initial_cost\": " << JsonNumber(r.initial_cost) << ",\n"
      << "  \"final_cost\": " << JsonNumber(r.final_cost) << ",\n"
      << "  \"solve_time_s\": " << JsonNumber(r.solve_time_s) << ",\n"
      << "  \"covariance_time_s\": " << JsonNumber(r.covariance_time_s) << ",\n"
      << "  \"linear_solver\": " << JsonString(r.linear_solver) << ",\n"
      << "  \"num_parameters\": " << r.num_parameters << ",\n"
      << "  \"num_residuals\": " << r.num_residuals << ",\n";
  const auto sigma_json = [](const SolverReport::MeasurementSigma& m) {
    return "{\"yc_dd_mps2\": " + JsonNumber(m.sigma(0)) +
           ", \"theta_dd_radps2\": " + JsonNumber(m.sigma(1)) + "}";
  };
  if (!r.measurement_sigma.empty()) {
    // The first crossing's under the contract's names; every crossing's when there are several.
    out << "  \"measurement_sigma\": " << sigma_json(r.measurement_sigma.front()) << ",\n"
        << "  \"measurement_sigma_source\": " << JsonString(r.measurement_sigma.front().source)
        << ",\n";
    if (r.measurement_sigma.size() > 1) {
      out << "  \"crossings_measurement_sigma\": [";
      for (size_t i = 0; i < r.measurement_sigma.size(); ++i) {
        out << (i ? ", " : "") << "{\"sigma\": " << sigma_json(r.measurement_sigma[i])
            << ", \"source\": " << JsonString(r.measurement_sigma[i].source) << "}";
      }
      out << "],\n";
    }
  }
  out << "  \"missing_samples\": " << r.missing_samples << ",\n";
  if (const auto& o = r.odometer_scale) {
    out << "  \"odometer_scale\": {\"estimate\": " << JsonNumber(o->estimate)
        << ", \"curvature_std\": " << JsonNumber(o->std) << ", \"range\": [" << JsonNumber(o->range[0])
        << ", " << JsonNumber(o->range[1]) << "], \"calibrations\": " << o->calibrations
        << ", \"at_bound\": " << (o->at_bound ? "true" : "false") << "},\n";
  }
  if (std::isfinite(r.roughness_mean_square))
    out << "  \"roughness_mean_square\": " << JsonNumber(r.roughness_mean_square) << ",\n";
  if (r.downweighted_samples >= 0)
    out << "  \"downweighted_samples\": " << r.downweighted_samples << ",\n";
  if (r.model_fit) out << "  \"model_fit\": " << ModelFitJson(*r.model_fit) << ",\n";
  if (const auto& p = r.profile_prior) {
    out << "  \"profile_prior\": {\"shape\": \"german\", \"Or_radpm\": " << JsonNumber(p->Or_radpm)
        << ", \"Oc_radpm\": " << JsonNumber(p->Oc_radpm)
        << ", \"Av_m2radpm\": " << JsonNumber(p->Av_m2radpm)
        << ", \"at_bound\": " << (p->at_bound ? "true" : "false") << "},\n";
  }
  if (!r.solves.empty()) {
    out << "  \"ceres_solves\": [";
    for (size_t i = 0; i < r.solves.size(); ++i)
      out << (i ? ",\n    " : "\n    ") << CeresSolveJson(r.solves[i]);
    out << "\n  ],\n";
  }
  out << "  \"message\": " << JsonString(r.message) << "\n}\n";
  return out.str();
}

void WriteSmootherOutputs(const SmootherOutcome& o, const std::string& run_yaml,
                          OutputFolder* folder) {
  folder->Write("profile.csv", [&](std::ostream& out) {
    WriteCsv({{"x_m", o.x_m}, {"R_m", o.R_m}, {"R_std_m", o.R_std_m}}, out);
  });
  folder->Write("solver.json", [&](std::ostream& out) { out << SolverJson(o.report); });
  folder->Write("run.yaml", [&](std::ostream& out) { out << run_yaml; });
}

}  // namespace railvbi
