#ifndef RAILVBI_CALIBRATE_REFINED_KINEMATICS_H_
#define RAILVBI_CALIBRATE_REFINED_KINEMATICS_H_

#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The crossing's kinematics (t_s, x_front_m, v_mps, a_mps2; no measured channels) at
// `substeps` steps per sample interval, for a model that integrates on a finer step than the
// measurements: the position by the cubic Hermite of position and speed at the neighbouring
// samples (exact for constant acceleration), the speed by its derivative, the acceleration
// linear in between. substeps = 1 gives the samples' own kinematics.
Crossing RefinedKinematics(const Crossing& crossing, int substeps);

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_REFINED_KINEMATICS_H_
