#ifndef RAILVBI_CALIBRATE_SMOOTHER_GRID_H_
#define RAILVBI_CALIBRATE_SMOOTHER_GRID_H_

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "railvbi/calibrate/crossing_input.h"
#include "railvbi/calibrate/profile_grid.h"
#include "railvbi/calibrate/smoother_options.h"
#include "railvbi/model/vbi_model.h"

namespace railvbi {

// The profile's grid of a smoother or calibrator over these crossings: it covers every axle's
// path. Throws InputError for invalid options or no crossing.
ProfileGrid SmootherGrid(const VbiModel& nominal, const std::vector<CrossingInput>& crossings,
                         const SmootherOptions& options);
// The profile's initial guess on `grid`: at each knot the mean of the starts that reach it (held
// at the ends beyond every start's range).
Eigen::VectorXd StartCoefficients(const ProfileGrid& grid,
                                  const std::vector<CrossingInput>& crossings);
// The gauge's targets (GaugeResidual): the mean and the least-squares slope over the knot index
// of the coefficients `c`.
std::pair<double, double> GaugeTargets(const Eigen::VectorXd& c);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_SMOOTHER_GRID_H_
