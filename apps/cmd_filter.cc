#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "command.h"
#include "flags.h"
#include "railvbi/core/input_error.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/measured_crossing.h"

namespace railvbi::app {
namespace {

// --measurements names a measurements.csv or the folder that holds one.
std::string MeasurementsFile(const std::string& flag) {
  const std::filesystem::path path(flag);
  return std::filesystem::is_directory(path) ? (path / "measurements.csv").string() : flag;
}

int RunFilterCommand(const RepeatedFlags& repeated) {
  Progress progress("filter");
  progress.Stage("read config and measurements");
  const Config config = LoadConfig(FLAGS_config, repeated.set);
  if (repeated.measurements.size() != 1) {
    throw InputError("flag --measurements: expected exactly one for `filter`, found " +
                     std::to_string(repeated.measurements.size()));
  }
  const std::string measurements = MeasurementsFile(repeated.measurements.front());
  const MeasuredCrossing measured = LoadMeasuredCrossing(config, measurements);
  const Crossing& crossing = measured.crossing;
  const MeasurementNoise& noise = measured.noise;
  const Eigen::Matrix2d& P = noise.covariance;
  const auto folders = MakeFilterOutputFolders(FLAGS_out, FLAGS_force);
  progress.Stage("run " + std::to_string(config.filter.methods.size()) + " methods over " +
                 std::to_string(crossing.num_samples()) + " samples");
  std::vector<std::string> notes;
  const std::vector<MethodEstimate> estimates = RunFilterMethods(config, crossing, P, &notes);
  progress.Stage("write " + FLAGS_out);
  WriteFilterOutputs(estimates, ConfigToYaml(config), folders);
  std::vector<OutputFolder*> outputs;
  for (const auto& folder : folders) outputs.push_back(folder.get());
  CommitAll(outputs);
  progress.Done();
  if (!measured.note.empty()) notes.insert(notes.begin(), measured.note);
  for (const std::string& note : notes) std::printf("note: %s\n", note.c_str());
  std::printf("measurement noise (%s): yc_dd_mps2 %.4g m/s^2, theta_dd_radps2 %.4g rad/s^2\n",
              noise.source.c_str(), std::sqrt(P(0, 0)), std::sqrt(P(1, 1)));
  for (const MethodEstimate& e : estimates) {
    std::printf("wrote %s/%s/{estimate.csv, profile.csv, run.yaml}\n", FLAGS_out.c_str(),
                e.method.c_str());
  }
  return kExitOk;
}

}  // namespace

const Command& FilterCommand() {
  static const Command command = {
      "filter",
      "the paper's Kalman filter with unknown inputs, the no-VBI filter and the baselines",
      "railvbi filter --config C --measurements M --out DIR [--force] [--set key=value]...\n"
      "  M is a measurements.csv or a folder holding one. Writes DIR/filter/, "
      "DIR/filter_no_vbi/,\n  DIR/inertial/, DIR/axlebox/ (per filter.methods), each with "
      "estimate.csv, profile.csv, run.yaml.",
      {"config", "out", "force"},
      true,
      true,
      RunFilterCommand};
  return command;
}

}  // namespace railvbi::app
