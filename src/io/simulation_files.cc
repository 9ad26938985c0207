#include "railvbi/io/simulation_files.h"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "railvbi/io/config_yaml.h"
#include "railvbi/io/csv_writer.h"

namespace railvbi {
namespace {

std::vector<CsvColumn> MeasurementColumns(const Crossing& m) {
  std::vector<CsvColumn> columns = {
      {"t_s", m.t_s},       {"x_front_m", m.x_front_m},   {"v_mps", m.v_mps},
      {"a_mps2", m.a_mps2}, {"yc_dd_mps2", m.yc_dd_mps2}, {"theta_dd_radps2", m.theta_dd_radps2}};
  if (m.has_wheel_channels()) {
    columns.insert(columns.end(), {{"wheel_f_dd_mps2", m.wheel_f_dd_mps2},
                                   {"wheel_r_dd_mps2", m.wheel_r_dd_mps2},
                                   {"stroke_f_m", m.stroke_f_m},
                                   {"stroke_r_m", m.stroke_r_m}});
  }
  return columns;
}

std::vector<CsvColumn> TruthColumns(const SimulatedCrossing& s) {
  const CrossingTruth& t = s.truth;
  std::vector<CsvColumn> columns = {
      {"t_s", s.measured.t_s},      {"x_front_m", s.measured.x_front_m},
      {"R_f_m", t.R_f_m},           {"R_r_m", t.R_r_m},
      {"yc_m", t.q.col(0)},         {"theta_rad", t.q.col(1)},
      {"yc_d_mps", t.qd.col(0)},    {"theta_d_radps", t.qd.col(1)},
      {"yc_dd_mps2", t.qdd.col(0)}, {"theta_dd_radps2", t.qdd.col(1)}};
  for (Eigen::Index p = 0; p < t.bridge_response_m.cols(); ++p) {
    const std::string id = std::to_string(p + 1);
    columns.push_back({"u_mid" + id + "_m", t.bridge_response_m.col(p)});
    columns.push_back({"u_dd_mid" + id + "_mps2", t.bridge_response_mps2.col(p)});
  }
  for (Eigen::Index n = 2; n < t.q.cols(); ++n) {
    columns.push_back({"qb" + std::to_string(n - 1), t.q.col(n)});
  }
  for (Eigen::Index n = 2; n < t.q.cols(); ++n) {
    columns.push_back({"qb" + std::to_string(n - 1) + "_d", t.qd.col(n)});
  }
  return columns;
}

YAML::Node Provenance(const SimulatedCrossing& s) {
  YAML::Node p;
  p["command"] = "simulate";
  p["samples"] = s.measured.num_samples();
  p["duration_s"] = s.measured.t_s(s.measured.num_samples() - 1);
  for (int i = 0; i < s.truth_frequencies_hz.size(); ++i) {
    p["truth_frequencies_hz"].push_back(s.truth_frequencies_hz(i));
  }
  for (double x : s.bridge_response_points_m) p["bridge_response_points_m"].push_back(x);
  for (const ChannelNoise& n : s.noise) p["noise_sigma"][n.channel] = n.sigma;
  // The paper's measurement covariance P = diag(sigma_yc^2, sigma_theta^2) of the two car-body
  // channels, as the filter uses it.
  YAML::Node covariance;
  for (int i = 0; i < 2; ++i) {
    YAML::Node row;
    row.SetStyle(YAML::EmitterStyle::Flow);
    for (int j = 0; j < 2; ++j) row.push_back(i == j ? s.noise[i].sigma * s.noise[i].sigma : 0.0);
    covariance.push_back(row);
  }
  p["measurement_covariance"] = covariance;
  return p;
}

}  // namespace

std::vector<std::string> SimulationFileNames() {
  return {"measurements.csv", "truth.csv", "profile_truth.csv", "run.yaml"};
}

void WriteSimulationFiles(const Config& config, const SimulatedCrossing& crossing,
                          OutputFolder* folder) {
  folder->Write("measurements.csv",
                [&](std::ostream& out) { WriteCsv(MeasurementColumns(crossing.measured), out); });
  folder->Write("truth.csv", [&](std::ostream& out) { WriteCsv(TruthColumns(crossing), out); });
  folder->Write("profile_truth.csv", [&](std::ostream& out) {
    WriteCsv({{"x_m", crossing.profile_x_m}, {"R_m", crossing.profile_R_m}}, out);
  });
  folder->Write("run.yaml",
                [&](std::ostream& out) { out << ConfigToYaml(config, Provenance(crossing)); });
}

}  // namespace railvbi
