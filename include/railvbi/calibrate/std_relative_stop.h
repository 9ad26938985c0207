#ifndef RAILVBI_CALIBRATE_STD_RELATIVE_STOP_H_
#define RAILVBI_CALIBRATE_STD_RELATIVE_STOP_H_

#include <ceres/iteration_callback.h>

#include "railvbi/calibrate/output_error_problem.h"

namespace railvbi {

// Ends Ceres' minimization (USER_SUCCESS) once the Gauss-Newton step from the accepted point
// would move no free parameter by more than `tolerance` of its standard deviation: the minimum is
// then known to a small fraction of the estimate's own uncertainty, whatever the cost's scale
// (Ceres' function and parameter tolerances are relative to the cost and to theta, which say
// nothing of that). Ceres evaluates the Jacobian at every point it accepts, so the test costs a
// p x p solve.
class StdRelativeStop : public ceres::IterationCallback {
 public:
  StdRelativeStop(const OutputErrorProblem* problem, double tolerance);

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override;

 private:
  const OutputErrorProblem* problem_;
  double tolerance_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_STD_RELATIVE_STOP_H_
