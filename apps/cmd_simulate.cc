#include <cmath>
#include <cstdio>

#include "command.h"
#include "flags.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/simulation_files.h"
#include "railvbi/pipeline/simulation.h"

namespace railvbi::app {
namespace {

double Rms(const Eigen::VectorXd& v) { return std::sqrt(v.squaredNorm() / v.size()); }

int RunSimulate(const RepeatedFlags& repeated) {
  Progress progress("simulate");
  progress.Stage("read config " + FLAGS_config);
  const Config config = LoadConfig(FLAGS_config, repeated.set);
  OutputFolder folder(FLAGS_out, SimulationFileNames(), FLAGS_force);
  progress.Stage("simulate the crossing");
  const SimulatedCrossing crossing = SimulateFromConfig(config);
  progress.Stage("write " + FLAGS_out);
  WriteSimulationFiles(config, crossing, &folder);
  folder.Commit();
  progress.Done();

  const Crossing& m = crossing.measured;
  const CrossingTruth& t = crossing.truth;
  std::printf("crossing: %d samples over %.3f s, %.1f -> %.1f km/h\n", m.num_samples(),
              m.t_s(m.num_samples() - 1), m.v_mps(0) * 3.6, m.v_mps(m.num_samples() - 1) * 3.6);
  std::printf("truth model: %d bridge modes (first %.3f Hz), fidelity %s\n",
              static_cast<int>(crossing.truth_frequencies_hz.size()),
              crossing.truth_frequencies_hz(0),
              config.run.fidelity == Fidelity::kFull ? "full" : "paper");
  std::printf("%-18s %14s %14s\n", "channel", "rms", "noise sigma");
  std::printf("%-18s %14.6g %14.6g\n", "yc_dd_mps2", Rms(t.qdd.col(0)), crossing.noise[0].sigma);
  std::printf("%-18s %14.6g %14.6g\n", "theta_dd_radps2", Rms(t.qdd.col(1)),
              crossing.noise[1].sigma);
  std::printf("profile under the front axle: rms %.3f mm, peak %.3f mm\n", Rms(t.R_f_m) * 1e3,
              t.R_f_m.cwiseAbs().maxCoeff() * 1e3);
  for (Eigen::Index p = 0; p < t.bridge_response_m.cols(); ++p) {
    std::printf("mid-span %d: peak deflection %.3f mm\n", static_cast<int>(p + 1),
                t.bridge_response_m.col(p).maxCoeff() * 1e3);
  }
  std::printf("wrote %s/{measurements.csv, truth.csv, profile_truth.csv, run.yaml}\n",
              FLAGS_out.c_str());
  return kExitOk;
}

}  // namespace

const Command& SimulateCommand() {
  static const Command command = {
      "simulate",
      "simulate a crossing: measurements.csv, truth.csv, profile_truth.csv, run.yaml",
      "railvbi simulate --config C --out DIR [--force] [--set key.path=value]...\n"
      "  Refuses to replace existing outputs in DIR without --force.",
      {"config", "out", "force"},
      true,
      false,
      RunSimulate};
  return command;
}

}  // namespace railvbi::app
