#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "command.h"
#include "flags.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/parameters_files.h"
#include "railvbi/io/simulation_files.h"
#include "railvbi/io/smoother_files.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/compare_stage.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/run_pipeline.h"

namespace railvbi::app {
namespace {

// Without --config, `run` uses the shipped default: configs/default.yaml here, or in the
// source tree the program was built from.
std::string ConfigPath() {
  if (!FLAGS_config.empty()) return FLAGS_config;
  if (std::filesystem::exists("configs/default.yaml")) return "configs/default.yaml";
  return std::string(RAILVBI_SOURCE_DIR) + "/configs/default.yaml";
}

int RunPipeline(const RepeatedFlags& repeated) {
  Progress progress("run");
  progress.Stage("read config " + ConfigPath());
  const Config config = LoadConfig(ConfigPath(), repeated.set);
  // Every folder is checked before any work, so a refused --out costs nothing. The first
  // crossing's files are where a single crossing's are; the others' in crossing-K/.
  namespace fs = std::filesystem;
  const size_t num_crossings = std::max<size_t>(1, config.run.speeds_kmh.size());
  std::vector<std::unique_ptr<OutputFolder>> simulation_folders;
  std::vector<std::vector<std::unique_ptr<OutputFolder>>> filter_folders;
  for (size_t i = 0; i < num_crossings; ++i) {
    const std::string dir =
        i == 0 ? FLAGS_out : (fs::path(FLAGS_out) / ("crossing-" + std::to_string(i + 1))).string();
    simulation_folders.push_back(
        std::make_unique<OutputFolder>(dir, SimulationFileNames(), FLAGS_force));
    filter_folders.push_back(MakeFilterOutputFolders(dir, FLAGS_force));
  }
  OutputFolder smoother_folder((fs::path(FLAGS_out) / "smoother").string(), SmootherFileNames(),
                               FLAGS_force);
  OutputFolder calibrate_folder((fs::path(FLAGS_out) / "calibrate").string(),
                                CalibrationFileNames(), FLAGS_force);
  OutputFolder compare_folder(FLAGS_out, CompareFileNames(), FLAGS_force);

  const PipelineResult result =
      RunPipeline(config, [&progress](const std::string& what) { progress.Stage(what); });
  progress.Stage("write " + FLAGS_out);
  // Every folder written, then all committed at once: a run that fails or is stopped while
  // writing leaves none of its outputs. A folder this run did not write (no smoother, say)
  // loses an earlier run's files at the commit.
  std::vector<OutputFolder*> outputs = {&smoother_folder, &calibrate_folder, &compare_folder};
  for (size_t i = 0; i < result.crossings.size(); ++i) {
    const CrossingRun& crossing = result.crossings[i];
    WriteSimulationFiles(crossing.config, crossing.simulated, simulation_folders[i].get());
    WriteFilterOutputs(crossing.estimates, ConfigToYaml(crossing.config), filter_folders[i]);
    outputs.push_back(simulation_folders[i].get());
    for (const auto& folder : filter_folders[i]) outputs.push_back(folder.get());
  }
  if (result.smoother) {
    WriteSmootherOutputs(*result.smoother, ConfigToYaml(config), &smoother_folder);
  }
  const ParameterVector truth = TrueParameterValues(config);
  if (result.calibration) {
    WriteCalibrationOutputs(*result.calibration, truth, ConfigToYaml(config), &calibrate_folder);
  }
  WriteComparison(result.report, &compare_folder);
  CommitAll(outputs);
  progress.Done();

  for (const std::string& note : result.notes) std::printf("note: %s\n", note.c_str());
  std::printf("%s", MetricsMarkdown(result.report.metrics).c_str());
  if (result.calibration) {
    std::printf("\n## Calibrated parameters (calibrate/parameters.json)\n\n%s",
                ParameterTable(*result.calibration, truth).c_str());
  }
  std::string plots = FLAGS_out + "/plots/";
  if (result.calibration) plots += " and " + FLAGS_out + "/calibrate/plots/";
  std::printf(
      "\nwrote %s: simulation files, one folder per method, metrics.json, metrics.md; plots in "
      "%s\n",
      FLAGS_out.c_str(), plots.c_str());
  // The outputs are written either way: solver.json says why a solve did not converge.
  for (const auto& [name, report] :
       {std::pair{"smoother", result.smoother ? &result.smoother->report : nullptr},
        std::pair{"calibrate",
                  result.calibration ? &result.calibration->smoother.report : nullptr}}) {
    if (report != nullptr && !(report->converged && report->usable)) {
      std::fprintf(stderr, "railvbi run: the %s did not converge (%s: %s)\n", name,
                   report->termination.c_str(), report->message.c_str());
      return kExitFailed;
    }
  }
  return kExitOk;
}

}  // namespace

const Command& RunCommand() {
  static const Command command = {
      "run",
      "the whole pipeline on one config: simulate, filter, smooth, calibrate, compare",
      "railvbi run [--config C] --out DIR [--force] [--set key.path=value]...\n"
      "  Without --config: configs/default.yaml. Runs run.stages (default: filter, smoother,\n"
      "  calibrate) on a simulated crossing, writes into DIR what simulate, filter, smooth,\n"
      "  calibrate and compare write, and prints the error table of every method and the\n"
      "  calibrated parameters. With run.speeds_kmh, one crossing per speed (the first in DIR,\n"
      "  the others in DIR/crossing-K/), smoothed and calibrated jointly. Exit 1 when the\n"
      "  smoother or the calibrator does not converge.",
      {"out", "force", "config_optional"},
      true,
      false,
      RunPipeline};
  return command;
}

}  // namespace railvbi::app
