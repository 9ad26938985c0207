#include "railvbi/io/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "railvbi/core/input_error.h"
#include "railvbi/core/nearest_name.h"
#include "railvbi/io/config_yaml.h"

namespace railvbi {
namespace {

const std::vector<std::string> kSweepKeys = {"base", "methods", "repeat", "seed",
                                             "axes", "zip",     "set",    "uniform"};

// A node as YAML text on one line: what `--set key=value` would say.
std::string FlowText(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Flow << node;
  return out.c_str();
}

class SweepReader {
 public:
  SweepReader(std::string source, std::string directory)
      : source_(std::move(source)), directory_(std::move(directory)) {}

  Sweep Read(const std::string& text) {
    const YAML::Node root = ParseYaml(text, source_);
    if (!root.IsMap()) {
      throw InputError(source_ + ": expected a map with base, methods, axes, ..., found " +
                       (root.IsNull() ? std::string("nothing") : std::string("no map")));
    }
    Sweep sweep;
    sweep.source = source_;
    for (const auto& entry : root) {
      const std::string key = entry.first.Scalar();
      if (std::find(kSweepKeys.begin(), kSweepKeys.end(), key) == kSweepKeys.end()) {
        Problem(entry.first, key,
                "unknown key; did you mean '" + NearestName(key, kSweepKeys) +
                    "'? (a config key belongs under set, axes or zip)");
      }
    }
    ReadBase(root, &sweep);
    ReadMethods(root, &sweep);
    ReadCounts(root, &sweep);
    if (const YAML::Node axes = Map(root, "axes")) {
      for (const auto& entry : axes) {
        SweepAxis axis;
        axis.keys.push_back(ConfigKey(entry.first, "axes"));
        for (const std::string& v : Values(entry.second, "axes." + axis.keys[0]))
          axis.values.push_back({v});
        if (!axis.values.empty()) sweep.axes.push_back(axis);
      }
    }
    if (root["zip"]) ReadZip(root["zip"], &sweep);
    if (const YAML::Node set = Map(root, "set")) {
      for (const auto& entry : set) {
        sweep.set.emplace_back(ConfigKey(entry.first, "set"), FlowText(entry.second));
      }
    }
    if (const YAML::Node uniform = Map(root, "uniform")) {
      for (const auto& entry : uniform) ReadDraw(entry.first, entry.second, &sweep);
    }
    if (problems_.empty()) CheckEachKeyOnce(sweep);
    if (!problems_.empty()) {
      std::string message;
      for (const std::string& p : problems_) message += (message.empty() ? "" : "\n") + p;
      throw InputError(message);
    }
    return sweep;
  }

 private:
  std::string Where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return source_;
    std::ostringstream out;
    out << source_ << ":" << mark.line + 1 << ":" << mark.column + 1;
    return out.str();
  }
  void Problem(const YAML::Node& node, const std::string& key, const std::string& text) {
    problems_.push_back(Where(node) + ": " + key + ": " + text);
  }

  // root[key] when it is a map; a problem when it is anything else but absent.
  YAML::Node Map(const YAML::Node& root, const char* key) {
    const YAML::Node node = root[key];
    if (!node || node.IsNull()) return YAML::Node();
    if (!node.IsMap()) {
      Problem(node, key, "expected a map of config keys, found " + Kind(node));
      return YAML::Node();
    }
    return node;
  }
  static std::string Kind(const YAML::Node& node) {
    return node.IsScalar() ? "'" + node.Scalar() + "'" : node.IsSequence() ? "a list" : "a map";
  }

  // A config key path, checked against the config's keys.
  std::string ConfigKey(const YAML::Node& key_node, const std::string& section) {
    const std::string key = key_node.Scalar();
    if (key == "filter.methods" || key == "run.stages") {
      Problem(key_node, section + "." + key,
              "set by the sweep's methods (each case runs what they need)");
    } else if (std::find(config_keys_.begin(), config_keys_.end(), key) == config_keys_.end()) {
      Problem(key_node, section + "." + key,
              "not a config key; did you mean '" + NearestName(key, config_keys_) + "'?");
    }
    return key;
  }

