#ifndef RAILVBI_EVALUATE_PROFILE_METRICS_H_
#define RAILVBI_EVALUATE_PROFILE_METRICS_H_

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace railvbi {

// EN 13848 wavelength bands of the longitudinal level (m).
inline constexpr double kD1ShortestWavelength_m = 3.0;
inline constexpr double kD1LongestWavelength_m = 25.0;
inline constexpr double kD2ShortestWavelength_m = 25.0;
inline constexpr double kD2LongestWavelength_m = 70.0;

struct ProfileMetricsOptions {
  // The largest spacing of the common grid (m); the spacing used is the largest one <= this
  // that divides the evaluated range into whole steps.
  double grid_spacing_m = 0.05;
  // The cut-off of the band-limited figures' zero-phase low-pass (m): the shortest wavelength
  // of the track spectra (MODEL.md 10).
  double shortest_wavelength_m = 2.0;
  // Butterworth order per pass of the D1/D2 band-passes and of that low-pass.
  int filter_order = 2;

  // True when the spacing and wavelength are positive and finite, the wavelength is longer
  // than two grid spacings and the order is 1..10; otherwise says which value is wrong.
  bool IsValid(std::string* why) const;
};

// A profile sampled at strictly increasing x (any spacing).
struct ProfileSeries {
  Eigen::VectorXd x_m;
  Eigen::VectorXd R_m;
  Eigen::VectorXd R_std_m{};  // the estimate's standard deviations at x_m; empty when none
};

// One method's identified profile, by its metrics name (filter, filter_no_vbi, ...).
struct NamedProfile {
  std::string method;
  ProfileSeries profile;
};

// One set of figures over the evaluated range (NaN where undefined: a peak error when the
// truth is 0 at its peak, a correlation when either series is constant).
struct ProfileFigures {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double peak_x_m = kNaN;          // x_p: where |R| peaks in the range
  double peak_error_pct = kNaN;    // |R_hat(x_p) - R(x_p)| / |R(x_p)| * 100
  double max_abs_error_mm = kNaN;  // max |R_hat - R|
  double rms_error_mm = kNaN;      // sqrt(mean (R_hat - R)^2)
  double correlation = kNaN;       // Pearson, R_hat against R
  double d1_std_mm = kNaN;         // std of the estimate's D1 (3-25 m) band
  double d2_std_mm = kNaN;         // std of the estimate's D2 (25-70 m) band
  double truth_d1_std_mm = kNaN;
  double truth_d2_std_mm = kNaN;
};

// The figures of MODEL.md 10. The inherited fields are the raw figures, under the names of
// metrics.json (CONTRACT.md); `detrended` and `bandlimited` are the other two ways.
struct ProfileMetrics : ProfileFigures {
  double x0_m = ProfileFigures::kNaN;  // the evaluated range [x0, x1]
  double x1_m = ProfileFigures::kNaN;
  double grid_spacing_m = ProfileFigures::kNaN;  // the common grid's spacing actually used
  ProfileFigures detrended;
  ProfileFigures bandlimited;
  // With the estimate's R_std_m: the share of its points in the range whose interval (+-1 and
  // +-1.96 std) holds the truth, the error detrended first (the stds leave out the gauge: the
  // mean and slope accelerations cannot see). NaN without stds.
  double std_coverage68 = ProfileFigures::kNaN;
  double std_coverage95 = ProfileFigures::kNaN;
};

// An estimate's error at its own points in [x0_m, x1_m] that have a positive R_std_m, with the
// error's least-squares line over those points removed (the level and slope that accelerations
// cannot observe, as the reported stds leave them out), and the stds there. Empty (no points)
// without stds or with fewer than 3 such points.
struct DetrendedError {
  Eigen::VectorXd x_m, error_m, std_m;
};
DetrendedError DetrendedErrorWithStd(const ProfileSeries& estimate, const ProfileSeries& truth,
                                     double x0_m, double x1_m);

// Compares an estimated profile with the truth over the evaluated range [x0_m, x1_m].
//
// Both series are linearly interpolated onto one uniform grid that spans [x0, x1] exactly
// (spacing <= options.grid_spacing_m) and continues with the same spacing over the common
// extent of the two series. Means over the range (RMS, correlation, standard deviations, the
// trend fit) are trapezoidal integrals over [x0, x1] divided by x1 - x0, so they hardly depend
// on the grid; peak and maximum are taken over the grid points in the range.
//   raw:         the figures of R_hat against R.
//   detrended:   R_hat minus the least-squares constant + linear trend (in x) of the error
//                R_hat - R over the range (the part accelerations cannot observe), the trend
//                line removed over the whole grid.
//   bandlimited: R_hat and R both through one zero-phase Butterworth low-pass at
//                options.shortest_wavelength_m (ZeroPhaseFilter convention: gain 1/2 there),
//                then detrended as above; x_p is where the low-passed |R| peaks.
// D1/D2: the zero-phase band-passes (3-25 m, 25-70 m, each edge at gain 1/2) run over the
// whole common grid, then the standard deviation (about the mean) inside the range. Their
// edge effects (ZeroPhaseFilter) reach a few time constants into the common extent (order 2:
// D1 6 m, D2 28 m): for a 4 mm, 40 m sinusoid over [0, 80] m, series that extend 16, 40 and
// 85 m beyond the range give a D2 std 1.3%, 0.14% and -0.2% off (D1 of an 8 m one: < 0.01%).
//
// Throws InputError when the options are invalid, x1 <= x0, a series has fewer than 2
// points, sizes that differ, or x not strictly increasing, or when a series does not cover
// the evaluated range (the message names the series, its extent and the range).
ProfileMetrics EvaluateProfile(const ProfileSeries& estimate, const ProfileSeries& truth,
                               double x0_m, double x1_m, const ProfileMetricsOptions& options = {});

// EvaluateProfile of every estimate (in order) on one common grid: the one above, continued
// over the extent that the truth and all the estimates cover. The band-passes' edge effects
// depend on that extent, so scoring each estimate on its own would give each its own truth
// D1/D2 (on the default job the filters cover [0, 80] m, the smoother [-16, 80] m: truth D2
// 1.01 and 1.35 mm); here every figure of the truth is the same for every estimate, and each
// estimate's D1/D2 is comparable with it. The figures then depend on which estimates are
// scored together, through that extent only. The errors name an estimate by its method.
std::vector<ProfileMetrics> EvaluateProfiles(const std::vector<NamedProfile>& estimates,
                                             const ProfileSeries& truth, double x0_m, double x1_m,
                                             const ProfileMetricsOptions& options = {});

}  // namespace railvbi

#endif  // RAILVBI_EVALUATE_PROFILE_METRICS_H_
