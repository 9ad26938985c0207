#include "railvbi/pipeline/measured_crossing.h"

#include <cmath>
#include <cstdio>

#include "railvbi/core/input_error.h"
#include "railvbi/io/crossing_csv.h"
#include "railvbi/io/estimate_files.h"
#include "railvbi/pipeline/uniform_resampling.h"

namespace railvbi {
namespace {

std::string Metres(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g m", x);
  return buffer;
}

std::string Seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g s", t);
  return buffer;
}

// Gaps are bad input unless measurement.allow_gaps, and then up to measurement.max_gap_s.
void CheckGaps(const std::string& path, const MeasurementOptions& m, const Resampling& r) {
  if (r.gaps.empty()) return;
  const SampleGap* longest = &r.gaps.front();
  for (const SampleGap& g : r.gaps)
    if (g.length_s > longest->length_s) longest = &g;
  char where[160];
  std::snprintf(where, sizeof(where), "%d lost samples (%.4g s) from t = %.6g s", longest->num_samples,
                longest->length_s, longest->t_start_s);
  if (!m.allow_gaps) {
    throw InputError(path + ": expected no gaps (NaN fields or a time step over 1.5x the median " +
                     Seconds(r.step_s) + "), found " + std::to_string(r.gaps.size()) +
                     " gap(s), the longest " + where +
                     " (set measurement.allow_gaps: true to leave them out of the measurements)");
  }
  if (longest->length_s > m.max_gap_s) {
    throw InputError(path + ": expected gaps of at most measurement.max_gap_s = " +
                     Seconds(m.max_gap_s) + ", found " + where);
  }
}

}  // namespace

MeasuredCrossing LoadMeasuredCrossing(const Config& config, const std::string& path) {
  MeasuredCrossing out;
  Crossing& c = out.crossing;
  const MeasurementOptions& m = config.measurement;
  c = ReadCrossingCsv(path, config.run.start_x_m, m.columns, m.allow_gaps, m.speed_window_s);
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
  const Resampling resampling = ResampleOntoEqualSteps(&c);
  CheckGaps(path, m, resampling);
  if (c.num_missing() == c.num_samples()) {
    throw InputError(path + ": expected car-body samples, found every one lost (NaN)");
  }
  out.note = resampling.Note();
  return out;
}

}  // namespace railvbi
