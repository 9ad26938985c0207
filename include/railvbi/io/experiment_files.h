#ifndef RAILVBI_IO_EXPERIMENT_FILES_H_
#define RAILVBI_IO_EXPERIMENT_FILES_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace railvbi {

// What the experiment runner records of one case when its run ends (case.json, written last:
// a case folder without it did not finish).
struct CaseRecord {
  bool ok = false;
  int exit_code = 0;
  std::string message;  // why it failed; empty when ok
  double wall_s = 0.0;
};

std::string CaseRecordJson(const CaseRecord& record);
// The record in `path`; nothing when the file is missing or not a record.
std::optional<CaseRecord> ReadCaseRecord(const std::string& path);

// Named fields of one JSON object, each as text (numbers as the file wrote them, null as "").
using Fields = std::vector<std::pair<std::string, std::string>>;

// metrics.json: per method (in the file's order) its scalar fields. Throws InputError naming
// the file when it is not a metrics.json.
std::vector<std::pair<std::string, Fields>> ReadMethodMetrics(const std::string& path);
// parameters.json: per calibrated parameter its name and scalar fields (estimate, std, ...),
// and the identifiability verdict (empty when there is none). Throws InputError as above.
struct ParameterFields {
  std::vector<std::pair<std::string, Fields>> parameters;
  std::string verdict;
};
ParameterFields ReadParameterFields(const std::string& path);
// solver.json's termination, iterations, final_cost and model fit (its verdict as `model_fit`,
// each channel's `<channel>_reduced_chi_square` and `<channel>_ljung_box_p`); nothing when the
// file is missing.
Fields ReadSolverFields(const std::string& path);

// A results table: named columns and text cells.
struct ResultTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  int Column(const std::string& name) const;  // its index, or -1
};

// As CSV (RFC 4180: a cell with a comma, a quote or a line break is quoted).
std::string ResultTableCsv(const ResultTable& table);
// Reads a results.csv. Throws InputError naming the file and line for a malformed one.
ResultTable ReadResultTableCsv(const std::string& path);

}  // namespace railvbi

#endif  // RAILVBI_IO_EXPERIMENT_FILES_H_
