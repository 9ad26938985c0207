#include "railvbi/calibrate/model_parameters.h"

namespace railvbi {

const char* ModelParameterName(ModelParameter p) {
  static const char* const kNames[kNumModelParameters] = {"k", "mc", "E", "c", "zeta", "mb", "Jc"};
  return kNames[p];
}

std::vector<std::string> ModelParameterNames() {
  std::vector<std::string> names;
  for (int p = 0; p < kNumModelParameters; ++p)
    names.push_back(ModelParameterName(static_cast<ModelParameter>(p)));
  return names;
}

std::optional<ModelParameter> ParameterNamed(const std::string& name) {
  for (int p = 0; p < kNumModelParameters; ++p)
    if (name == ModelParameterName(static_cast<ModelParameter>(p)))
      return static_cast<ModelParameter>(p);
  return std::nullopt;
}

bool IsVehicleParameter(ModelParameter p) {
  return p == kSpringK || p == kBodyMassMc || p == kDamperC || p == kPitchInertiaJc;
}

const GroupExponents& TermGroupExponents() {
  static const GroupExponents exponents = [] {
    GroupExponents a = GroupExponents::Zero();
    a(VbiTerms::kBodyMass, kBodyMassMc) = 1.0;
    a(VbiTerms::kBodyInertia, kPitchInertiaJc) = 1.0;
    a(VbiTerms::kSprings, kSpringK) = 1.0;
    a(VbiTerms::kDampers, kDamperC) = 1.0;
    a(VbiTerms::kBridgeMass, kBridgeMassMb) = 1.0;
    a(VbiTerms::kBridgeStiffness, kModulusE) = 1.0;
    a(VbiTerms::kBridgeDamping, kDampingZeta) = 1.0;
    a(VbiTerms::kBridgeDamping, kModulusE) = 0.5;
    a(VbiTerms::kBridgeDamping, kBridgeMassMb) = 0.5;
    return a;
  }();
  return exponents;
}

VbiTerms::Multipliers GroupMultipliers(const ParameterVector& theta) {
  return (TermGroupExponents() * theta).array().exp();
}

}  // namespace railvbi
