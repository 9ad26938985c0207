#include "railvbi/estimate/mode_windows.h"

#include <gtest/gtest.h>

#include <memory>

#include "railvbi/model/make_modal_basis.h"

namespace railvbi {
namespace {

// A crossing at 1 m per sample from the front axle 5 m before the bridge to the rear axle 5 m
// past it (only positions matter).
Crossing Passage(const VbiModel& model) {
  const double start = -5.0, end = model.bridge_basis()->length_m() +
                                    model.vehicle().axle_spacing_m() + 5.0;
  const int N = static_cast<int>(end - start) + 1;
  Crossing c;
  c.x_front_m = Eigen::VectorXd::LinSpaced(N, start, start + N - 1);
  c.t_s = c.x_front_m;
  c.v_mps = Eigen::VectorXd::Ones(N);
  c.a_mps2 = Eigen::VectorXd::Zero(N);
  return c;
}

// An axle at x is on span s of simply supported spans where the sine shapes or their slopes
// are not zero: [0, L] for the first, (s L, (s + 1) L] for the others (a pier point belongs to
// the span on its left, where its slope is).
bool OnSpan(double x, int s, double L) { return s == 0 ? x >= 0.0 && x <= L : x > s * L && x <= (s + 1) * L; }

TEST(ModeWindows, ASpansModesAreCoupledWhileAnAxleIsOnIt) {
  BridgeParams bridge;
  bridge.spans = 3;
  const int modes_per_span = 4;
  const VbiModel model(VehicleParams(), MakeModalBasis(bridge, modes_per_span), Fidelity::kPaper);
  const Crossing c = Passage(model);
  const std::vector<ModeWindow> windows = ModeWindows(model, c);
  ASSERT_EQ(windows.size(), 12u);
  const double L = bridge.span_length_m, spacing = model.vehicle().axle_spacing_m();
  for (int s = 0; s < bridge.spans; ++s) {
    int first = -1, last = -1;
    for (int k = 0; k < c.num_samples(); ++k) {
      if (OnSpan(c.x_front_m(k), s, L) || OnSpan(c.x_front_m(k) - spacing, s, L)) {
        if (first < 0) first = k;
        last = k;
      }
    }
    for (int n = 0; n < modes_per_span; ++n) {
      EXPECT_EQ(windows[s * modes_per_span + n].first, first) << "span " << s << " mode " << n;
      EXPECT_EQ(windows[s * modes_per_span + n].last, last) << "span " << s << " mode " << n;
    }
  }
  EXPECT_FALSE(windows[4].Overlaps(0, windows[4].first - 1));
  EXPECT_TRUE(windows[4].Overlaps(windows[4].last, windows[4].last + 10));
}

// Pier springs couple the spans: every mode is felt whenever an axle is on the bridge.
TEST(ModeWindows, GlobalModesAreCoupledWhileTheVehicleIsOnTheBridge) {
  BridgeParams bridge;
  bridge.spans = 3;
  bridge.pier_rotational_spring_Nmprad = 5e9;
  const VbiModel model(VehicleParams(), MakeModalBasis(bridge, 2), Fidelity::kPaper);
  const Crossing c = Passage(model);
  const std::vector<ModeWindow> windows = ModeWindows(model, c);
  const double length = bridge.length_m(), spacing = model.vehicle().axle_spacing_m();
  int first = -1, last = -1;
  for (int k = 0; k < c.num_samples(); ++k) {
    const bool on = (c.x_front_m(k) >= 0.0 && c.x_front_m(k) <= length) ||
                    (c.x_front_m(k) - spacing >= 0.0 && c.x_front_m(k) - spacing <= length);
    if (on && first < 0) first = k;
    if (on) last = k;
  }
  for (const ModeWindow& w : windows) {
    EXPECT_EQ(w.first, first);
    EXPECT_EQ(w.last, last);
  }
}

// The vehicle alone has no modes.
TEST(ModeWindows, NoBridgeNoWindows) {
  const VbiModel model(VehicleParams(), nullptr, Fidelity::kPaper);
  Crossing c;
  c.x_front_m = Eigen::VectorXd::LinSpaced(5, 0.0, 4.0);
  EXPECT_TRUE(ModeWindows(model, c).empty());
}

}  // namespace
}  // namespace railvbi
