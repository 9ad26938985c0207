#ifndef RAILVBI_PIPELINE_SIMULATION_H_
#define RAILVBI_PIPELINE_SIMULATION_H_

#include <vector>

#include "railvbi/io/config.h"
#include "railvbi/simulate/simulated_crossing.h"

namespace railvbi {

// The truth simulation of `config` (run.*, track.*, vehicle, bridge, measurement.*): the truth
// model has run.modes_per_span modes per span (default twice the estimator's), its own fidelity
// and its own fine time step. Throws InputError for inconsistent settings.
SimulatedCrossing SimulateFromConfig(const Config& config);

// The config of each crossing `run` simulates: one per run.speeds_kmh (at that speed, with
// measurement.seed + its index, so that each crossing has its own noise), or `config` itself
// when the list is empty.
std::vector<Config> CrossingConfigs(const Config& config);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_SIMULATION_H_
