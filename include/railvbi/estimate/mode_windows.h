#ifndef RAILVBI_ESTIMATE_MODE_WINDOWS_H_
#define RAILVBI_ESTIMATE_MODE_WINDOWS_H_

#include <vector>

#include "railvbi/model/vbi_model.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The samples over which one bridge mode and the vehicle act on each other: from the first
// sample at which an axle stands where the mode's shape, slope or curvature is not zero, to the
// last. Every coupling term of the model carries one of these three at an axle, so outside its
// window a mode vibrates freely: the car body cannot feel it, and it feels nothing. For simply
// supported spans a mode's window is the time the vehicle spends on its span; a global mode (a
// basis with pier springs) is coupled whenever an axle is on the bridge.
struct ModeWindow {
  int first = -1;  // -1: never coupled
  int last = -1;

  // Coupled at some sample of [from, to].
  bool Overlaps(int from, int to) const { return first >= 0 && first <= to && last >= from; }
};

std::vector<ModeWindow> ModeWindows(const VbiModel& model, const Crossing& crossing);

}  // namespace railvbi

#endif  // RAILVBI_ESTIMATE_MODE_WINDOWS_H_
