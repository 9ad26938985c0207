#ifndef RAILVBI_PIPELINE_COMPARE_STAGE_H_
#define RAILVBI_PIPELINE_COMPARE_STAGE_H_

#include <string>
#include <utility>
#include <vector>

#include "railvbi/evaluate/comparison_figures.h"
#include "railvbi/io/config.h"
#include "railvbi/io/metrics_files.h"
#include "railvbi/io/output_folder.h"

namespace railvbi {

// The front axle's evaluated range: evaluate.range_m, or where both axles are on the bridge
// (x_front in [Lc, n L]).
std::pair<double, double> EvaluatedRange(const Config& config);

struct ComparisonReport {
  MethodMetrics metrics;
  std::vector<std::pair<std::string, Figure>> figures;  // file name (plots/...) and figure
};

// Scores every estimate against the truth (MODEL.md 10) on one common grid (EvaluateProfiles:
// the truth's figures are the same in every row) and draws the comparison figures. `measured`
// may be null (no measurements figure). Throws InputError when an estimate does not cover the
// evaluated range.
ComparisonReport CompareWithTruth(const Config& config, const ProfileSeries& truth,
                                  const Crossing* measured,
                                  const std::vector<NamedProfile>& estimates);

// Every method folder (filter, filter_no_vbi, inertial, axlebox, smoother, calibrate) with a
// profile.csv under each of `dirs`. Throws InputError when there is none.
std::vector<NamedProfile> FindEstimates(const std::vector<std::string>& dirs);

// The files of `compare`.
std::vector<std::string> CompareFileNames();

// Writes metrics.json, metrics.md and the figures into `folder`, uncommitted.
void WriteComparison(const ComparisonReport& report, OutputFolder* folder);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_COMPARE_STAGE_H_
