#include <filesystem>

#include "command.h"
#include "flags.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/smoother_files.h"
#include "railvbi/pipeline/smoother_stage.h"
#include "railvbi/pipeline/smoothing_inputs.h"

namespace railvbi::app {
namespace {

int RunSmoothCommand(const RepeatedFlags& repeated) {
  namespace fs = std::filesystem;
  Progress progress("smooth");
  progress.Stage("read config, measurements and the filter's estimate");
  const Config config = LoadConfig(FLAGS_config, repeated.set);
  const std::vector<SmoothingCrossing> crossings =
      LoadSmoothingInputs(config, repeated.measurements, repeated.init);
  OutputFolder folder((fs::path(FLAGS_out) / "smoother").string(), SmootherFileNames(),
                      FLAGS_force);
  progress.Stage("solve (" + CrossingsSummary(crossings) + ")");
  const SmootherOutcome outcome = RunSmoother(config, crossings);
  progress.Stage("write " + FLAGS_out + "/smoother");
  WriteSmootherOutputs(outcome, ConfigToYaml(config), &folder);
  folder.Commit();
  progress.Done();
  return FinishSolve("smooth", outcome.report,
                     FLAGS_out + "/smoother/{profile.csv, solver.json, run.yaml}");
}

}  // namespace

const Command& SmoothCommand() {
  static const Command command = {
      "smooth",
      "the Ceres batch smoother with the parameters fixed: smoother/profile.csv, solver.json",
      "railvbi smooth --config C --measurements M [--measurements M2 ...] [--init DIR ...]\n"
      "               --out DIR [--force]\n"
      "  M is a measurements.csv or a folder holding one; several crossings (each with its\n"
      "  own speed profile) make one problem sharing the profile, aligned by x. DIR of --init\n"
      "  is the --out of a `filter` run on M (its filter/estimate.csv starts the solve), one\n"
      "  per --measurements; without --init the paper's filter runs first. Exit 1 when the\n"
      "  solver does not converge (the files are written, solver.json says why).",
      {"config", "out", "force", "init"},
      true,
      true,
      RunSmoothCommand};
  return command;
}

}  // namespace railvbi::app
