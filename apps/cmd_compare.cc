#include <cstdio>
#include <filesystem>

#include "command.h"
#include "flags.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/crossing_csv.h"
#include "railvbi/io/estimate_files.h"
#include "railvbi/pipeline/compare_stage.h"

namespace railvbi::app {
namespace {

int RunCompareCommand(const RepeatedFlags& repeated) {
  namespace fs = std::filesystem;
  Progress progress("compare");
  progress.Stage("read truth and estimates");
  if (FLAGS_truth.empty()) {
    throw InputError(
        "flag --truth: required by `railvbi compare` (the --out of a simulate), "
        "found nothing");
  }
  if (repeated.estimates.empty()) {
    throw InputError("flag --estimates: required by `railvbi compare`, found nothing");
  }
  const fs::path truth_dir(FLAGS_truth);
  const Config config = LoadConfig((truth_dir / "run.yaml").string(), repeated.set);
  const ProfileFile truth = ReadProfileCsv((truth_dir / "profile_truth.csv").string());
  const bool has_measurements = fs::exists(truth_dir / "measurements.csv");
  Crossing measured;
  if (has_measurements) measured = ReadCrossingCsv((truth_dir / "measurements.csv").string());
  const std::vector<NamedProfile> estimates = FindEstimates(repeated.estimates);
  OutputFolder folder(FLAGS_out, CompareFileNames(), FLAGS_force);
  progress.Stage("score " + std::to_string(estimates.size()) + " estimates and draw");
  const ComparisonReport report = CompareWithTruth(
      config, {truth.x_m, truth.R_m}, has_measurements ? &measured : nullptr, estimates);
  progress.Stage("write " + FLAGS_out);
  WriteComparison(report, &folder);
  folder.Commit();
  progress.Done();
  std::printf("%s", MetricsMarkdown(report.metrics).c_str());
  std::printf("\nwrote %s/{metrics.json, metrics.md, plots/}\n", FLAGS_out.c_str());
  return kExitOk;
}

}  // namespace

const Command& CompareCommand() {
  static const Command command = {
      "compare",
      "metrics and plots of estimates against the truth: metrics.json, metrics.md, plots/*.svg",
      "railvbi compare --truth DIR --estimates DIR [--estimates DIR]... --out DIR [--force]\n"
      "  --truth is the --out of a simulate (profile_truth.csv, run.yaml); every method folder\n"
      "  (filter/, filter_no_vbi/, inertial/, axlebox/, smoother/, calibrate/) under each\n"
      "  --estimates DIR is scored. The evaluated range and options come from the truth's\n"
      "  run.yaml (evaluate.*), which --set can override.",
      {"truth", "out", "force"},
      true,
      false,
      RunCompareCommand,
      true};
  return command;
}

}  // namespace railvbi::app
