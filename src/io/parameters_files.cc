#include "railvbi/io/parameters_files.h"

#include <cstdio>
#include <sstream>

#include "railvbi/io/json_text.h"
#include "railvbi/io/smoother_files.h"

namespace railvbi {

std::vector<std::string> CalibrationFileNames() {
  return {"profile.csv", "parameters.json", "solver.json", "run.yaml", "plots/parameters.svg"};
}

std::string ParametersJson(const CalibrationOutcome& o,
                           const std::optional<ParameterVector>& truth) {
  std::ostringstream out;
  out << "{\n";
  if (o.smoother.report.model_fit)
    out << "  \"model_fit\": " << ModelFitJson(*o.smoother.report.model_fit) << ",\n";
  out << "  \"parameters\": [";
  if (o.report) {
    const ParameterReport& r = *o.report;
    for (size_t i = 0; i < r.calibrated.size(); ++i) {
      const ModelParameter p = r.calibrated[i].parameter;
      const double estimate = o.Estimate(r.calibrated[i]);
      out << (i ? "," : "") << "\n    {\"name\": " << JsonString(r.calibrated[i].Name())
          << ", \"nominal\": " << JsonNumber(o.nominal(p))
          << ", \"initial\": " << JsonNumber(o.nominal(p))
          << ", \"estimate\": " << JsonNumber(estimate)
          << ", \"std\": " << JsonNumber(estimate * r.theta_std(static_cast<Eigen::Index>(i)));
      if (truth) out << ", \"true\": " << JsonNumber((*truth)(p));
      if (!r.intervals.empty()) {
        const IntervalValues v = ValuesOf(r.intervals[i], estimate);
        out << ", \"lower68\": " << JsonNumber(v.lower68)
            << ", \"upper68\": " << JsonNumber(v.upper68)
            << ", \"lower95\": " << JsonNumber(v.lower95)
            << ", \"upper95\": " << JsonNumber(v.upper95) << ", \"profile_minima\": "
            << (r.intervals[i].another_minimum ? "\"more than one\"" : "\"one\"");
      }
      out << "}";
    }
    out << "\n  ],\n  \"correlation\": [";
    for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
      out << (i ? ", " : "") << "[";
      for (Eigen::Index j = 0; j < r.correlation.cols(); ++j) {
        out << (j ? ", " : "") << JsonNumber(r.correlation(i, j));
      }
      out << "]";
    }
    out << "],\n  \"identifiability\": {\n    \"directions\": [";
    for (size_t k = 0; k < r.directions.size(); ++k) {
      const IdentifiabilityDirection& d = r.directions[k];
      out << (k ? "," : "") << "\n      {\"std_over_prior\": " << JsonNumber(d.std)
          << ", \"determined\": " << (d.determined ? "true" : "false") << ", \"weights\": {";
      for (size_t i = 0; i < r.calibrated.size(); ++i) {
        out << (i ? ", " : "") << JsonString(r.calibrated[i].Name()) << ": "
            << JsonNumber(d.weights(static_cast<Eigen::Index>(i)));
      }
      out << "}}";
    }
    out << "\n    ],\n    \"warnings\": [";
    for (size_t k = 0; k < r.warnings.size(); ++k)
      out << (k ? ", " : "") << JsonString(r.warnings[k]);
    out << "],\n    \"verdict\": " << JsonString(r.verdict) << "\n  }\n}\n";
  } else {
    out << "],\n  \"correlation\": null,\n  \"identifiability\": null\n}\n";
  }
  return out.str();
}

std::string ParameterTable(const CalibrationOutcome& o,
                           const std::optional<ParameterVector>& truth) {
  if (!o.report) return "";
  const ParameterReport& r = *o.report;
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %12s %12s %10s", "parameter", "start", "estimate", "std");
  text += line;
  if (truth) {
    std::snprintf(line, sizeof line, " %12s %9s %11s", "true", "error", "error/std");
    text += line;
  }
  text += "\n";
  for (size_t i = 0; i < r.calibrated.size(); ++i) {
    const ModelParameter p = r.calibrated[i].parameter;
    const double estimate = o.Estimate(r.calibrated[i]);
    const double std = estimate * r.theta_std(static_cast<Eigen::Index>(i));
    std::snprintf(line, sizeof line, "%-9s %12.5g %12.5g %10.3g", r.calibrated[i].Name().c_str(),
                  o.nominal(p), estimate, std);
    text += line;
    if (truth) {
      const double t = (*truth)(p);
      std::snprintf(line, sizeof line, " %12.5g %+8.2f%% %+11.2f", t, 100.0 * (estimate / t - 1.0),
                    (estimate - t) / std);
      text += line;
    }
    text += "\n";
  }
  if (!r.intervals.empty()) {
    text += "profile-likelihood intervals (where the cost rises by 0.5 and 1.92):\n";
    for (size_t i = 0; i < r.calibrated.size(); ++i) {
      const IntervalValues v = ValuesOf(r.intervals[i], o.Estimate(r.calibrated[i]));
      std::snprintf(line, sizeof line, "%-9s 68%% [%.5g, %.5g]  95%% [%.5g, %.5g]%s\n",
                    r.calibrated[i].Name().c_str(), v.lower68, v.upper68, v.lower95, v.upper95,
                    r.intervals[i].another_minimum ? "  (more than one minimum)" : "");
      text += line;
    }
  }
  for (const std::string& w : r.warnings) text += "warning: " + w + "\n";
  text += "identifiability: " + r.verdict + "\n";
  if (!o.smoother.report.roughness_warning.empty())
    text += "warning: " + o.smoother.report.roughness_warning + "\n";
  if (const auto& fit = o.smoother.report.model_fit) {
    text += "model fit: " + fit->verdict;
    for (const ChannelFit& c : fit->channels) {
      std::snprintf(line, sizeof line, "%s%s reduced chi-square %.3f, Ljung-Box p %.2g",
                    &c == &fit->channels.front() ? " (" : "; ", c.channel.c_str(),
                    c.reduced_chi_square, c.ljung_box_p);
      text += line;
    }
    text += fit->channels.empty() ? "\n" : ")\n";
    if (!fit->reason.empty())
      text += "  inconsistent: " + fit->reason + " (docs/calibration.md, Model adequacy)\n";
  }
  return text;
}

}  // namespace railvbi
