#include "railvbi/pipeline/experiment_results.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

namespace fs = std::filesystem;

// One row before the columns are known: cells by column name, and the names in their order.
struct PendingRow {
  std::map<std::string, std::string> cells;
  std::vector<std::string> names;
  void Set(const std::string& name, const std::string& value) {
    if (cells.emplace(name, value).second) names.push_back(name);
  }
};

// The solved methods' subfolders.
const char* SolverFolder(const std::string& method) {
  if (method == "smoother") return "smoother";
  if (method == "calibrate") return "calibrate";
  return nullptr;
}

std::vector<PendingRow> CaseRows(const Sweep& sweep, const SweepCase& c, const fs::path& dir) {
  const std::optional<CaseRecord> record = ReadCaseRecord((dir / kCaseRecordFile).string());
  std::vector<std::pair<std::string, Fields>> metrics;
  std::string error = record ? record->message : "not run (no case.json in " + dir.string() + ")";
  if (record && fs::exists(dir / "metrics.json")) {
    try {
      metrics = ReadMethodMetrics((dir / "metrics.json").string());
    } catch (const InputError& e) {
      error = e.what();
    }
  }
  std::vector<PendingRow> rows;
  for (const std::string& method : sweep.methods) {
    PendingRow row;
    row.Set("case", c.name);
    for (const auto& [key, value] : c.values) row.Set(key, value);
    row.Set("repeat", std::to_string(c.repeat + 1));
    row.Set("method", method);
    std::string row_error = error;
    const auto found = std::find_if(metrics.begin(), metrics.end(),
                                    [&method](const auto& m) { return m.first == method; });
    if (found != metrics.end()) {
      for (const auto& [name, value] : found->second) row.Set(name, value);
    } else if (record && record->ok) {
      row_error = "no " + method + " in " + (dir / "metrics.json").string();
    }
    if (const char* folder = SolverFolder(method); folder != nullptr && record) {
      if (method == "calibrate" && fs::exists(dir / folder / "parameters.json")) {
        const ParameterFields p = ReadParameterFields((dir / folder / "parameters.json").string());
        for (const auto& [name, fields] : p.parameters) {
          for (const auto& [field, value] : fields) row.Set(name + "_" + field, value);
        }
        row.Set("identifiability", p.verdict);
      }
      for (const auto& [name, value] : ReadSolverFields((dir / folder / "solver.json").string()))
        row.Set(name, value);
    }
    row.Set("error", row_error);
    row.Set("wall_s", record ? std::to_string(record->wall_s) : "");
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

ResultTable CollectResults(const Sweep& sweep, const std::vector<SweepCase>& cases,
                           const std::function<std::string(const SweepCase&)>& case_dir) {
  std::vector<PendingRow> pending;
  for (const SweepCase& c : cases) {
    for (PendingRow& row : CaseRows(sweep, c, case_dir(c))) pending.push_back(std::move(row));
  }
  // Columns in the order they first appear, but `error` and `wall_s` last.
  ResultTable table;
  std::set<std::string> seen = {"error", "wall_s"};
  for (const PendingRow& row : pending) {
    for (const std::string& name : row.names) {
      if (seen.insert(name).second) table.columns.push_back(name);
    }
  }
  table.columns.push_back("error");
  table.columns.push_back("wall_s");
  for (const PendingRow& row : pending) {
    std::vector<std::string> cells;
    for (const std::string& name : table.columns) {
      const auto it = row.cells.find(name);
      cells.push_back(it == row.cells.end() ? "" : it->second);
    }
    table.rows.push_back(std::move(cells));
  }
  return table;
}

int CountFailedCases(const ResultTable& table) {
  const int error = table.Column("error"), name = table.Column("case");
  if (error < 0 || name < 0) return 0;
  std::set<std::string> failed;
  for (const auto& row : table.rows) {
    if (!row[error].empty()) failed.insert(row[name]);
  }
  return static_cast<int>(failed.size());
}

}  // namespace railvbi
