#include "railvbi/io/estimate_files.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "railvbi/core/input_error.h"
#include "railvbi/io/csv_reader.h"
#include "railvbi/io/csv_writer.h"

namespace railvbi {

std::vector<std::string> EstimateFileNames() { return {"estimate.csv", "profile.csv", "run.yaml"}; }

void WriteMethodEstimate(const MethodEstimate& e, const std::string& run_yaml,
                         OutputFolder* folder) {
  std::vector<CsvColumn> columns = {
      {"t_s", e.t_s}, {"x_front_m", e.x_front_m}, {"R_f_m", e.R_f_m}, {"R_r_m", e.R_r_m}};
  for (size_t i = 0; i < e.state_names.size(); ++i) {
    columns.push_back({e.state_names[i], e.states.col(static_cast<Eigen::Index>(i))});
  }
  folder->Write("estimate.csv", [&](std::ostream& out) { WriteCsv(columns, out); });
  folder->Write("profile.csv", [&](std::ostream& out) {
    WriteCsv({{"x_m", e.x_front_m}, {"R_m", e.R_f_m}}, out);
  });
  folder->Write("run.yaml", [&](std::ostream& out) { out << run_yaml; });
}

MethodEstimate ReadMethodEstimate(const std::string& path, const std::string& method) {
  const CsvTable table = CsvTable::Read(path);
  MethodEstimate e;
  e.method = method;
  e.t_s = table.Column("t_s");
  e.x_front_m = table.Column("x_front_m");
  e.R_f_m = table.Column("R_f_m");
  e.R_r_m = table.Column("R_r_m");
  for (const std::string& name : table.header()) {
    if (name != "t_s" && name != "x_front_m" && name != "R_f_m" && name != "R_r_m") {
      e.state_names.push_back(name);
    }
  }
  e.states.resize(table.num_rows(), static_cast<Eigen::Index>(e.state_names.size()));
  for (size_t i = 0; i < e.state_names.size(); ++i) {
    e.states.col(static_cast<Eigen::Index>(i)) = table.Column(e.state_names[i]);
  }
  return e;
}

ProfileFile ReadProfileCsv(const std::string& path) {
  const CsvTable table = CsvTable::Read(path, {"R_std_m"});
  ProfileFile p{table.Column("x_m"), table.Column("R_m"),
                table.Has("R_std_m") ? table.Column("R_std_m") : Eigen::VectorXd()};
  for (Eigen::Index i = 1; i < p.x_m.size(); ++i) {
    if (!(p.x_m(i) > p.x_m(i - 1))) {
      throw InputError(path + ": x_m must increase, found " + std::to_string(p.x_m(i)) + " after " +
                       std::to_string(p.x_m(i - 1)) + " (data row " + std::to_string(i + 1) + ")");
    }
  }
  return p;
}

std::optional<Eigen::Matrix2d> ReadRecordedMeasurementCovariance(
    const std::string& measurements_csv) {
  const std::filesystem::path run_yaml =
      std::filesystem::path(measurements_csv).parent_path() / "run.yaml";
  if (!std::filesystem::exists(run_yaml)) return std::nullopt;
  try {
    const YAML::Node p = YAML::LoadFile(run_yaml.string())["provenance"]["measurement_covariance"];
    if (!p || !p.IsSequence() || p.size() != 2) return std::nullopt;
    Eigen::Matrix2d P;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) P(i, j) = p[i][j].as<double>();
    }
    return P;
  } catch (const YAML::Exception& e) {
    throw InputError(run_yaml.string() + ": cannot read provenance.measurement_covariance (" +
                     e.msg + ")");
  }
}

}  // namespace railvbi
