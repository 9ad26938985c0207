#include "railvbi/calibrate/smoother_grid.h"

#include <algorithm>
#include <limits>
#include <string>

#include "railvbi/core/input_error.h"
#include "railvbi/core/interpolation.h"

namespace railvbi {

ProfileGrid SmootherGrid(const VbiModel& nominal, const std::vector<CrossingInput>& crossings,
                         const SmootherOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (crossings.empty()) throw InputError("smoother: no crossing to smooth");
  const double spacing_m = options.grid_spacing_m;
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -x_min;
  for (const CrossingInput& c : crossings) {
    x_min = std::min(x_min, c.crossing->x_front_m.minCoeff() - nominal.vehicle().axle_spacing_m());
    x_max = std::max(x_max, c.crossing->x_front_m.maxCoeff());
  }
  return ProfileGrid(x_min, x_max, spacing_m);
}

Eigen::VectorXd StartCoefficients(const ProfileGrid& grid,
                                  const std::vector<CrossingInput>& crossings) {
  const int knots = grid.num_knots();
  Eigen::VectorXd knot_x(knots), sum = Eigen::VectorXd::Zero(knots), count = sum;
  for (int i = 0; i < knots; ++i) knot_x(i) = grid.knot_x(i);
  for (const CrossingInput& c : crossings) {
    const Eigen::VectorXd& x = c.start.profile_x_m;
    const Eigen::VectorXd R =
        InterpolateLinear(x, c.start.profile_R_m, knot_x, OutsideRange::kHoldEnds);
    for (int i = 0; i < knots; ++i) {
      if (knot_x(i) >= x(0) && knot_x(i) <= x(x.size() - 1)) sum(i) += R(i), count(i) += 1.0;
    }
  }
  Eigen::VectorXd coefficients =
      InterpolateLinear(crossings.front().start.profile_x_m, crossings.front().start.profile_R_m,
                        knot_x, OutsideRange::kHoldEnds);
  for (int i = 0; i < knots; ++i) {
    if (count(i) > 0.0) coefficients(i) = sum(i) / count(i);
  }
  return coefficients;
}

std::pair<double, double> GaugeTargets(const Eigen::VectorXd& c) {
  const Eigen::Index knots = c.size();
  const double mid = 0.5 * static_cast<double>(knots - 1);
  double slope = 0.0, s2 = 0.0;
  for (Eigen::Index i = 0; i < knots; ++i) {
    slope += (static_cast<double>(i) - mid) * c(i);
    s2 += (static_cast<double>(i) - mid) * (static_cast<double>(i) - mid);
  }
  return {c.mean(), slope / s2};
}

}  // namespace railvbi
