#ifndef RAILVBI_IO_SWEEP_H_
#define RAILVBI_IO_SWEEP_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace railvbi {

// One dimension of a sweep's grid: one key (an `axes` entry) or several keys whose lists
// advance together (a `zip` group). values[i][k] is key k's i-th value, as YAML text.
struct SweepAxis {
  std::vector<std::string> keys;
  std::vector<std::vector<std::string>> values;
};

// A key drawn per repetition, uniformly in [min, max] (e.g. the estimator's parameter factors
// of a Monte Carlo validation: random starts).
struct UniformDraw {
  std::string key;
  double min = 0.0, max = 0.0;
};

// A sweep file (docs/experiments.md): a base config, the methods to score, the grid of cases
// and the Monte Carlo repetitions of each.
struct Sweep {
  std::string source;  // the sweep file, for messages
  std::string base;    // the base config (relative paths resolved against the sweep's folder)
  // Any of filter, filter_no_vbi, inertial, axlebox (the filter's methods), smoother, calibrate.
  std::vector<std::string> methods;
  int repeat = 1;
  std::uint64_t seed = 0;       // mixed into the repetitions' derived seeds and draws
  std::vector<SweepAxis> axes;  // the `axes` entries in file order, then the `zip` groups
  std::vector<std::pair<std::string, std::string>> set;  // key -> YAML text, for every case
  std::vector<UniformDraw> uniform;

  // The keys that vary between cases (the axes' keys, then the drawn ones): results.csv's
  // columns after `case`.
  std::vector<std::string> VaryingKeys() const;
};

// The method names a sweep accepts.
const std::vector<std::string>& SweepMethodNames();

// Reads a sweep file. Throws InputError listing every problem at once (file:line:col, the key,
// what was expected and what was found): unknown sweep keys, config keys that do not exist
// (with the nearest valid one), unknown methods, lists of different lengths in a zip group, a
// key given twice, a repeat below 1, a draw whose range is not [min, max] with min <= max.
Sweep LoadSweep(const std::string& path);
// The same from text; `directory` resolves a relative `base`.
Sweep ParseSweep(const std::string& yaml_text, const std::string& source_name,
                 const std::string& directory);

// The sweep as YAML that ParseSweep reads back to the same sweep (base as given to it).
std::string SweepToYaml(const Sweep& sweep);

}  // namespace railvbi

#endif  // RAILVBI_IO_SWEEP_H_
