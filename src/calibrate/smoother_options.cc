#include "railvbi/calibrate/smoother_options.h"

#include <algorithm>
#include <sstream>

namespace railvbi {

bool SmootherOptions::IsValid(std::string* why) const {
  std::ostringstream problems;
  const auto positive = [&problems](const char* name, double value) {
    if (!(value > 0.0))
      problems << "calibration." << name << " must be > 0, found " << value << "\n";
  };
  positive("grid_spacing_m", grid_spacing_m);
  positive("roughness_sigma_m", roughness_sigma_m);
  positive("gauge_sigma_m", gauge_sigma_m);
  positive("initial_bridge_sigma_m", initial_bridge_sigma_m);
  if (num_threads < 0)
    problems << "calibration.threads must be >= 0 (0: the hardware's), found " << num_threads
             << "\n";
  for (int p = 0; p < kNumModelParameters; ++p) {
    if (!(prior_sigma(p) > 0.0)) {
      problems << "calibration.prior_sigma." << ModelParameterName(static_cast<ModelParameter>(p))
               << " must be > 0, found " << prior_sigma(p) << "\n";
    }
  }
  if (!(huber_scale >= 0.0))
    problems << "calibration.huber_scale must be >= 0 (0: no robust loss), found " << huber_scale
             << "\n";
  if (substeps < 1) problems << "calibration.substeps must be >= 1, found " << substeps << "\n";
  for (size_t i = 0; i < calibrated.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (calibrated[i] == calibrated[j]) {
        problems << "calibration.parameters: '" << ModelParameterName(calibrated[i])
                 << "' is listed twice\n";
      }
    }
  }
  for (ModelParameter p : per_crossing) {
    if (!IsVehicleParameter(p)) {
      problems << "calibration.per_crossing: '" << ModelParameterName(p)
               << "' is not a vehicle parameter\n";
    } else if (std::find(calibrated.begin(), calibrated.end(), p) == calibrated.end()) {
      problems << "calibration.per_crossing: '" << ModelParameterName(p)
               << "' is not among the calibrated parameters\n";
    }
  }
  const std::string text = problems.str();
  if (why != nullptr) *why = text;
  return text.empty();
}

}  // namespace railvbi
