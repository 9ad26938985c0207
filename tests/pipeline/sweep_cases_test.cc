// A sweep's cases: the grid's expansion, the shards, and each case's resolved config.

#include "railvbi/pipeline/sweep_cases.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Pair;

const std::string kBase = std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml";

Sweep Parse(const std::string& text) {
  return ParseSweep("base: " + kBase + "\n" + text, "s.yaml", "");
}

TEST(SweepCases, CartesianProductWithTheFirstAxisSlowestAndRepeatsInnermost) {
  const Sweep sweep = Parse(
      "methods: [filter]\nrepeat: 2\naxes:\n  run.speed_kmh: [150, 200, 250]\n"
      "  measurement.noise_level: [0.01, 0.05]\n");
  const std::vector<SweepCase> cases = ExpandSweep(sweep);
  ASSERT_EQ(cases.size(), 12u);
  EXPECT_EQ(cases[0].name, "case-0001");
  EXPECT_EQ(cases[11].name, "case-0012");
  EXPECT_THAT(cases[0].values,
              ElementsAre(Pair("run.speed_kmh", "150"), Pair("measurement.noise_level", "0.01")));
  EXPECT_EQ(cases[1].values, cases[0].values);
  EXPECT_EQ(cases[1].repeat, 1);
  EXPECT_THAT(cases[2].values,
              ElementsAre(Pair("run.speed_kmh", "150"), Pair("measurement.noise_level", "0.05")));
  EXPECT_THAT(cases[4].values[0], Pair("run.speed_kmh", "200"));
  std::set<std::vector<std::pair<std::string, std::string>>> points;
  for (const SweepCase& c : cases) points.insert(c.values);
  EXPECT_EQ(points.size(), 6u);  // every grid point, once per repetition
}

TEST(SweepCases, ZipGroupsAdvanceTogether) {
  const Sweep sweep = Parse(
      "methods: [filter]\naxes: {measurement.noise_level: [0.01, 0.05]}\n"
      "zip:\n  - {track.wavelength_m: [10, 20, 30], run.speed_kmh: [100, 250, 300]}\n");
  const std::vector<SweepCase> cases = ExpandSweep(sweep);
  ASSERT_EQ(cases.size(), 6u);  // 2 x 3, not 2 x 3 x 3
  for (const SweepCase& c : cases) {
    const std::string& lambda = c.values[1].second;
    const std::string& speed = c.values[2].second;
    EXPECT_TRUE((lambda == "10" && speed == "100") || (lambda == "20" && speed == "250") ||
                (lambda == "30" && speed == "300"))
        << lambda << " with " << speed;
  }
}

TEST(SweepCases, ShardsPartitionTheCases) {
  const Sweep sweep =
      Parse("methods: [filter]\nrepeat: 3\naxes: {run.speed_kmh: [1, 2, 3, 4, 5]}\n");
  const std::vector<SweepCase> cases = ExpandSweep(sweep);
  for (int n = 1; n <= 7; ++n) {
    std::multiset<int> seen;
    for (int i = 1; i <= n; ++i) {
      for (const SweepCase& c : ShardCases(cases, i, n)) seen.insert(c.index);
    }
    ASSERT_EQ(seen.size(), cases.size()) << n << " shards";
    for (const SweepCase& c : cases) EXPECT_EQ(seen.count(c.index), 1u) << n << " shards";
  }
}

TEST(SweepCases, ResolvedConfigHasTheSetTheValuesAndTheMethods) {
  const Sweep sweep = Parse(
      "methods: [filter_no_vbi, smoother]\naxes: {run.speed_kmh: [150, 200]}\n"
      "set: {estimator.parameter_factors.k: 0.8}\n");
  const std::vector<SweepCase> cases = ExpandSweep(sweep);
  const Config c = ResolveCase(sweep, cases[1]);
  EXPECT_EQ(c.run.speed_kmh, 200.0);
  EXPECT_EQ(c.estimator.parameter_factors.k, 0.8);
  // The smoother starts from the paper's filter, so it runs too; calibrate was not asked for.
  EXPECT_THAT(c.filter.methods, ElementsAre("vbi", "no_vbi"));
  EXPECT_THAT(c.run.stages, ElementsAre("filter", "smoother"));
}

TEST(SweepCases, RepetitionsDeriveTheirSeedsAndDrawsTheSameAtEveryGridPoint) {
  const Sweep sweep = Parse(
      "methods: [filter]\nrepeat: 20\naxes: {run.speed_kmh: [150, 200]}\n"
      "uniform: {estimator.parameter_factors.k: [0.8, 1.2]}\n");
  const std::vector<SweepCase> cases = ExpandSweep(sweep);
  std::set<std::uint64_t> track_seeds, noise_seeds;
  std::set<std::string> draws;
  for (int r = 0; r < 20; ++r) {
    const SweepCase& at150 = cases[r];
    const SweepCase& at200 = cases[20 + r];
    const Config a = ResolveCase(sweep, at150), b = ResolveCase(sweep, at200);
    EXPECT_EQ(a.track.seed, b.track.seed);  // common random numbers across the grid
    EXPECT_EQ(a.measurement.seed, b.measurement.seed);
    EXPECT_EQ(a.estimator.parameter_factors.k, b.estimator.parameter_factors.k);
    EXPECT_GE(a.estimator.parameter_factors.k, 0.8);
    EXPECT_LE(a.estimator.parameter_factors.k, 1.2);
    track_seeds.insert(a.track.seed);
    noise_seeds.insert(a.measurement.seed);
    draws.insert(at150.values.back().second);
  }
  EXPECT_EQ(track_seeds.size(), 20u);
  EXPECT_EQ(noise_seeds.size(), 20u);
  EXPECT_EQ(draws.size(), 20u);
  // Another sweep seed, other repetitions.
  const Sweep other =
      Parse("methods: [filter]\nrepeat: 20\nseed: 5\naxes: {run.speed_kmh: [150, 200]}\n");
  EXPECT_NE(ResolveCase(other, ExpandSweep(other)[0]).track.seed,
            ResolveCase(sweep, cases[0]).track.seed);
}

TEST(SweepCases, OneRepetitionKeepsTheBaseSeeds) {
  const Sweep sweep = Parse("methods: [filter]\naxes: {run.speed_kmh: [150]}\n");
  const Config c = ResolveCase(sweep, ExpandSweep(sweep)[0]);
  EXPECT_EQ(c.track.seed, 1u);
  EXPECT_EQ(c.measurement.seed, 1u);
}

TEST(SweepCases, AnInvalidCaseIsNamedWithItsValues) {
  const Sweep sweep = Parse("methods: [filter]\naxes: {run.speed_kmh: [150, -5]}\n");
  try {
    ResolveCase(sweep, ExpandSweep(sweep)[1]);
    FAIL() << "a negative speed was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("case-0002 (run.speed_kmh=-5)"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("must be > 0"));
  }
}

}  // namespace
}  // namespace railvbi
