#include "railvbi/evaluate/profile_metrics.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "railvbi/core/input_error.h"
#include "railvbi/core/interpolation.h"
#include "railvbi/core/zero_phase_filter.h"

namespace railvbi {
namespace {

constexpr double kMmPerM = 1e3;

void CheckSeries(const ProfileSeries& s, const std::string& name, double x0_m, double x1_m) {
  std::ostringstream where;
  where << "profile metrics, " << name << ": ";
  if (s.x_m.size() != s.R_m.size()) {
    where << "expected as many x_m as R_m values, found " << s.x_m.size() << " and "
          << s.R_m.size();
    throw InputError(where.str());
  }
  if (s.x_m.size() < 2) {
    where << "expected at least 2 points, found " << s.x_m.size();
    throw InputError(where.str());
  }
  for (Eigen::Index i = 0; i < s.x_m.size(); ++i) {
    if (!std::isfinite(s.x_m[i]) || (i > 0 && !(s.x_m[i] > s.x_m[i - 1]))) {
      where << "expected finite, strictly increasing x_m, found x_m[" << i << "] = " << s.x_m[i];
      if (i > 0) where << " after " << s.x_m[i - 1];
      throw InputError(where.str());
    }
  }
  const double tolerance = 1e-9 * (1.0 + (x1_m - x0_m));
  if (s.x_m[0] > x0_m + tolerance || s.x_m[s.x_m.size() - 1] < x1_m - tolerance) {
    std::ostringstream msg;
    msg << "profile metrics: " << name << " covers x = [" << s.x_m[0] << ", "
        << s.x_m[s.x_m.size() - 1] << "] m, which does not contain the evaluated range [" << x0_m
        << ", " << x1_m << "] m";
    throw InputError(msg.str());
  }
}

// The common grid and the part of it that is the evaluated range.
struct CommonGrid {
  Eigen::VectorXd x_m;
  double dx_m = 0.0;
  Eigen::Index first = 0;  // range indices [first, first + count)
  Eigen::Index count = 0;
  Eigen::VectorXd weights;  // trapezoidal weights over the range, summing to 1
};

CommonGrid MakeCommonGrid(double x0_m, double x1_m, double c0_m, double c1_m, double spacing_m) {
  const Eigen::VectorXd range = UniformGridSpanning(x0_m, x1_m, spacing_m);
  CommonGrid g;
  g.count = range.size();
  g.dx_m = (x1_m - x0_m) / static_cast<double>(g.count - 1);
  const Eigen::Index left = static_cast<Eigen::Index>(std::floor((x0_m - c0_m) / g.dx_m + 1e-9));
  const Eigen::Index right = static_cast<Eigen::Index>(std::floor((c1_m - x1_m) / g.dx_m + 1e-9));
  g.first = std::max<Eigen::Index>(left, 0);
  g.x_m.resize(g.first + g.count + std::max<Eigen::Index>(right, 0));
  for (Eigen::Index i = 0; i < g.x_m.size(); ++i) {
    g.x_m[i] = x0_m + static_cast<double>(i - g.first) * g.dx_m;
  }
  g.x_m.segment(g.first, g.count) = range;
  g.weights = Eigen::VectorXd::Constant(g.count, 1.0);
  g.weights[0] = g.weights[g.count - 1] = 0.5;
  g.weights /= g.weights.sum();
  return g;
}

double WeightedMean(const Eigen::VectorXd& w, const Eigen::VectorXd& y) { return w.dot(y); }

double WeightedStd(const Eigen::VectorXd& w, const Eigen::VectorXd& y) {
  const double mean = WeightedMean(w, y);
  return std::sqrt(std::max(0.0, w.dot((y.array() - mean).square().matrix())));
}

// R_hat minus the weighted least-squares line (in x) through the error over the range.
Eigen::VectorXd Detrend(const CommonGrid& g, const Eigen::VectorXd& estimate,
                        const Eigen::VectorXd& truth) {
  const Eigen::VectorXd x = g.x_m.segment(g.first, g.count);
  const Eigen::VectorXd e = (estimate - truth).segment(g.first, g.count);
  const double x_mean = WeightedMean(g.weights, x);
  const Eigen::VectorXd u = x.array() - x_mean;
  const double e_mean = WeightedMean(g.weights, e);
  const double slope = g.weights.dot(u.cwiseProduct(e)) / g.weights.dot(u.cwiseProduct(u));
  return estimate.array() - e_mean - slope * (g.x_m.array() - x_mean);
}

ProfileFigures Figures(const CommonGrid& g, const Eigen::VectorXd& estimate,
                       const Eigen::VectorXd& truth, const ZeroPhaseFilter& d1,
                       const ZeroPhaseFilter& d2) {
  const Eigen::VectorXd r_hat = estimate.segment(g.first, g.count);
  const Eigen::VectorXd r = truth.segment(g.first, g.count);
  const Eigen::VectorXd e = r_hat - r;
  const Eigen::VectorXd& w = g.weights;
  ProfileFigures f;

  Eigen::Index peak = 0;
  r.cwiseAbs().maxCoeff(&peak);
  f.peak_x_m = g.x_m[g.first + peak];
  if (r[peak] != 0.0) f.peak_error_pct = std::abs(e[peak]) / std::abs(r[peak]) * 100.0;
  f.max_abs_error_mm = e.cwiseAbs().maxCoeff() * kMmPerM;
  f.rms_error_mm = std::sqrt(w.dot(e.cwiseProduct(e))) * kMmPerM;

  const Eigen::VectorXd a = r_hat.array() - WeightedMean(w, r_hat);
  const Eigen::VectorXd b = r.array() - WeightedMean(w, r);
  const double saa = w.dot(a.cwiseProduct(a));
  const double sbb = w.dot(b.cwiseProduct(b));
  if (saa > 0.0 && sbb > 0.0) f.correlation = w.dot(a.cwiseProduct(b)) / std::sqrt(saa * sbb);

  auto band_std_mm = [&](const ZeroPhaseFilter& filter, const Eigen::VectorXd& y) {
    return WeightedStd(w, filter.Apply(y).segment(g.first, g.count)) * kMmPerM;
  };
  f.d1_std_mm = band_std_mm(d1, estimate);
  f.d2_std_mm = band_std_mm(d2, estimate);
  f.truth_d1_std_mm = band_std_mm(d1, truth);
  f.truth_d2_std_mm = band_std_mm(d2, truth);
  return f;
}

// The estimates, by the names their errors call them, against the truth on one common grid
// over the extent all of them and the truth cover.
std::vector<ProfileMetrics> Evaluate(const std::vector<const ProfileSeries*>& estimates,
                                     const std::vector<std::string>& names,
                                     const ProfileSeries& truth, double x0_m, double x1_m,
                                     const ProfileMetricsOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (!std::isfinite(x0_m) || !std::isfinite(x1_m) || !(x1_m > x0_m)) {
    std::ostringstream msg;
    msg << "profile metrics: expected an evaluated range [x0, x1] with x1 > x0, found [" << x0_m
        << ", " << x1_m << "] m";
    throw InputError(msg.str());
  }
  CheckSeries(truth, "the truth", x0_m, x1_m);
  double c0 = truth.x_m[0];
  double c1 = truth.x_m[truth.x_m.size() - 1];
  for (size_t k = 0; k < estimates.size(); ++k) {
    const ProfileSeries& e = *estimates[k];
    CheckSeries(e, names[k], x0_m, x1_m);
    c0 = std::max(c0, e.x_m[0]);
    c1 = std::min(c1, e.x_m[e.x_m.size() - 1]);
  }

  const CommonGrid g = MakeCommonGrid(x0_m, x1_m, c0, c1, options.grid_spacing_m);
  const ZeroPhaseFilter d1 = ZeroPhaseFilter::BandPass(
      kD1ShortestWavelength_m, kD1LongestWavelength_m, g.dx_m, options.filter_order);
  const ZeroPhaseFilter d2 = ZeroPhaseFilter::BandPass(
      kD2ShortestWavelength_m, kD2LongestWavelength_m, g.dx_m, options.filter_order);
  const ZeroPhaseFilter low_pass =
      ZeroPhaseFilter::LowPass(options.shortest_wavelength_m, g.dx_m, options.filter_order);
  // Every grid point lies in every series' extent (up to InterpolateLinear's end tolerance).
  const Eigen::VectorXd r = InterpolateLinear(truth.x_m, truth.R_m, g.x_m, OutsideRange::kHoldEnds);
  const Eigen::VectorXd r_low = low_pass.Apply(r);

  std::vector<ProfileMetrics> metrics;
  for (const ProfileSeries* estimate : estimates) {
    const Eigen::VectorXd r_hat =
        InterpolateLinear(estimate->x_m, estimate->R_m, g.x_m, OutsideRange::kHoldEnds);
    ProfileMetrics& m = metrics.emplace_back();
    static_cast<ProfileFigures&>(m) = Figures(g, r_hat, r, d1, d2);
    m.x0_m = x0_m;
    m.x1_m = x1_m;
    m.grid_spacing_m = g.dx_m;
    m.detrended = Figures(g, Detrend(g, r_hat, r), r, d1, d2);
    m.bandlimited = Figures(g, Detrend(g, low_pass.Apply(r_hat), r_low), r_low, d1, d2);
  }
  return metrics;
}

}  // namespace

bool ProfileMetricsOptions::IsValid(std::string* why) const {
  std::ostringstream msg;
  if (!std::isfinite(grid_spacing_m) || !(grid_spacing_m > 0.0)) {
    msg << "metrics.grid_spacing_m: expected a spacing > 0 m, found " << grid_spacing_m;
  } else if (!std::isfinite(shortest_wavelength_m) ||
             !(shortest_wavelength_m > 2.0 * grid_spacing_m)) {
    msg << "metrics.shortest_wavelength_m: expected a finite wavelength longer than two grid "
           "spacings ("
        << 2.0 * grid_spacing_m << " m), found " << shortest_wavelength_m;
  } else if (2.0 * grid_spacing_m >= kD1ShortestWavelength_m) {
    msg << "metrics.grid_spacing_m: expected a spacing below " << 0.5 * kD1ShortestWavelength_m
        << " m to resolve the D1 band, found " << grid_spacing_m;
  } else if (filter_order < 1 || filter_order > 10) {
    msg << "metrics.filter_order: expected 1..10, found " << filter_order;
  } else {
    return true;
  }
  if (why != nullptr) *why = msg.str();
  return false;
}

ProfileMetrics EvaluateProfile(const ProfileSeries& estimate, const ProfileSeries& truth,
                               double x0_m, double x1_m, const ProfileMetricsOptions& options) {
  return Evaluate({&estimate}, {"the estimate"}, truth, x0_m, x1_m, options).front();
}

namespace {

// The coverage of an estimate's stds at its own points in [x0, x1] (ProfileMetrics).
std::pair<double, double> StdCoverage(const ProfileSeries& estimate, const ProfileSeries& truth,
                                      double x0_m, double x1_m) {
  const double nan = ProfileFigures::kNaN;
  const DetrendedError e = DetrendedErrorWithStd(estimate, truth, x0_m, x1_m);
  if (e.x_m.size() == 0) return {nan, nan};
  const Eigen::ArrayXd z = (e.error_m.array() / e.std_m.array()).abs();
  return {(z <= 1.0).cast<double>().mean(), (z <= 1.96).cast<double>().mean()};
}

}  // namespace

DetrendedError DetrendedErrorWithStd(const ProfileSeries& estimate, const ProfileSeries& truth,
                                     double x0_m, double x1_m) {
  if (estimate.R_std_m.size() != estimate.x_m.size() || estimate.x_m.size() == 0) return {};
  std::vector<Eigen::Index> inside;
  for (Eigen::Index i = 0; i < estimate.x_m.size(); ++i) {
    if (estimate.x_m(i) >= x0_m && estimate.x_m(i) <= x1_m && estimate.R_std_m(i) > 0.0)
      inside.push_back(i);
  }
  if (inside.size() < 3) return {};
  const Eigen::Index n = static_cast<Eigen::Index>(inside.size());
  DetrendedError e;
  e.x_m.resize(n);
  e.error_m.resize(n);
  e.std_m.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    e.x_m(j) = estimate.x_m(inside[j]);
    e.error_m(j) = estimate.R_m(inside[j]);
    e.std_m(j) = estimate.R_std_m(inside[j]);
  }
  e.error_m -= InterpolateLinear(truth.x_m, truth.R_m, e.x_m, OutsideRange::kHoldEnds);
  Eigen::MatrixX2d A(n, 2);
  A.col(0).setOnes();
  A.col(1) = e.x_m.array() - e.x_m.mean();
  e.error_m -= A * A.colPivHouseholderQr().solve(e.error_m);
  return e;
}

std::vector<ProfileMetrics> EvaluateProfiles(const std::vector<NamedProfile>& estimates,
                                             const ProfileSeries& truth, double x0_m, double x1_m,
                                             const ProfileMetricsOptions& options) {
  std::vector<const ProfileSeries*> series;
  std::vector<std::string> names;
  for (const NamedProfile& e : estimates) {
    series.push_back(&e.profile);
    names.push_back("the " + e.method + " estimate");
  }
  std::vector<ProfileMetrics> metrics = Evaluate(series, names, truth, x0_m, x1_m, options);
  for (size_t i = 0; i < estimates.size(); ++i) {
    std::tie(metrics[i].std_coverage68, metrics[i].std_coverage95) =
        StdCoverage(estimates[i].profile, truth, x0_m, x1_m);
  }
  return metrics;
}

}  // namespace railvbi
