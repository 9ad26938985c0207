#include "railvbi/pipeline/sweep_cases.h"

#include <glog/logging.h>

#include <algorithm>
#include <cstdio>

#include "railvbi/core/input_error.h"
#include "railvbi/io/config_yaml.h"

namespace railvbi {
namespace {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// FNV-1a: a key's stream of draws, the same on every platform (unlike std::hash).
std::uint64_t KeyHash(const std::string& key) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char ch : key) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001B3ull;
  return h;
}

// Streams of derived numbers, one per use.
constexpr std::uint64_t kTrackSeedSalt = 1;
constexpr std::uint64_t kNoiseSeedSalt = 2;

std::string DoubleText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

bool Contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

// What each sweep method asks of a case: the filter's method names and run.stages.
std::vector<std::string> MethodOverrides(const std::vector<std::string>& methods) {
  const std::vector<std::pair<std::string, std::string>> filter_methods = {
      {"filter", "vbi"},
      {"filter_no_vbi", "no_vbi"},
      {"inertial", "inertial"},
      {"axlebox", "axlebox"}};
  const bool solves = Contains(methods, "smoother") || Contains(methods, "calibrate");
  std::string filter, stages = "filter";
  for (const auto& [method, name] : filter_methods) {
    if (Contains(methods, method) || (method == "filter" && solves))
      filter += (filter.empty() ? "" : ", ") + name;
  }
  for (const char* stage : {"smoother", "calibrate"}) {
    if (Contains(methods, stage)) stages += std::string(", ") + stage;
  }
  return {"filter.methods=[" + filter + "]", "run.stages=[" + stages + "]"};
}

}  // namespace

std::uint64_t DeriveSeed(std::uint64_t seed, std::uint64_t salt, int repeat) {
  return SplitMix64(SplitMix64(seed ^ SplitMix64(salt)) + static_cast<std::uint64_t>(repeat));
}

std::vector<SweepCase> ExpandSweep(const Sweep& sweep) {
  std::vector<SweepCase> cases;
  std::vector<size_t> at(sweep.axes.size(), 0);  // the grid point, one digit per axis
  while (true) {
    for (int r = 0; r < sweep.repeat; ++r) {
      SweepCase c;
      c.index = static_cast<int>(cases.size());
      char name[32];
      std::snprintf(name, sizeof name, "case-%04d", c.index + 1);
      c.name = name;
      c.repeat = r;
      for (size_t a = 0; a < sweep.axes.size(); ++a) {
        for (size_t k = 0; k < sweep.axes[a].keys.size(); ++k)
          c.values.emplace_back(sweep.axes[a].keys[k], sweep.axes[a].values[at[a]][k]);
      }
      for (const UniformDraw& draw : sweep.uniform) {
        const std::uint64_t bits = DeriveSeed(sweep.seed, KeyHash(draw.key), r) >> 11;
        const double u = static_cast<double>(bits) / static_cast<double>(1ull << 53);
        c.values.emplace_back(draw.key, DoubleText(draw.min + (draw.max - draw.min) * u));
      }
      cases.push_back(std::move(c));
    }
    // The next grid point: the last axis advances fastest.
    size_t a = sweep.axes.size();
    while (a > 0 && ++at[a - 1] == sweep.axes[a - 1].values.size()) at[--a] = 0;
    if (a == 0) break;
  }
  return cases;
}

std::vector<SweepCase> ShardCases(const std::vector<SweepCase>& cases, int shard, int num_shards) {
  CHECK_GE(shard, 1);
  CHECK_LE(shard, num_shards);
  std::vector<SweepCase> mine;
  for (const SweepCase& c : cases) {
    if (c.index % num_shards == shard - 1) mine.push_back(c);
  }
  return mine;
}

Config ResolveCase(const Sweep& sweep, const SweepCase& sweep_case) {
  std::vector<std::string> overrides;
  for (const auto& [key, value] : sweep.set) overrides.push_back(key + "=" + value);
  for (const auto& [key, value] : sweep_case.values) overrides.push_back(key + "=" + value);
  for (const std::string& o : MethodOverrides(sweep.methods)) overrides.push_back(o);
  Config config;
  try {
    config = LoadConfig(sweep.base, overrides);
  } catch (const InputError& e) {
    std::string values;
    for (const auto& [key, value] : sweep_case.values)
      values += (values.empty() ? "" : ", ") + key + "=" + value;
    throw InputError(sweep.source + ": " + sweep_case.name + " (" +
                     (values.empty() ? "the base config" : values) + "): " + e.what());
  }
  if (sweep.repeat > 1) {
    const std::uint64_t mix = DeriveSeed(sweep.seed, 0, 0);
    config.track.seed = DeriveSeed(config.track.seed ^ mix, kTrackSeedSalt, sweep_case.repeat);
    config.measurement.seed =
        DeriveSeed(config.measurement.seed ^ mix, kNoiseSeedSalt, sweep_case.repeat);
  }
  return config;
}

}  // namespace railvbi
