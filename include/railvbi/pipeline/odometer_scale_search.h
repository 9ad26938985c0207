#ifndef RAILVBI_PIPELINE_ODOMETER_SCALE_SEARCH_H_
#define RAILVBI_PIPELINE_ODOMETER_SCALE_SEARCH_H_

#include <functional>
#include <string>
#include <vector>

#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/io/config.h"

namespace railvbi {

// measurement.odometer_scale estimated from the data: the scale whose calibration fits best.
// A distance error is a speed error, which the car body and the bridge feel (1% of it moves E
// by about 3%), so the calibration's minimum cost, as a function of the scale, has a clear
// minimum: a profile likelihood in the scale. Searched within measurement.odometer_scale_range
// by successive parabolic interpolation (from the given scale and +-0.5% about it, bracketing
// outwards when the lowest point is at an edge), each point a full calibration (filters,
// coarse and fine stages) without its intervals and covariances, until a step moves the
// scale by less than 3e-4. `std` is the last parabola's (where the cost rises by 0.5): the
// sampling error alone, which on datasets/recorder_200kmh is 6x smaller than the error found
// (model error), so it is not reported as the estimate's std. `progress` gets a line per
// calibration.
SolverReport::OdometerScale SearchOdometerScale(
    const Config& config, const std::vector<std::string>& measurements,
    const std::vector<std::string>& init_dirs,
    const std::function<void(const std::string&)>& progress);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_ODOMETER_SCALE_SEARCH_H_
