#include "railvbi/pipeline/measured_crossing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "railvbi/core/input_error.h"
#include "railvbi/core/interpolation.h"
#include "railvbi/io/crossing_csv.h"
#include "railvbi/io/estimate_files.h"

namespace railvbi {
namespace {

std::string Metres(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g m", x);
  return buffer;
}

// The median of the steps between samples.
double MedianStep(const Eigen::VectorXd& t) {
  std::vector<double> steps(static_cast<size_t>(t.size() - 1));
  for (Eigen::Index i = 1; i < t.size(); ++i) steps[static_cast<size_t>(i - 1)] = t(i) - t(i - 1);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

// Irregular time stamps (a step off the median by more than 1e-6 of it): every channel onto
// t_0 + k dt, dt the median step, by linear interpolation. Returns what was done, or "".
std::string ResampleUniformly(Crossing* c) {
  const Eigen::VectorXd& t = c->t_s;
  const double dt = MedianStep(t);
  double worst = 0.0;
  for (Eigen::Index i = 1; i < t.size(); ++i)
    worst = std::max(worst, std::abs(t(i) - t(i - 1) - dt));
  if (worst <= 1e-6 * dt) return "";
  const Eigen::Index n = static_cast<Eigen::Index>(std::floor((t(t.size() - 1) - t(0)) / dt)) + 1;
  const Eigen::VectorXd uniform = t(0) + dt * Eigen::VectorXd::LinSpaced(n, 0.0, n - 1.0).array();
  const auto onto = [&](const Eigen::VectorXd& y) {
    return y.size() == t.size() ? InterpolateLinear(t, y, uniform, OutsideRange::kHoldEnds)
                                : Eigen::VectorXd(y);
  };
  Crossing r;
  r.t_s = uniform;
  r.x_front_m = onto(c->x_front_m);
  r.v_mps = onto(c->v_mps);
  r.a_mps2 = onto(c->a_mps2);
  r.yc_dd_mps2 = onto(c->yc_dd_mps2);
  r.theta_dd_radps2 = onto(c->theta_dd_radps2);
  r.wheel_f_dd_mps2 = onto(c->wheel_f_dd_mps2);
  r.wheel_r_dd_mps2 = onto(c->wheel_r_dd_mps2);
  r.stroke_f_m = onto(c->stroke_f_m);
  r.stroke_r_m = onto(c->stroke_r_m);
  char note[256];
  std::snprintf(note, sizeof(note),
                "irregular time stamps (steps up to %.3g s off the median %.4g s): every channel "
                "linearly interpolated onto %ld samples %.4g s apart",
                worst, dt, static_cast<long>(n), dt);
  *c = std::move(r);
  return note;
}

}  // namespace

MeasuredCrossing LoadMeasuredCrossing(const Config& config, const std::string& path) {
  MeasuredCrossing out;
  Crossing& c = out.crossing;
  c = ReadCrossingCsv(path, config.run.start_x_m, config.measurement.columns);
  const double scale = config.measurement.odometer_scale;
  c.x_front_m = (c.x_front_m.array() - config.measurement.bridge_start_x_m) / scale;
  c.v_mps /= scale;
  c.a_mps2 /= scale;
  const Eigen::Index n = c.t_s.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(c.v_mps(i) > 0.0)) {
      throw InputError(path + ": data row " + std::to_string(i + 1) +
                       ": expected the train moving forwards (v_mps > 0, from the column or "
                       "from x_front_m), found " +
                       std::to_string(c.v_mps(i)) + " m/s");
    }
  }
  double step = 0.0;  // the largest travel between two samples
  for (Eigen::Index i = 1; i < n; ++i) step = std::max(step, c.x_front_m(i) - c.x_front_m(i - 1));
  const double length = config.bridge.length_m(), spacing = config.vehicle.axle_spacing_m();
  const double first = c.x_front_m(0), last = c.x_front_m(n - 1);
  if (first > step || last - spacing < length - step) {
    throw InputError(path +
                     ": expected the crossing to cover the bridge (the front axle at or before its "
                     "start, 0 m, at the first sample; the rear axle, " +
                     Metres(spacing) + " behind it, at or beyond its end, " + Metres(length) +
                     ", at the last), found the front axle from " + Metres(first) + " to " +
                     Metres(last) + " (bridge coordinates; measurement.bridge_start_x_m " +
                     Metres(config.measurement.bridge_start_x_m) + " in the file's)");
  }
  const auto recorded = ReadRecordedMeasurementCovariance(path);
  out.simulated = recorded.has_value();
  // The noise from the samples as recorded: interpolation averages neighbours and would hide it.
  out.noise = ResolveMeasurementNoise(config, recorded, c, path);
  out.note = ResampleUniformly(&c);
  return out;
}

}  // namespace railvbi
