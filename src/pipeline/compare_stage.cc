#include "railvbi/pipeline/compare_stage.h"

#include <filesystem>

#include "railvbi/core/input_error.h"
#include "railvbi/io/estimate_files.h"

namespace railvbi {

std::pair<double, double> EvaluatedRange(const Config& config) {
  if (config.evaluate.range_m.size() == 2) {
    return {config.evaluate.range_m[0], config.evaluate.range_m[1]};
  }
  return {config.vehicle.axle_spacing_m(), config.bridge.length_m()};
}

ComparisonReport CompareWithTruth(const Config& config, const ProfileSeries& truth,
                                  const Crossing* measured,
                                  const std::vector<NamedProfile>& estimates) {
  const auto [x0, x1] = EvaluatedRange(config);
  ProfileMetricsOptions options;
  options.grid_spacing_m = config.evaluate.grid_spacing_m;
  options.shortest_wavelength_m = config.evaluate.shortest_wavelength_m;
  ComparisonReport report;
  // One grid for all, so that the truth's figures are the same in every row.
  const std::vector<ProfileMetrics> metrics = EvaluateProfiles(estimates, truth, x0, x1, options);
  for (size_t i = 0; i < estimates.size(); ++i) {
    report.metrics.emplace_back(estimates[i].method, metrics[i]);
  }
  report.figures.emplace_back("plots/profile.svg",
                              ProfileComparisonFigure(truth, estimates, x0, x1));
  report.figures.emplace_back("plots/error.svg", ProfileErrorFigure(truth, estimates, x0, x1));
  report.figures.emplace_back(
      "plots/psd.svg", ProfilePsdFigure(truth, estimates, x0, x1, config.evaluate.grid_spacing_m,
                                        config.evaluate.shortest_wavelength_m));
  if (measured != nullptr) {
    report.figures.emplace_back("plots/measurements.svg", MeasurementsFigure(*measured));
  }
  return report;
}

std::vector<NamedProfile> FindEstimates(const std::vector<std::string>& dirs) {
  static const char* const kMethods[] = {"filter",  "filter_no_vbi", "inertial",
                                         "axlebox", "smoother",      "calibrate"};
  std::vector<NamedProfile> found;
  for (const std::string& dir : dirs) {
    for (const char* method : kMethods) {
      const std::filesystem::path csv = std::filesystem::path(dir) / method / "profile.csv";
      if (!std::filesystem::exists(csv)) continue;
      const ProfileFile file = ReadProfileCsv(csv.string());
      std::string name = method;
      for (const NamedProfile& other : found) {
        if (other.method == name) name += " (" + dir + ")";
      }
      found.push_back({name, {file.x_m, file.R_m, file.R_std_m}});
    }
  }
  if (found.empty()) {
    std::string list;
    for (const std::string& d : dirs) list += (list.empty() ? "" : ", ") + d;
    throw InputError(
        "--estimates: expected method folders (filter/, smoother/, ...) with a "
        "profile.csv under " +
        list + ", found none");
  }
  return found;
}

std::vector<std::string> CompareFileNames() {
  return {"metrics.json",    "metrics.md",    "plots/profile.svg",
          "plots/error.svg", "plots/psd.svg", "plots/measurements.svg"};
}

void WriteComparison(const ComparisonReport& report, OutputFolder* folder) {
  folder->Write("metrics.json", [&](std::ostream& out) { out << MetricsJson(report.metrics); });
  folder->Write("metrics.md", [&](std::ostream& out) { out << MetricsMarkdown(report.metrics); });
  for (const auto& [name, figure] : report.figures) {
    // (A structured binding is captured by an init-capture: C++17 cannot name it in a lambda.)
    folder->WriteFile(name, [&figure = figure](const std::string& path) {
      WriteFigureSvg(figure, path);
    });
  }
}

}  // namespace railvbi
