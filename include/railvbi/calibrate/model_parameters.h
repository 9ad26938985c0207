#ifndef RAILVBI_CALIBRATE_MODEL_PARAMETERS_H_
#define RAILVBI_CALIBRATE_MODEL_PARAMETERS_H_

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/model/vbi_model.h"

namespace railvbi {

// The parameters a calibrator can estimate, as log-multipliers theta of their nominal values
// (MODEL.md 9): value = nominal * exp(theta). `k` is both springs, `c` both dampers.
enum ModelParameter {
  kSpringK,
  kBodyMassMc,
  kModulusE,
  kDamperC,
  kDampingZeta,
  kBridgeMassMb,
  kPitchInertiaJc,
  kNumModelParameters
};
using ParameterVector = Eigen::Matrix<double, kNumModelParameters, 1>;

// The config name of a parameter (k, mc, E, c, zeta, mb, Jc).
const char* ModelParameterName(ModelParameter p);
// Every parameter's config name, in the enum's order: the one list of them.
std::vector<std::string> ModelParameterNames();
// The parameter of a config name; nothing for a name that is none.
std::optional<ModelParameter> ParameterNamed(const std::string& name);
// A vehicle's parameter (k, mc, c, Jc), which a crossing may have its own value of; the others
// are the bridge's, the same for every crossing.
bool IsVehicleParameter(ModelParameter p);

// How each VbiTerms group scales with theta: multiplier_g = exp(sum_p exponent(g, p) theta_p).
// Every group scales with one parameter, but for the bridge's modal damping 2 zeta omega M_n,
// which scales with zeta sqrt(E mb).
using GroupExponents = Eigen::Matrix<double, VbiTerms::kNumGroups, kNumModelParameters>;
const GroupExponents& TermGroupExponents();

VbiTerms::Multipliers GroupMultipliers(const ParameterVector& theta);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_MODEL_PARAMETERS_H_
