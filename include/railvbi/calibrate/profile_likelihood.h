#ifndef RAILVBI_CALIBRATE_PROFILE_LIKELIHOOD_H_
#define RAILVBI_CALIBRATE_PROFILE_LIKELIHOOD_H_

#include <functional>
#include <optional>

namespace railvbi {

// A parameter's profile-likelihood intervals, as offsets from its estimate (in the units the
// scan was given): where the cost, minimized over every other unknown, has risen by 0.5 (68%)
// and by 1.92 (95%) on either side, as lmfit's conf_interval and R's profile() for nls find them.
// A bound the scan did not reach is NaN.
struct LikelihoodInterval {
  double lower68 = 0.0, upper68 = 0.0, lower95 = 0.0, upper95 = 0.0;
  // The scan met a cost below the estimate's, or a dip beyond a rise: the cost has more than
  // one minimum in this parameter, and the intervals above describe only the estimate's basin.
  bool another_minimum = false;
  double another_minimum_offset = 0.0;  // where the scan saw it
  int evaluations = 0;
};

struct ProfileScanOptions {
  double step_in_std = 1.0;  // the scan's step, in the Gauss-Newton std
  int max_steps = 6;         // per side: a bound beyond max_steps * step_in_std stds is NaN
};

// Scans `rise(offset)` (the profiled cost at the estimate + offset minus the cost at the
// estimate; nothing when it cannot be evaluated) outwards on both sides in steps of the
// Gauss-Newton `std`, until the signed root deviance sqrt(2 rise) passes 1.96, and places each
// bound by linear interpolation of the root deviance (exact for a quadratic cost). Points on a
// side are evaluated in order (each side's scan stops early); the two sides are independent, so
// a caller may run them concurrently by passing `side` = +1 or -1 (0: both).
LikelihoodInterval ScanProfileLikelihood(const std::function<std::optional<double>(double)>& rise,
                                         double std, const ProfileScanOptions& options = {},
                                         int side = 0);

// The union of two one-sided scans (side +1 and side -1 of the same parameter).
LikelihoodInterval MergeSides(const LikelihoodInterval& upper, const LikelihoodInterval& lower);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PROFILE_LIKELIHOOD_H_
