#ifndef RAILVBI_EVALUATE_PARAMETER_FIGURE_H_
#define RAILVBI_EVALUATE_PARAMETER_FIGURE_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/evaluate/plot.h"

namespace railvbi {

// A calibration's parameters as the figure reads them: one entry per parameter in every
// vector, values in any unit as long as it is the same for estimate, std, nominal and truth.
struct CalibratedParameters {
  std::vector<std::string> names;
  std::vector<double> estimate;
  std::vector<double> estimate_std;            // standard deviation of the estimate (same unit)
  std::vector<double> nominal;                 // the prior's centre, where the calibration started
  std::optional<std::vector<double>> truth{};  // known for simulated data
  // Optional per parameter the profile-likelihood 95% interval [lower, upper] (same unit; a
  // NaN bound is not drawn): a second bar beside the 2-sigma one, where the cost is skewed.
  std::vector<std::array<double, 2>> interval95{};
};

// The figure of how good a calibration is, one column per parameter (column i at x = i + 1,
// named on the x axis): the estimate divided by the truth (by the nominal when the truth is
// unknown) with a 2-sigma error bar, the legend giving each as "k = 0.9949 ± 0.0161 (2σ)",
// the nominal and the truth marked by short horizontal lines, and the profile-likelihood 95%
// interval (when given) as a thinner dashed bar just right of it. With a truth a second panel
// shows (estimate - truth) / std against the +-2 sigma lines, since the bars can be small
// beside the nominal's offset. The title gives the parameter furthest from its truth, in
// percent and in sigmas (without a truth: the largest 2 sigma relative to its estimate).
// Throws InputError when there is no parameter, the vectors differ in length, a value is not
// finite, a std is negative, or an estimate, nominal or truth is not positive (they are
// physical parameters, and the figure divides by them).
Figure ParameterFigure(const CalibratedParameters& parameters);

}  // namespace railvbi

#endif  // RAILVBI_EVALUATE_PARAMETER_FIGURE_H_