  std::vector<std::string> Values(const YAML::Node& list, const std::string& key) {
    std::vector<std::string> values;
    if (!list.IsSequence() || list.size() == 0) {
      Problem(list, key, "expected a list of one or more values, found " + Kind(list));
      return values;
    }
    for (const YAML::Node& v : list) values.push_back(FlowText(v));
    return values;
  }

  void ReadBase(const YAML::Node& root, Sweep* sweep) {
    const YAML::Node base = root["base"];
    if (!base || !base.IsScalar() || base.Scalar().empty()) {
      problems_.push_back(source_ + ": base: expected the path of a config, found " +
                          (base ? Kind(base) : std::string("nothing")));
      return;
    }
    const std::filesystem::path path(base.Scalar());
    sweep->base = path.is_absolute() || directory_.empty()
                      ? path.string()
                      : (std::filesystem::path(directory_) / path).lexically_normal().string();
  }

  void ReadMethods(const YAML::Node& root, Sweep* sweep) {
    const YAML::Node methods = root["methods"];
    if (!methods || !methods.IsSequence() || methods.size() == 0) {
      problems_.push_back(source_ + ": methods: expected a list of methods among " + MethodList() +
                          ", found " + (methods ? Kind(methods) : std::string("nothing")));
      return;
    }
    const std::vector<std::string>& valid = SweepMethodNames();
    for (const YAML::Node& m : methods) {
      const std::string name = m.IsScalar() ? m.Scalar() : "";
      if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
        Problem(m, "methods",
                "expected one of " + MethodList() + ", found " + Kind(m) + " (did you mean '" +
                    NearestName(name, valid) + "'?)");
      } else if (std::find(sweep->methods.begin(), sweep->methods.end(), name) !=
                 sweep->methods.end()) {
        Problem(m, "methods", "'" + name + "' is listed twice");
      } else {
        sweep->methods.push_back(name);
      }
    }
  }
  static std::string MethodList() {
    std::string list;
    for (const std::string& m : SweepMethodNames()) list += (list.empty() ? "" : ", ") + m;
    return list;
  }

  void ReadCounts(const YAML::Node& root, Sweep* sweep) {
    if (const YAML::Node repeat = root["repeat"]) {
      int value = 0;
      if (!repeat.IsScalar() || !YAML::convert<int>::decode(repeat, value) || value < 1) {
        Problem(repeat, "repeat", "expected a whole number >= 1, found " + Kind(repeat));
      }
      sweep->repeat = value;
    }
    if (const YAML::Node seed = root["seed"]) {
      std::uint64_t value = 0;
      if (!seed.IsScalar() || seed.Scalar().find('-') != std::string::npos ||
          !YAML::convert<std::uint64_t>::decode(seed, value)) {
        Problem(seed, "seed", "expected a non-negative whole number, found " + Kind(seed));
      }
      sweep->seed = value;
    }
  }

  void ReadZip(const YAML::Node& zip, Sweep* sweep) {
    if (!zip.IsSequence()) {
      Problem(zip, "zip",
              "expected a list of groups ({key: [values], key: [values]}), found " + Kind(zip));
      return;
    }
    for (const YAML::Node& group : zip) {
      if (!group.IsMap() || group.size() == 0) {
        Problem(group, "zip", "expected a group {key: [values], ...}, found " + Kind(group));
        continue;
      }
      SweepAxis axis;
      std::vector<std::vector<std::string>> lists;
      for (const auto& entry : group) {
        axis.keys.push_back(ConfigKey(entry.first, "zip"));
        lists.push_back(Values(entry.second, "zip." + axis.keys.back()));
      }
      for (size_t k = 1; k < lists.size(); ++k) {
        if (lists[k].size() != lists[0].size()) {
          Problem(group, "zip",
                  "the lists of a group advance together, so they must have the same length: " +
                      axis.keys[0] + " has " + std::to_string(lists[0].size()) + ", " +
                      axis.keys[k] + " has " + std::to_string(lists[k].size()));
          return;
        }
      }
      for (size_t i = 0; i < lists[0].size(); ++i) {
        std::vector<std::string> values;
        for (const auto& list : lists) values.push_back(list[i]);
        axis.values.push_back(values);
      }
      if (!axis.values.empty()) sweep->axes.push_back(axis);
    }
  }

