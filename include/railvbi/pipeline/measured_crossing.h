#ifndef RAILVBI_PIPELINE_MEASURED_CROSSING_H_
#define RAILVBI_PIPELINE_MEASURED_CROSSING_H_

#include <string>

#include "railvbi/io/config.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// A crossing read from a measurements file for `filter`, `smooth` and `calibrate`, with the
// noise of its car-body channels (ResolveMeasurementNoise).
struct MeasuredCrossing {
  Crossing crossing;
  MeasurementNoise noise;
  bool simulated = false;  // a covariance was recorded beside it (a simulation's folder)
  std::string note;        // what was done to it (resampled), or ""
};

// Reads `path` (ReadCrossingCsv), shifts its positions by measurement.bridge_start_x_m and
// divides positions, speeds and accelerations by measurement.odometer_scale, and
// checks that the train moves forwards (v_mps > 0 at every sample) and that the crossing covers
// the bridge: the front axle at or before its start at the first sample and the rear axle at or
// beyond its end at the last (within one sample's travel). The noise is resolved on the samples
// as recorded; then irregular time stamps are resampled onto the median step by linear
// interpolation (the note says so). Throws InputError naming the file, the data row or the
// positions, what was expected and what was found.
MeasuredCrossing LoadMeasuredCrossing(const Config& config, const std::string& path);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_MEASURED_CROSSING_H_
