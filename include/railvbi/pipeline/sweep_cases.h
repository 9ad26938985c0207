#ifndef RAILVBI_PIPELINE_SWEEP_CASES_H_
#define RAILVBI_PIPELINE_SWEEP_CASES_H_

#include <string>
#include <utility>
#include <vector>

#include "railvbi/io/config.h"
#include "railvbi/io/sweep.h"

namespace railvbi {

// One case of a sweep: a point of the grid and one repetition.
struct SweepCase {
  int index = 0;     // 0-based, in the sweep's order
  std::string name;  // "case-0001": its folder and its results.csv `case`
  int repeat = 0;    // 0-based
  // Sweep::VaryingKeys() -> this case's value as YAML text (results.csv's columns).
  std::vector<std::pair<std::string, std::string>> values;
};

// The cases of a sweep: the cartesian product of its axes (the first axis varies slowest, a
// zip group advances its keys together), each repeated `repeat` times (innermost).
std::vector<SweepCase> ExpandSweep(const Sweep& sweep);

// The cases of shard `shard` (1-based) of `num_shards`: every num_shards-th case from the
// shard-th, so the shards partition the sweep and each gets a mix of the grid.
std::vector<SweepCase> ShardCases(const std::vector<SweepCase>& cases, int shard, int num_shards);

// The resolved config of one case: the base config with the sweep's `set`, then the case's
// values, then the methods (filter.methods and run.stages: the filter's methods asked for,
// and the paper's filter whenever smoother or calibrate is, which start from it). With
// repeat > 1 every repetition derives its own track.seed and measurement.seed from the
// case's (the same seeds for the same repetition at every grid point: common random numbers).
// Throws InputError naming the sweep, the case and its values when the config is not valid.
Config ResolveCase(const Sweep& sweep, const SweepCase& sweep_case);

// A seed derived from `seed` for one stream (`salt`) of one repetition (SplitMix64).
std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t salt, int repeat);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_SWEEP_CASES_H_
