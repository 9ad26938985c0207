#include "railvbi/calibrate/ceres_solve_record.h"

#include <ceres/types.h>

#include <utility>

namespace railvbi {

CeresSolveRecord RecordOf(const ceres::Solver::Summary& summary, std::string stage) {
  CeresSolveRecord r;
  r.stage = std::move(stage);
  r.termination_type = ceres::TerminationTypeToString(summary.termination_type);
  r.usable = summary.IsSolutionUsable();
  r.converged = summary.termination_type == ceres::CONVERGENCE ||
                summary.termination_type == ceres::USER_SUCCESS;
  r.message = summary.message;
  for (const ceres::IterationSummary& i : summary.iterations) {
    r.iterations.push_back({i.iteration, i.cost, i.relative_decrease, i.trust_region_radius,
                            i.step_is_successful, i.iteration_time_in_seconds});
  }
  // Ceres counts -1 steps where it took none (every parameter held).
  r.successful_steps = summary.num_successful_steps > 0 ? summary.num_successful_steps : 0;
  r.unsuccessful_steps = summary.num_unsuccessful_steps > 0 ? summary.num_unsuccessful_steps : 0;
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.time = {summary.total_time_in_seconds, summary.minimizer_time_in_seconds,
            summary.residual_evaluation_time_in_seconds,
            summary.jacobian_evaluation_time_in_seconds};
  return r;
}

}  // namespace railvbi
