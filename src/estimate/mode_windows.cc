#include "railvbi/estimate/mode_windows.h"

namespace railvbi {

std::vector<ModeWindow> ModeWindows(const VbiModel& model, const Crossing& c) {
  std::vector<ModeWindow> windows(static_cast<size_t>(model.num_modes()));
  const ModalBasis* basis = model.bridge_basis();
  if (basis == nullptr) return windows;
  ModeShapesAt shapes;
  for (int k = 0; k < c.num_samples(); ++k) {
    for (double x : {c.x_front_m(k), c.x_front_m(k) - model.vehicle().axle_spacing_m()}) {
      basis->Evaluate(x, &shapes);
      for (int i = 0; i < model.num_modes(); ++i) {
        if (shapes.phi(i) == 0.0 && shapes.dphi(i) == 0.0 && shapes.d2phi(i) == 0.0) continue;
        ModeWindow& w = windows[static_cast<size_t>(i)];
        if (w.first < 0) w.first = k;
        w.last = k;
      }
    }
  }
  return windows;
}

}  // namespace railvbi
