#include "railvbi/pipeline/odometer_scale_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>

#include "railvbi/core/input_error.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/smoothing_inputs.h"

namespace railvbi {
namespace {

constexpr double kFirstStep = 0.005;
constexpr int kMaxCalibrations = 12;
// Where the search stops: a step of the scale below this. Finer is not worth a calibration: on
// datasets/recorder_200kmh the estimate is 0.16% off the truth (model error, not sampling).
constexpr double kTolerance = 3e-4;

// The parabola through three points (x increasing): its vertex and its second derivative.
struct Parabola {
  double vertex, curvature;
};
Parabola Through(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
  const double curvature = 2.0 * (d12 - d01) / (x2 - x0);
  // The slope is d01 at the midpoint of x0 and x1 and changes by `curvature` per unit of x.
  const double vertex = 0.5 * (x0 + x1) - d01 / curvature;
  return {vertex, curvature};
}

}  // namespace

SolverReport::OdometerScale SearchOdometerScale(
    const Config& config, const std::vector<std::string>& measurements,
    const std::vector<std::string>& init_dirs,
    const std::function<void(const std::string&)>& progress) {
  const std::vector<double>& range = config.measurement.odometer_scale_range;
  if (range.size() != 2) throw InputError("measurement.odometer_scale_range: expected [lo, hi]");
  const double lo = range[0], hi = range[1];
  std::map<double, double> cost;  // scale -> the calibration's minimum cost
  const auto evaluate = [&](double scale) {
    scale = std::clamp(scale, lo, hi);
    if (cost.count(scale)) return;
    Config c = config;
    c.measurement.odometer_scale = scale;
    c.calibration.profile_intervals = false;
    c.calibration.profile_std = false;
    const CalibrationOutcome outcome =
        RunCalibration(c, LoadSmoothingInputs(c, measurements, init_dirs));
    cost[scale] = outcome.smoother.report.final_cost;
    char line[160];
    std::snprintf(line, sizeof(line), "odometer scale %.5f: cost %.6g (%s)", scale, cost[scale],
                  outcome.smoother.report.termination.c_str());
    progress(line);
  };
  const double start = config.measurement.odometer_scale;
  for (double s : {start - kFirstStep, start, start + kFirstStep}) evaluate(s);
  // Outwards until the lowest cost has a higher one on either side (or the range ends).
  for (double step = 2 * kFirstStep; static_cast<int>(cost.size()) < kMaxCalibrations;
       step *= 2) {
    const auto best = std::min_element(cost.begin(), cost.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    if (best == cost.begin() && best->first > lo) {
      evaluate(best->first - step);
    } else if (std::next(best) == cost.end() && best->first < hi) {
      evaluate(best->first + step);
    } else {
      break;
    }
  }
  SolverReport::OdometerScale out;
  out.range[0] = lo;
  out.range[1] = hi;
  while (true) {
    const auto best = std::min_element(cost.begin(), cost.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    out.estimate = best->first;
    if (best == cost.begin() || std::next(best) == cost.end()) {
      out.at_bound = true;  // the range's edge, or every evaluation failed to bracket
      break;
    }
    const auto before = std::prev(best), after = std::next(best);
    const Parabola p = Through(before->first, before->second, best->first, best->second,
                               after->first, after->second);
    if (!(p.curvature > 0.0)) break;
    out.std = std::sqrt(1.0 / p.curvature);  // cost = 0.5 (s - s0)^2 / std^2
    const double next = std::clamp(p.vertex, before->first, after->first);
    if (std::abs(next - best->first) < kTolerance ||
        static_cast<int>(cost.size()) >= kMaxCalibrations || cost.count(next)) {
      out.estimate = next;
      break;
    }
    evaluate(next);
  }
  out.calibrations = static_cast<int>(cost.size());
  return out;
}

}  // namespace railvbi
