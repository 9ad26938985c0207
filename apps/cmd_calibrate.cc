#include <cstdio>
#include <filesystem>

#include "command.h"
#include "flags.h"
#include "railvbi/evaluate/parameter_figure.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/parameters_files.h"
#include "railvbi/io/smoother_files.h"
#include "railvbi/pipeline/calibrate_stage.h"
#include "railvbi/pipeline/smoothing_inputs.h"

namespace railvbi::app {
namespace {

// The report's calibrated parameters as the figure takes them (SI units).
CalibratedParameters FigureData(const CalibrationOutcome& o, const ParameterReport& r,
                                const std::optional<ParameterVector>& truth) {
  CalibratedParameters data;
  if (truth) data.truth.emplace();
  for (size_t i = 0; i < r.calibrated.size(); ++i) {
    const ModelParameter p = r.calibrated[i].parameter;
    const double estimate = o.Estimate(r.calibrated[i]);
    data.names.push_back(r.calibrated[i].Name());
    data.estimate.push_back(estimate);
    data.estimate_std.push_back(estimate * r.theta_std(static_cast<Eigen::Index>(i)));
    data.nominal.push_back(o.nominal(p));
    if (truth) data.truth->push_back((*truth)(p));
  }
  return data;
}

int RunCalibrateCommand(const RepeatedFlags& repeated) {
  namespace fs = std::filesystem;
  Progress progress("calibrate");
  progress.Stage("read config, measurements and the filter's estimate");
  const Config config = LoadConfig(FLAGS_config, repeated.set);
  const std::vector<SmoothingCrossing> crossings =
      LoadSmoothingInputs(config, repeated.measurements, repeated.init);
  OutputFolder folder((fs::path(FLAGS_out) / "calibrate").string(), CalibrationFileNames(),
                      FLAGS_force);
  std::string per_crossing;
  for (const std::string& name : config.calibration.per_crossing)
    per_crossing += (per_crossing.empty() ? "" : ", ") + name;
  if (!per_crossing.empty()) per_crossing += " per crossing; ";
  progress.Stage("solve with " + std::to_string(config.calibration.parameters.size()) +
                 " parameters free (" + per_crossing + CrossingsSummary(crossings) + ")");
  const CalibrationOutcome outcome = RunCalibration(config, crossings);
  progress.Stage("write " + FLAGS_out + "/calibrate");
  const std::optional<ParameterVector> truth =
      crossings.front().simulated ? std::optional<ParameterVector>(TrueParameterValues(config))
                                  : std::nullopt;
  WriteSmootherOutputs(outcome.smoother, ConfigToYaml(config), &folder);
  folder.Write("parameters.json",
               [&](std::ostream& out) { out << ParametersJson(outcome, truth); });
  if (outcome.report) {  // without the covariance there are no error bars to draw
    folder.WriteFile("plots/parameters.svg", [&](const std::string& path) {
      WriteFigureSvg(ParameterFigure(FigureData(outcome, *outcome.report, truth)), path);
    });
  }
  folder.Commit();
  progress.Done();
  if (outcome.report) {
    const ParameterReport& r = *outcome.report;
    std::printf("%-6s %14s %14s %14s%s\n", "name", "nominal", "estimate", "std",
                truth ? "           true" : "");
    for (size_t i = 0; i < r.calibrated.size(); ++i) {
      const ModelParameter p = r.calibrated[i].parameter;
      const double estimate = outcome.Estimate(r.calibrated[i]);
      std::printf("%-6s %14.6g %14.6g %14.3g", r.calibrated[i].Name().c_str(), outcome.nominal(p),
                  estimate, estimate * r.theta_std(static_cast<Eigen::Index>(i)));
      if (truth) std::printf(" %14.6g", (*truth)(p));
      std::printf("\n");
    }
    for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
    std::printf("identifiability: %s\n", r.verdict.c_str());
  }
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