  void ReadDraw(const YAML::Node& key_node, const YAML::Node& range, Sweep* sweep) {
    UniformDraw draw;
    draw.key = ConfigKey(key_node, "uniform");
    const bool ok = range.IsSequence() && range.size() == 2 &&
                    YAML::convert<double>::decode(range[0], draw.min) &&
                    YAML::convert<double>::decode(range[1], draw.max) && std::isfinite(draw.min) &&
                    std::isfinite(draw.max) && draw.min <= draw.max;
    if (!ok) {
      Problem(range, "uniform." + draw.key,
              "expected [min, max], finite, with min <= max, found " + FlowText(range));
      return;
    }
    sweep->uniform.push_back(draw);
  }

  void CheckEachKeyOnce(const Sweep& sweep) {
    std::set<std::string> seen;
    const auto once = [&](const std::string& key) {
      if (!seen.insert(key).second) {
        problems_.push_back(source_ + ": " + key +
                            ": given more than once among axes, zip, set and uniform");
      }
    };
    for (const SweepAxis& axis : sweep.axes) {
      for (const std::string& key : axis.keys) once(key);
    }
    for (const auto& [key, value] : sweep.set) once(key);
    for (const UniformDraw& draw : sweep.uniform) once(draw.key);
  }

  std::string source_, directory_;
  std::vector<std::string> config_keys_ = ConfigKeyPaths();
  std::vector<std::string> problems_;
};

}  // namespace

const std::vector<std::string>& SweepMethodNames() {
  static const std::vector<std::string> names = {"filter",  "filter_no_vbi", "inertial",
                                                 "axlebox", "smoother",      "calibrate"};
  return names;
}

std::vector<std::string> Sweep::VaryingKeys() const {
  std::vector<std::string> keys;
  for (const SweepAxis& axis : axes) keys.insert(keys.end(), axis.keys.begin(), axis.keys.end());
  for (const UniformDraw& draw : uniform) keys.push_back(draw.key);
  return keys;
}

Sweep ParseSweep(const std::string& yaml_text, const std::string& source_name,
                 const std::string& directory) {
  return SweepReader(source_name, directory).Read(yaml_text);
}

Sweep LoadSweep(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot read the sweep file (missing or unreadable)");
  std::stringstream text;
  text << file.rdbuf();
  return ParseSweep(text.str(), path, std::filesystem::path(path).parent_path().string());
}

std::string SweepToYaml(const Sweep& sweep) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap << YAML::Key << "base" << YAML::Value << sweep.base;
  out << YAML::Key << "methods" << YAML::Value << YAML::Flow << sweep.methods;
  out << YAML::Key << "repeat" << YAML::Value << sweep.repeat;
  out << YAML::Key << "seed" << YAML::Value << sweep.seed;
  // A value is written back as the YAML it was read from.
  const auto value = [&out](const std::string& text) { out << YAML::Load(text); };
  out << YAML::Key << "axes" << YAML::Value << YAML::BeginMap;
  for (const SweepAxis& axis : sweep.axes) {
    if (axis.keys.size() != 1) continue;
    out << YAML::Key << axis.keys[0] << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : axis.values) value(v[0]);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap << YAML::Key << "zip" << YAML::Value << YAML::BeginSeq;
  for (const SweepAxis& axis : sweep.axes) {
    if (axis.keys.size() == 1) continue;
    out << YAML::BeginMap;
    for (size_t k = 0; k < axis.keys.size(); ++k) {
      out << YAML::Key << axis.keys[k] << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& v : axis.values) value(v[k]);
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, v] : sweep.set) {
    out << YAML::Key << key << YAML::Value;
    value(v);
  }
  out << YAML::EndMap << YAML::Key << "uniform" << YAML::Value << YAML::BeginMap;
  for (const UniformDraw& draw : sweep.uniform) {
    out << YAML::Key << draw.key << YAML::Value << YAML::Flow << YAML::BeginSeq << draw.min
        << draw.max << YAML::EndSeq;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace railvbi
