#include "railvbi/calibrate/theta_layout.h"

#include <algorithm>
#include <utility>

namespace railvbi {

std::string CalibratedParameter::Name() const {
  const std::string name = ModelParameterName(parameter);
  return crossing < 0 ? name : name + "[" + std::to_string(crossing + 1) + "]";
}

ThetaLayout::ThetaLayout(int num_crossings, std::vector<ModelParameter> per_crossing)
    : num_crossings_(num_crossings), per_crossing_(std::move(per_crossing)) {}

int ThetaLayout::size() const {
  return kNumModelParameters * (per_crossing_.empty() ? 1 : 1 + num_crossings_);
}

bool ThetaLayout::per_crossing(ModelParameter p) const {
  return std::find(per_crossing_.begin(), per_crossing_.end(), p) != per_crossing_.end();
}

int ThetaLayout::Index(ModelParameter p, int crossing) const {
  return per_crossing(p) ? kNumModelParameters * (1 + crossing) + p : p;
}

ParameterVector ThetaLayout::Effective(const double* theta, int crossing) const {
  ParameterVector effective;
  for (int p = 0; p < kNumModelParameters; ++p)
    effective(p) = theta[Index(static_cast<ModelParameter>(p), crossing)];
  return effective;
}

std::vector<CalibratedParameter> ThetaLayout::Free(
    const std::vector<ModelParameter>& calibrated) const {
  std::vector<CalibratedParameter> free;
  const auto is_calibrated = [&calibrated](int p) {
    return std::find(calibrated.begin(), calibrated.end(), p) != calibrated.end();
  };
  for (int p = 0; p < kNumModelParameters; ++p) {
    const auto parameter = static_cast<ModelParameter>(p);
    if (is_calibrated(p) && !per_crossing(parameter)) free.push_back({parameter, -1});
  }
  if (per_crossing_.empty()) return free;
  for (int c = 0; c < num_crossings_; ++c) {
    for (int p = 0; p < kNumModelParameters; ++p) {
      const auto parameter = static_cast<ModelParameter>(p);
      if (is_calibrated(p) && per_crossing(parameter)) free.push_back({parameter, c});
    }
  }
  return free;
}

}  // namespace railvbi
