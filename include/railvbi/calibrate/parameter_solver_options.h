#ifndef RAILVBI_CALIBRATE_PARAMETER_SOLVER_OPTIONS_H_
#define RAILVBI_CALIBRATE_PARAMETER_SOLVER_OPTIONS_H_

#include <string>

namespace railvbi {

// How Ceres minimizes the calibrator's reduced cost over theta (SolveParameters; the config's
// calibration.* keys of the same names, docs/calibration.md, Solver).
struct ParameterSolverOptions {
  int max_iterations = 50;
  // Ceres' own stops: the cost's relative decrease, the gradient's max norm, the step relative
  // to theta. Tight, so that std_tolerance decides: they say nothing of the estimate's precision.
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-10;
  // StdRelativeStop: done when the Gauss-Newton step is within this many stds of every free
  // parameter (0: off).
  double std_tolerance = 1e-3;

  // Ceres' own Solver::Options::IsValid of the options these make, and std_tolerance >= 0; `why`
  // names Ceres' option (max_num_iterations for max_iterations).
  bool IsValid(std::string* why) const;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_PARAMETER_SOLVER_OPTIONS_H_
