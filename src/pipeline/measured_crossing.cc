#include "railvbi/pipeline/measured_crossing.h"

#include <algorithm>
#include <cstdio>

#include "railvbi/core/input_error.h"
#include "railvbi/io/crossing_csv.h"
#include "railvbi/io/estimate_files.h"

namespace railvbi {
namespace {

std::string Metres(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g m", x);
  return buffer;
}

}  // namespace

MeasuredCrossing LoadMeasuredCrossing(const Config& config, const std::string& path) {
  MeasuredCrossing out;
  Crossing& c = out.crossing;
  c = ReadCrossingCsv(path, config.run.start_x_m);
  c.x_front_m.array() -= config.measurement.bridge_start_x_m;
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
  out.noise = ResolveMeasurementNoise(config, recorded, c, path);
  return out;
}

}  // namespace railvbi
