#include "railvbi/io/csv_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "railvbi/core/input_error.h"

namespace railvbi {
namespace {

std::string Trim(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path, const std::set<std::string>& may_be_nan) {
  return Read(path, [&may_be_nan](const std::string& column) { return may_be_nan.count(column); });
}

CsvTable CsvTable::Read(const std::string& path,
                        const std::function<bool(const std::string& column)>& may_be_nan) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file (missing or unreadable)");
  CsvTable table;
  table.source_ = path;
  std::string line;
  int line_number = 0;
  while (table.header_.empty() && std::getline(in, line)) {
    ++line_number;
    if (Trim(line).empty()) continue;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line = line.substr(3);
    table.header_ = SplitFields(line);
  }
  if (table.header_.empty()) throw InputError(path + ": empty file, expected a header line");
  for (size_t i = 0; i < table.header_.size(); ++i) {
    const std::string& name = table.header_[i];
    const auto first = std::find(table.header_.begin(), table.header_.end(), name);
    if (name.empty() || first != table.header_.begin() + static_cast<std::ptrdiff_t>(i)) {
      const std::string again =
          name.empty()
              ? ""
              : " again (column " + std::to_string(first - table.header_.begin() + 1) + ")";
      throw InputError(path + ":" + std::to_string(line_number) + ": header column " +
                       std::to_string(i + 1) + ": expected a unique name, found '" + name + "'" +
                       again);
    }
  }
  std::vector<std::vector<double>> values(table.header_.size());
  std::vector<bool> nan_allowed(table.header_.size());
  for (size_t i = 0; i < nan_allowed.size(); ++i) nan_allowed[i] = may_be_nan(table.header_[i]);
  while (std::getline(in, line)) {
    ++line_number;
    if (Trim(line).empty()) continue;
    const std::vector<std::string> fields = SplitFields(line);
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    if (fields.size() != table.header_.size()) {
      throw InputError(where + "expected " + std::to_string(table.header_.size()) +
                       " fields as in the header, found " + std::to_string(fields.size()));
    }
    for (size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double v = fields[i].empty() ? std::numeric_limits<double>::quiet_NaN()
                                         : std::strtod(fields[i].c_str(), &end);
      const bool allowed_nan = std::isnan(v) && nan_allowed[i];
      if ((end != nullptr && *end != '\0') || (!std::isfinite(v) && !allowed_nan)) {
        throw InputError(where + "column '" + table.header_[i] +
                         "': expected a finite number, found '" + fields[i] + "'");
      }
      values[i].push_back(v);
    }
  }
  table.rows_ = static_cast<int>(values.front().size());
  for (size_t i = 0; i < values.size(); ++i) {
    table.columns_[table.header_[i]] = Eigen::Map<const Eigen::VectorXd>(
        values[i].data(), static_cast<Eigen::Index>(values[i].size()));
  }
  return table;
}

const Eigen::VectorXd& CsvTable::Column(const std::string& name) const {
  auto it = columns_.find(name);
  if (it == columns_.end()) {
    std::string names;
    for (const std::string& h : header_) names += (names.empty() ? "" : ", ") + h;
    throw InputError(source_ + ": expected a column '" + name + "', found only " + names);
  }
  return it->second;
}

}  // namespace railvbi
