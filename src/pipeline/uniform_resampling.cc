#include "railvbi/pipeline/uniform_resampling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "railvbi/core/interpolation.h"

namespace railvbi {
namespace {

constexpr double kGapStepRatio = 1.5;

double MedianStep(const Eigen::VectorXd& t) {
  std::vector<double> steps(static_cast<size_t>(t.size() - 1));
  for (Eigen::Index i = 1; i < t.size(); ++i) steps[static_cast<size_t>(i - 1)] = t(i) - t(i - 1);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

std::vector<SampleGap> RunsOfMissing(const Crossing& c, double step) {
  std::vector<SampleGap> gaps;
  for (int k = 0; k < c.num_samples(); ++k) {
    if (c.observed(k)) continue;
    if (gaps.empty() || gaps.back().first_sample + gaps.back().num_samples != k)
      gaps.push_back({k, 0, c.t_s(k), 0.0});
    ++gaps.back().num_samples;
    gaps.back().length_s = gaps.back().num_samples * step;
  }
  return gaps;
}

}  // namespace

int Resampling::num_missing() const {
  int n = 0;
  for (const SampleGap& g : gaps) n += g.num_samples;
  return n;
}

double Resampling::longest_gap_s() const {
  double longest = 0.0;
  for (const SampleGap& g : gaps) longest = std::max(longest, g.length_s);
  return longest;
}

std::string Resampling::Note() const {
  std::string note;
  char buffer[256];
  if (resampled) {
    std::snprintf(buffer, sizeof(buffer),
                  "irregular time stamps (steps up to %.3g s off the median %.4g s): every "
                  "channel linearly interpolated onto steps of %.4g s",
                  worst_step_offset_s, step_s, step_s);
    note += buffer;
  }
  if (!gaps.empty()) {
    std::snprintf(buffer, sizeof(buffer),
                  "%d samples lost in %d gap(s), the longest %.4g s: left out of the "
                  "measurements",
                  num_missing(), static_cast<int>(gaps.size()), longest_gap_s());
    note += (note.empty() ? "" : "; ") + std::string(buffer);
  }
  return note;
}

Resampling ResampleOntoEqualSteps(Crossing* crossing) {
  Crossing& c = *crossing;
  const Eigen::VectorXd& t = c.t_s;
  const Eigen::Index n_raw = t.size();
  Resampling out;
  out.step_s = MedianStep(t);
  const double dt = out.step_s;
  std::vector<bool> lost(static_cast<size_t>(n_raw));
  for (Eigen::Index i = 0; i < n_raw; ++i)
    lost[static_cast<size_t>(i)] =
        !std::isfinite(c.yc_dd_mps2(i)) || !std::isfinite(c.theta_dd_radps2(i));
  c.yc_dd_mps2 = FillNonFiniteLinearly(t, c.yc_dd_mps2);
  c.theta_dd_radps2 = FillNonFiniteLinearly(t, c.theta_dd_radps2);
  std::vector<bool> gap_after(static_cast<size_t>(n_raw));  // the step from i to i + 1 is a gap
  for (Eigen::Index i = 1; i < n_raw; ++i) {
    const double step = t(i) - t(i - 1);
    gap_after[static_cast<size_t>(i - 1)] = step > kGapStepRatio * dt;
    if (!gap_after[static_cast<size_t>(i - 1)])
      out.worst_step_offset_s = std::max(out.worst_step_offset_s, std::abs(step - dt));
  }
  const bool jumps = std::find(gap_after.begin(), gap_after.end(), true) != gap_after.end();
  out.resampled = jumps || out.worst_step_offset_s > 1e-6 * dt;
  if (!out.resampled) {
    if (std::find(lost.begin(), lost.end(), true) != lost.end()) c.missing = lost;
    out.gaps = RunsOfMissing(c, dt);
    return out;
  }
  const Eigen::Index n = static_cast<Eigen::Index>(std::floor((t(n_raw - 1) - t(0)) / dt)) + 1;
  const Eigen::VectorXd uniform = t(0) + dt * Eigen::VectorXd::LinSpaced(n, 0.0, n - 1.0).array();
  const auto onto = [&](const Eigen::VectorXd& y) {
    return y.size() == n_raw ? InterpolateLinear(t, y, uniform, OutsideRange::kHoldEnds)
                             : Eigen::VectorXd(y);
  };
  std::vector<bool> missing(static_cast<size_t>(n));
  Eigen::Index i = 0;  // the file's interval [t_i, t_i+1] that holds the new sample
  for (Eigen::Index k = 0; k < n; ++k) {
    while (i + 2 < n_raw && t(i + 1) <= uniform(k)) ++i;
    const auto at = [](Eigen::Index j) { return static_cast<size_t>(j); };
    const bool on_sample = std::abs(uniform(k) - t(i)) <= 1e-9 * dt;
    missing[at(k)] = on_sample ? lost[at(i)] : gap_after[at(i)] || lost[at(i)] || lost[at(i + 1)];
  }
  Crossing r;
  r.t_s = uniform;
  r.x_front_m = onto(c.x_front_m);
  r.v_mps = onto(c.v_mps);
  r.a_mps2 = onto(c.a_mps2);
  r.yc_dd_mps2 = onto(c.yc_dd_mps2);
  r.theta_dd_radps2 = onto(c.theta_dd_radps2);
  r.wheel_f_dd_mps2 = onto(c.wheel_f_dd_mps2);
  r.wheel_r_dd_mps2 = onto(c.wheel_r_dd_mps2);
  r.stroke_f_m = onto(c.stroke_f_m);
  r.stroke_r_m = onto(c.stroke_r_m);
  if (std::find(missing.begin(), missing.end(), true) != missing.end()) r.missing = missing;
  c = std::move(r);
  out.gaps = RunsOfMissing(c, dt);
  return out;
}

}  // namespace railvbi
