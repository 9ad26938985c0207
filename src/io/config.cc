#include "railvbi/io/config.h"

#include <algorithm>
#include <optional>
#include <sstream>
#include <utility>

#include "railvbi/core/nearest_name.h"
#include "railvbi/io/solver_options.h"

namespace railvbi {
namespace {

bool Done(const std::ostringstream& problems, std::string* why) {
  const std::string text = problems.str();
  if (why != nullptr) *why = text;
  return text.empty();
}

// Each name listed more than once in `names`, once, as a problem of `key`.
void CheckRepeated(const std::string& key, const std::vector<std::string>& names,
                   std::ostringstream* problems) {
  for (auto it = names.begin(); it != names.end(); ++it) {
    if (std::find(names.begin(), it, *it) == it && std::count(it, names.end(), *it) > 1)
      *problems << key << " lists '" << *it << "' more than once\n";
  }
}

}  // namespace

bool RunOptions::IsValid(std::string* why) const {
  std::ostringstream more;
  if (speed_table.empty() && !(speed_kmh > 0.0)) {
    more << "run.speed_kmh must be > 0, found " << speed_kmh << "\n";
  }
  for (const double v : speeds_kmh) {
    if (!(v > 0.0)) more << "run.speeds_kmh expected speeds > 0, found " << v << "\n";
  }
  if (!speeds_kmh.empty() && !speed_table.empty()) {
    more << "run.speeds_kmh and run.speed_table: expected one of them, found both\n";
  }
  if (!(time_step_s > 0.0)) more << "run.time_step_s must be > 0, found " << time_step_s << "\n";
  if (modes_per_span < 0) {
    more << "run.modes_per_span must be >= 1 (or 0 for twice the estimator's), found "
         << modes_per_span << "\n";
  }
  if (!(tail_s >= 0.0)) more << "run.tail_s must be >= 0, found " << tail_s << "\n";
  const std::vector<std::string> valid_stages = {"filter", "smoother", "calibrate"};
  for (const std::string& s : stages) {
    if (std::find(valid_stages.begin(), valid_stages.end(), s) == valid_stages.end()) {
      more << "run.stages expected names among filter, smoother, calibrate, found '" << s
           << "' (did you mean '" << NearestName(s, valid_stages) << "'?)\n";
    }
  }
  return Done(more, why);
}

bool MeasurementOptions::IsValid(std::string* why) const {
  std::ostringstream more;
  if (!(rate_hz > 0.0)) more << "measurement.rate_hz must be > 0, found " << rate_hz << "\n";
  if (!(noise_level >= 0.0)) {
    more << "measurement.noise_level must be >= 0, found " << noise_level << "\n";
  }
  if (!(odometer_scale > 0.5 && odometer_scale < 2.0)) {
    more << "measurement.odometer_scale: expected a ratio of measured to true distance in "
            "(0.5, 2), found "
         << odometer_scale << "\n";
  }
  const std::vector<double>& r = odometer_scale_range;
  if (!r.empty() && (r.size() != 2 || !(r[0] > 0.5 && r[0] < odometer_scale &&
                                         odometer_scale < r[1] && r[1] < 2.0))) {
    more << "measurement.odometer_scale_range expected [] or [lo, hi] with 0.5 < lo < "
            "odometer_scale ("
         << odometer_scale << ") < hi < 2, found a list of " << r.size() << "\n";
  }
  if (!(max_gap_s > 0.0)) more << "measurement.max_gap_s must be > 0, found " << max_gap_s << "\n";
  if (!(speed_window_s >= 0.0)) {
    more << "measurement.speed_window_s must be >= 0 (0: central differences), found "
         << speed_window_s << "\n";
  }
  return Done(more, why);
}

bool EstimatorOptions::IsValid(std::string* why) const {
  std::ostringstream more;
  if (modes_per_span < 1) {
    more << "estimator.modes_per_span must be >= 1, found " << modes_per_span << "\n";
  }
  const ParameterFactors& f = parameter_factors;
  for (const auto& [name, value] : std::vector<std::pair<const char*, double>>{
           {"k", f.k}, {"mc", f.mc}, {"E", f.E}, {"c", f.c}, {"zeta", f.zeta}, {"mb", f.mb}}) {
    if (!(value > 0.0)) {
      more << "estimator.parameter_factors." << name << " must be > 0, found " << value << "\n";
    }
  }
  if (!(f.kbs >= 0.0)) {
    more << "estimator.parameter_factors.kbs must be >= 0, found " << f.kbs << "\n";
  }
  return Done(more, why);
}

bool FilterConfig::IsValid(std::string* why) const {
  std::ostringstream more;
  const std::vector<std::string> valid_methods = {"vbi", "no_vbi", "inertial", "axlebox"};
  for (const std::string& m : methods) {
    if (std::find(valid_methods.begin(), valid_methods.end(), m) == valid_methods.end()) {
      more << "filter.methods expected names among vbi, no_vbi, inertial, axlebox, found '" << m
           << "' (did you mean '" << NearestName(m, valid_methods) << "'?)\n";
    }
  }
  const auto& sigma = measurement_sigma;
  if (!(sigma[0] >= 0.0 && sigma[1] >= 0.0) || ((sigma[0] > 0.0) != (sigma[1] > 0.0))) {
    more << "filter.measurement_sigma expected two values > 0, or [0, 0] for the covariance "
            "recorded in the measurements' run.yaml or else estimated from the data, found ["
         << sigma[0] << ", " << sigma[1] << "]\n";
  }
  if (sigma[0] > 0.0 && measurement_sigma_source == MeasurementSigmaSource::kEstimated) {
    more << "filter.measurement_sigma_source: expected auto when filter.measurement_sigma is "
            "given (the given one is used), found estimated\n";
  }
  if (!(baseline_highpass_wavelength_m > 0.0)) {
    more << "filter.baseline_highpass_wavelength_m must be > 0, found "
         << baseline_highpass_wavelength_m << "\n";
  }
  // The filter's own numbers (process noise, initial covariance); the covariance it is given
  // per crossing is checked where it is resolved.
  UnknownInputFilterOptions numbers = FilterOptionsOf(*this);
  std::string filter_why;
  if (!numbers.IsValid(&filter_why)) more << filter_why;
  return Done(more, why);
}

bool CalibrationConfig::IsValid(std::string* why) const {
  std::ostringstream more;
  const std::vector<std::string> names = ModelParameterNames();
  std::string all;
  for (const std::string& name : names) all += (all.empty() ? "" : ", ") + name;
  for (const std::string& name : parameters) {
    if (!ParameterNamed(name)) {
      more << "calibration.parameters expected names among " << all << ", found '" << name
           << "' (did you mean '" << NearestName(name, names) << "'?)\n";
    }
  }
  CheckRepeated("calibration.parameters", parameters, &more);
  std::vector<std::string> vehicle_names;
  for (const std::string& name : names)
    if (IsVehicleParameter(*ParameterNamed(name))) vehicle_names.push_back(name);
  std::string vehicle_list;
  for (const std::string& v : vehicle_names) vehicle_list += (vehicle_list.empty() ? "" : ", ") + v;
  for (const std::string& name : per_crossing) {
    if (std::find(vehicle_names.begin(), vehicle_names.end(), name) == vehicle_names.end()) {
      more << "calibration.per_crossing expected vehicle parameters among " << vehicle_list
           << " (the bridge is the same for every crossing), found '" << name << "'\n";
    } else if (std::find(parameters.begin(), parameters.end(), name) == parameters.end()) {
      more << "calibration.per_crossing lists '" << name
           << "', which calibration.parameters does not (only a calibrated parameter can "
              "differ between crossings)\n";
    }
  }
  CheckRepeated("calibration.per_crossing", per_crossing, &more);
  if (!(measured_huber_scale >= 0.0)) {
    more << "calibration.measured_huber_scale must be >= 0 (0: no robust loss), found "
         << measured_huber_scale << "\n";
  }
  if (formulation != "strong") {
    more << "calibration.formulation expected strong (the weak formulation was retired: "
            "docs/calibration.md, Formulation history), found '"
         << formulation << "'\n";
  }
  if (max_reweightings < 1) {
    more << "calibration.max_reweightings must be >= 1, found " << max_reweightings << "\n";
  }
  if (substeps < 1 || substeps > 16) {
    more << "calibration.substeps expected 1 to 16, found " << substeps << "\n";
  }
  if (modes_per_span < 0) {
    more << "calibration.modes_per_span must be >= 0 (0: the estimator's), found "
         << modes_per_span << "\n";
  }
  if (coarse_modes_per_span < 0) {
    more << "calibration.coarse_modes_per_span must be >= 0 (0: no coarse stage), found "
         << coarse_modes_per_span << "\n";
  }
  // The smoother's own rules on its numbers and on the parameters, once the names are sound
  // (the names' problems above say it better).
  if (more.str().empty()) {
    std::string solver_why;
    if (!SmootherOptionsOf(*this).IsValid(&solver_why)) more << solver_why;
    if (more.str().empty() && !solver.IsValid(&solver_why))
      more << ParameterSolverKey(solver_why) << " invalid (Ceres: " << solver_why << ")\n";
  }
  return Done(more, why);
}

bool EvaluateOptions::IsValid(std::string* why) const {
  std::ostringstream more;
  if (!range_m.empty() && (range_m.size() != 2 || !(range_m[1] > range_m[0]))) {
    more << "evaluate.range_m expected [] or [x0, x1] with x1 > x0, found a list of "
         << range_m.size() << "\n";
  }
  if (!(shortest_wavelength_m > 0.0)) {
    more << "evaluate.shortest_wavelength_m must be > 0, found " << shortest_wavelength_m << "\n";
  }
  if (!(grid_spacing_m > 0.0)) {
    more << "evaluate.grid_spacing_m must be > 0, found " << grid_spacing_m << "\n";
  }
  return Done(more, why);
}

bool OutputOptions::IsValid(std::string* why) const {
  std::ostringstream more;
  if (!(profile_spacing_m > 0.0)) {
    more << "output.profile_spacing_m must be > 0, found " << profile_spacing_m << "\n";
  }
  return Done(more, why);
}

}  // namespace railvbi
