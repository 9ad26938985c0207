#ifndef RAILVBI_IO_SIMULATION_FILES_H_
#define RAILVBI_IO_SIMULATION_FILES_H_

#include <string>
#include <vector>

#include "railvbi/io/config.h"
#include "railvbi/io/output_folder.h"
#include "railvbi/simulate/simulated_crossing.h"

namespace railvbi {

// The files of `simulate` (CONTRACT.md), in the order written.
std::vector<std::string> SimulationFileNames();

// Writes measurements.csv, truth.csv, profile_truth.csv and run.yaml (the resolved config plus
// a provenance section with the noise covariance) into `folder`, uncommitted. Make the
// folder with SimulationFileNames() before the simulation, so that a folder that would be
// refused is refused before the work.
void WriteSimulationFiles(const Config& config, const SimulatedCrossing& crossing,
                          OutputFolder* folder);

}  // namespace railvbi

#endif  // RAILVBI_IO_SIMULATION_FILES_H_
