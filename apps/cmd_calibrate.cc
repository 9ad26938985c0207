#include <cstdio>
#include <filesystem>
#include <optional>

#include "command.h"
#include "flags.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/parameters_files.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/odometer_scale_search.h"
#include "railvbi/pipeline/smoothing_inputs.h"

namespace railvbi::app {
namespace {

int RunCalibrateCommand(const RepeatedFlags& repeated) {
  namespace fs = std::filesystem;
  Progress progress("calibrate");
  progress.Stage("read config, measurements and the filter's estimate");
  Config config = LoadConfig(FLAGS_config, repeated.set);
  std::vector<SmoothingCrossing> crossings =
      LoadSmoothingInputs(config, repeated.measurements, repeated.init);
  OutputFolder folder((fs::path(FLAGS_out) / "calibrate").string(), CalibrationFileNames(),
                      FLAGS_force);
  std::optional<SolverReport::OdometerScale> odometer;
  if (!config.measurement.odometer_scale_range.empty()) {
    progress.Stage("estimate measurement.odometer_scale (a calibration per point)");
    odometer = SearchOdometerScale(config, repeated.measurements, repeated.init,
                                   [](const std::string& line) { std::printf("  %s\n", line.c_str()); });
    config.measurement.odometer_scale = odometer->estimate;
    crossings = LoadSmoothingInputs(config, repeated.measurements, repeated.init);
  }
  std::string per_crossing;
  for (const std::string& name : config.calibration.per_crossing)
    per_crossing += (per_crossing.empty() ? "" : ", ") + name;
  if (!per_crossing.empty()) per_crossing += " per crossing; ";
  progress.Stage("solve with " + std::to_string(config.calibration.parameters.size()) +
                 " parameters free (" + per_crossing + CrossingsSummary(crossings) + ")");
  CalibrationOutcome outcome = RunCalibration(config, crossings);
  outcome.smoother.report.odometer_scale = odometer;
  progress.Stage("write " + FLAGS_out + "/calibrate");
  const std::optional<ParameterVector> truth =
      crossings.front().simulated ? std::optional<ParameterVector>(TrueParameterValues(config))
                                  : std::nullopt;
  WriteCalibrationOutputs(outcome, truth, ConfigToYaml(config), &folder);
  folder.Commit();
  progress.Done();
  std::printf("%s", ParameterTable(outcome, truth).c_str());
  return FinishSolve(
      "calibrate", outcome.smoother.report,
      FLAGS_out + "/calibrate/{profile.csv, parameters.json, solver.json, run.yaml, plots/}");
}

}  // namespace

const Command& CalibrateCommand() {
  static const Command command = {
      "calibrate",
      "the batch smoother that also estimates calibration.parameters: calibrate/parameters.json",
      "railvbi calibrate --config C --measurements M [--measurements M2 ...] [--init DIR ...]\n"
      "                  --out DIR [--force]\n"
      "  As smooth, with calibration.parameters (default [k, mc, E]) free under the prior\n"
      "  calibration.prior_sigma, shared by every crossing. Writes DIR/calibrate/{profile.csv, "
      "parameters.json,\n"
      "  solver.json, run.yaml, plots/parameters.svg} (the figure: each estimate over its truth,\n"
      "  or over its nominal, with 2-sigma bars). Exit 1 when the solver does not converge.",
      {"config", "out", "force", "init"},
      true,
      true,
      RunCalibrateCommand};
  return command;
}

}  // namespace railvbi::app
