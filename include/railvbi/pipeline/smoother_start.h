#ifndef RAILVBI_PIPELINE_SMOOTHER_START_H_
#define RAILVBI_PIPELINE_SMOOTHER_START_H_

#include "railvbi/calibrate/crossing_input.h"
#include "railvbi/estimate/method_estimate.h"
#include "railvbi/model/modal_basis.h"

namespace railvbi {

// The smoother's initial guess from the filter (MODEL.md 9): its states (the first num_dofs
// columns: positions) and its front and rear estimates merged along x (the rear one at
// x_front - Lc; where both axles passed the same x, the earlier sample is kept).
SmootherStart StartFromFilter(const MethodEstimate& filter, int num_dofs, double axle_spacing_m);

// The same start for a model of the same bridge with another modal basis: the vehicle's
// coordinates as they are, the bridge's deflection projected onto `to`'s modes (least squares
// over points along the bridge). For a calibrator's coarse stage.
SmootherStart ProjectStart(const SmootherStart& start, const ModalBasis& from,
                           const ModalBasis& to);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_SMOOTHER_START_H_
