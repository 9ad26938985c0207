#ifndef RAILVBI_PIPELINE_UNIFORM_RESAMPLING_H_
#define RAILVBI_PIPELINE_UNIFORM_RESAMPLING_H_

#include <string>
#include <vector>

#include "railvbi/simulate/crossing.h"

namespace railvbi {

// A run of lost samples on the final grid.
struct SampleGap {
  int first_sample = 0;  // index on the final grid
  int num_samples = 0;
  double t_start_s = 0.0;  // time of the first lost sample
  double length_s = 0.0;   // num_samples x the step
};

struct Resampling {
  double step_s = 0.0;     // the median step between the file's samples
  bool resampled = false;  // the time stamps were irregular and were interpolated
  double worst_step_offset_s = 0.0;  // the largest |step - median step| outside gaps
  std::vector<SampleGap> gaps;
  int num_missing() const;
  double longest_gap_s() const;
  // What was done, for the outputs' notes ("" when nothing was).
  std::string Note() const;
};

// Puts a measured crossing on equal time steps and marks its lost samples (Crossing::missing).
// The step is the median of the file's steps. A sample is lost where a car-body channel is NaN,
// and the file has a gap where a step exceeds 1.5x the median one (a recorder that dropped
// records). Irregular stamps (a step off the median by more than 1e-6 of it) are resampled onto
// t_0 + k dt by linear interpolation, and a new sample whose interval touches a gap or a lost
// sample is lost. Lost samples get their channels' values interpolated across the gap, so that
// nothing downstream meets a NaN; the estimators leave them out of the measurements.
Resampling ResampleOntoEqualSteps(Crossing* crossing);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_UNIFORM_RESAMPLING_H_
