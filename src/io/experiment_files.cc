#include "railvbi/io/experiment_files.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "railvbi/core/input_error.h"
#include "railvbi/io/json_text.h"

namespace railvbi {
namespace {

// JSON is YAML (1.2), so yaml-cpp reads the files the commands wrote.
YAML::Node LoadJson(const std::string& path, const char* what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": expected " + what + ", found a file that does not read (" + e.msg +
                     ")");
  }
}

std::string ScalarText(const YAML::Node& node) {
  if (!node.IsScalar()) return "";
  const std::string& text = node.Scalar();
  return text == "null" || text == "~" ? "" : text;
}

Fields ScalarFields(const YAML::Node& object) {
  Fields fields;
  for (const auto& entry : object) {
    if (entry.second.IsScalar() || entry.second.IsNull())  // null: an undefined figure
      fields.emplace_back(entry.first.Scalar(), ScalarText(entry.second));
  }
  return fields;
}

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace

std::string CaseRecordJson(const CaseRecord& r) {
  std::ostringstream out;
  out << "{\"ok\": " << (r.ok ? "true" : "false") << ", \"exit_code\": " << r.exit_code
      << ", \"message\": " << JsonString(r.message) << ", \"wall_s\": " << JsonNumber(r.wall_s)
      << "}\n";
  return out.str();
}

std::optional<CaseRecord> ReadCaseRecord(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const YAML::Node node = YAML::LoadFile(path);
    CaseRecord r;
    r.ok = node["ok"].as<bool>();
    r.exit_code = node["exit_code"].as<int>();
    r.message = node["message"].as<std::string>();
    r.wall_s = node["wall_s"].as<double>();
    return r;
  } catch (const YAML::Exception&) {
    return std::nullopt;  // a record cut short: the case did not finish
  }
}

std::vector<std::pair<std::string, Fields>> ReadMethodMetrics(const std::string& path) {
  const YAML::Node root = LoadJson(path, "a metrics.json");
  if (!root.IsMap()) throw InputError(path + ": expected a metrics.json object");
  std::vector<std::pair<std::string, Fields>> methods;
  for (const auto& entry : root) {
    const std::string name = entry.first.Scalar();
    if (name == "truth" || !entry.second.IsMap()) continue;
    methods.emplace_back(name, ScalarFields(entry.second));
  }
  return methods;
}

ParameterFields ReadParameterFields(const std::string& path) {
  const YAML::Node root = LoadJson(path, "a parameters.json");
  if (!root.IsMap() || !root["parameters"].IsSequence())
    throw InputError(path + ": expected a parameters.json with a list of parameters");
  ParameterFields out;
  for (const YAML::Node& p : root["parameters"]) {
    Fields fields = ScalarFields(p);
    std::string name;
    for (auto it = fields.begin(); it != fields.end(); ++it) {
      if (it->first == "name") {
        name = it->second;
        fields.erase(it);
        break;
      }
    }
    out.parameters.emplace_back(name, fields);
  }
  const YAML::Node identifiability = root["identifiability"];
  if (identifiability.IsMap() && identifiability["verdict"])
    out.verdict = ScalarText(identifiability["verdict"]);
  return out;
}

Fields ReadSolverFields(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  const YAML::Node root = LoadJson(path, "a solver.json");
  Fields fields;
  for (const char* name :
       {"termination", "iterations", "final_cost", "missing_samples", "downweighted_samples",
        "roughness_mean_square"}) {
    if (root.IsMap() && root[name]) fields.emplace_back(name, ScalarText(root[name]));
  }
  const YAML::Node fit = root.IsMap() ? root["model_fit"] : YAML::Node();
  if (fit && fit.IsMap()) {
    fields.emplace_back("model_fit", ScalarText(fit["verdict"]));
    for (const auto& entry : fit) {
      if (!entry.second.IsMap()) continue;
      for (const char* name : {"reduced_chi_square", "ljung_box_p"})
        fields.emplace_back(entry.first.Scalar() + "_" + name, ScalarText(entry.second[name]));
    }
  }
  const YAML::Node sigma = root.IsMap() ? root["measurement_sigma"] : YAML::Node();
  if (sigma && sigma.IsMap()) {
    for (const char* channel : {"yc_dd_mps2", "theta_dd_radps2"})
      if (sigma[channel])
        fields.emplace_back(std::string(channel) + "_sigma", ScalarText(sigma[channel]));
    if (root["measurement_sigma_source"])
      fields.emplace_back("measurement_sigma_source", ScalarText(root["measurement_sigma_source"]));
  }
  const YAML::Node prior = root.IsMap() ? root["profile_prior"] : YAML::Node();
  if (prior && prior.IsMap() && prior["Av_m2radpm"])
    fields.emplace_back("profile_prior_Av_m2radpm", ScalarText(prior["Av_m2radpm"]));
  return fields;
}

int ResultTable::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::string ResultTableCsv(const ResultTable& table) {
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + CsvCell(cells[i]);
    out += "\n";
  };
  line(table.columns);
  for (const auto& row : table.rows) line(row);
  return out;
}

ResultTable ReadResultTableCsv(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot read the results file (missing or unreadable)");
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  // Splits RFC 4180 records: quoted cells may hold commas, quotes ("") and line breaks.
  std::vector<std::vector<std::string>> records(1, std::vector<std::string>(1));
  bool quoted = false;
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    std::string& cell = records.back().back();
    if (quoted) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        if (ch == '\n') ++line;
        cell += ch;
      }
    } else if (ch == '"' && cell.empty()) {
      quoted = true;
    } else if (ch == ',') {
      records.back().emplace_back();
    } else if (ch == '\n') {
      ++line;
      records.emplace_back(1);
    } else if (ch != '\r') {
      cell += ch;
    }
  }
  if (quoted) throw InputError(path + ":" + std::to_string(line) + ": a quoted cell is not closed");
  if (records.back().size() == 1 && records.back()[0].empty()) records.pop_back();
  if (records.empty()) throw InputError(path + ": expected a header line, found an empty file");
  ResultTable table;
  table.columns = records[0];
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.columns.size()) {
      throw InputError(path + ": row " + std::to_string(r) + ": expected " +
                       std::to_string(table.columns.size()) + " fields, found " +
                       std::to_string(records[r].size()));
    }
    table.rows.push_back(records[r]);
  }
  return table;
}

}  // namespace railvbi
