#ifndef RAILVBI_IO_SMOOTHER_FILES_H_
#define RAILVBI_IO_SMOOTHER_FILES_H_

#include <string>
#include <vector>

#include "railvbi/calibrate/smoother_outcome.h"
#include "railvbi/io/output_folder.h"

namespace railvbi {

// The files of the smoother's folder (smoother/).
std::vector<std::string> SmootherFileNames();

// The model-fit test as a JSON object: per channel its figures, then verdict and reason.
std::string ModelFitJson(const ModelFit& fit);

// solver.json: the solver's report (termination, converged, iterations, costs, times, the
// linear solver used, problem size, message).
std::string SolverJson(const SolverReport& report);

// Writes profile.csv (x_m, R_m, R_std_m at the knots), solver.json and run.yaml into `folder`,
// without committing it.
void WriteSmootherOutputs(const SmootherOutcome& outcome, const std::string& run_yaml,
                          OutputFolder* folder);

}  // namespace railvbi

#endif  // RAILVBI_IO_SMOOTHER_FILES_H_
