#include "railvbi/io/config_yaml.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/nearest_name.h"
#include "railvbi/track/spectrum_profile.h"
#include "railvbi/track/track_spectrum.h"

namespace railvbi {
namespace {

template <class E>
using EnumNames = std::vector<std::pair<const char*, E>>;

const EnumNames<Fidelity> kFidelityNames = {{"paper", Fidelity::kPaper}, {"full", Fidelity::kFull}};
const EnumNames<StartState> kStartStateNames = {{"static", StartState::kStatic},
                                                {"rest", StartState::kRest}};
const EnumNames<Innovation> kInnovationNames = {{"projected", Innovation::kProjected},
                                                {"literal", Innovation::kLiteral}};
const EnumNames<MeasurementSigmaSource> kMeasurementSigmaSourceNames = {
    {"auto", MeasurementSigmaSource::kAuto}, {"estimated", MeasurementSigmaSource::kEstimated}};
const EnumNames<ReportedProfilePrior> kReportedProfilePriorNames = {
    {"spectrum", ReportedProfilePrior::kSpectrum}, {"roughness", ReportedProfilePrior::kRoughness}};
const EnumNames<FilterStart> kFilterStartNames = {{"static", FilterStart::kStatic},
                                                  {"paper", FilterStart::kPaper}};
const EnumNames<ProfileKind> kProfileNames = {{"sinusoid", ProfileKind::kSinusoid},
                                              {"spectrum", ProfileKind::kSpectrum},
                                              {"file", ProfileKind::kFile}};

// Every key of every section, written once: the reader and the writer both walk these.
// A visitor V offers Value(key, T*), Enum(key, E*, names) and Section(key, fn(V&)).
template <class V>
void VisitVehicle(V& v, VehicleParams& p) {
  v.Value("body_mass_kg", &p.body_mass_kg);
  v.Value("body_pitch_inertia_kgm2", &p.body_pitch_inertia_kgm2);
  v.Value("wheel_mass_front_kg", &p.wheel_mass_front_kg);
  v.Value("wheel_mass_rear_kg", &p.wheel_mass_rear_kg);
  v.Value("front_axle_to_cg_m", &p.front_axle_to_cg_m);
  v.Value("rear_axle_to_cg_m", &p.rear_axle_to_cg_m);
  v.Value("spring_front_Npm", &p.spring_front_Npm);
  v.Value("spring_rear_Npm", &p.spring_rear_Npm);
  v.Value("damper_front_Nspm", &p.damper_front_Nspm);
  v.Value("damper_rear_Nspm", &p.damper_rear_Nspm);
}

template <class V>
void VisitBridge(V& v, BridgeParams& p) {
  v.Value("spans", &p.spans);
  v.Value("span_length_m", &p.span_length_m);
  v.Value("mass_per_length_kgpm", &p.mass_per_length_kgpm);
  v.Value("youngs_modulus_Pa", &p.youngs_modulus_Pa);
  v.Value("second_moment_m4", &p.second_moment_m4);
  v.Value("damping_ratio", &p.damping_ratio);
  v.Value("pier_rotational_spring_Nmprad", &p.pier_rotational_spring_Nmprad);
}

template <class V>
void VisitTrack(V& v, TrackOptions& p) {
  v.Enum("profile", &p.profile, kProfileNames);
  v.Value("amplitude_mm", &p.amplitude_mm);
  v.Value("wavelength_m", &p.wavelength_m);
  v.Value("spectrum", &p.spectrum);
  v.Value("min_wavelength_m", &p.min_wavelength_m);
  v.Value("max_wavelength_m", &p.max_wavelength_m);
  v.Value("seed", &p.seed);
  v.Value("components", &p.components);
  v.Value("file", &p.file);
}

template <class V>
void VisitRun(V& v, RunOptions& p) {
  v.Value("speed_kmh", &p.speed_kmh);
  v.Value("acceleration_mps2", &p.acceleration_mps2);
  v.Value("speed_table", &p.speed_table);
  v.Value("speeds_kmh", &p.speeds_kmh);
  v.Value("start_x_m", &p.start_x_m);
  v.Enum("fidelity", &p.fidelity, kFidelityNames);
  v.Enum("start_state", &p.start_state, kStartStateNames);
  v.Value("time_step_s", &p.time_step_s);
  v.Value("modes_per_span", &p.modes_per_span);
  v.Value("tail_s", &p.tail_s);
  v.Value("stages", &p.stages);
}

template <class V>
void VisitMeasurement(V& v, MeasurementOptions& p) {
  v.Value("rate_hz", &p.rate_hz);
  v.Value("noise_level", &p.noise_level);
  v.Value("seed", &p.seed);
  v.Value("bridge_start_x_m", &p.bridge_start_x_m);
  v.Value("odometer_scale", &p.odometer_scale);
  v.Value("odometer_scale_range", &p.odometer_scale_range);
  v.Value("allow_gaps", &p.allow_gaps);
  v.Value("max_gap_s", &p.max_gap_s);
  v.Value("speed_window_s", &p.speed_window_s);
  v.Section("columns", [&p](V& s) {
    for (auto& [name, column] : p.columns) s.Value(name.c_str(), &column);
  });
}

template <class V>
void VisitEstimator(V& v, EstimatorOptions& p) {
  v.Value("modes_per_span", &p.modes_per_span);
  v.Enum("fidelity", &p.fidelity, kFidelityNames);
  v.Section("parameter_factors", [&p](V& f) {
    f.Value("k", &p.parameter_factors.k);
    f.Value("mc", &p.parameter_factors.mc);
    f.Value("E", &p.parameter_factors.E);
    f.Value("c", &p.parameter_factors.c);
    f.Value("zeta", &p.parameter_factors.zeta);
    f.Value("mb", &p.parameter_factors.mb);
    f.Value("kbs", &p.parameter_factors.kbs);
  });
}

template <class V>
void VisitFilter(V& v, FilterConfig& p) {
  v.Enum("innovation", &p.innovation, kInnovationNames);
  v.Enum("start", &p.start, kFilterStartNames);
  v.Value("methods", &p.methods);
  v.Value("process_noise", &p.process_noise);
  v.Value("initial_covariance", &p.initial_covariance);
  v.Value("measurement_sigma", &p.measurement_sigma);
  v.Enum("measurement_sigma_source", &p.measurement_sigma_source, kMeasurementSigmaSourceNames);
  v.Value("baseline_highpass_wavelength_m", &p.baseline_highpass_wavelength_m);
}

template <class V>
void VisitCalibration(V& v, CalibrationConfig& p) {
  v.Value("run_smoother", &p.run_smoother);
  v.Value("grid_spacing_m", &p.grid_spacing_m);
  v.Value("roughness_sigma_m", &p.roughness_sigma_m);
  v.Value("initial_bridge_sigma_m", &p.initial_bridge_sigma_m);
  v.Value("max_iterations", &p.solver.max_iterations);
  v.Value("function_tolerance", &p.solver.function_tolerance);
  v.Value("gradient_tolerance", &p.solver.gradient_tolerance);
  v.Value("parameter_tolerance", &p.solver.parameter_tolerance);
  v.Value("std_tolerance", &p.solver.std_tolerance);
  v.Value("huber_scale", &p.huber_scale);
  v.Value("max_reweightings", &p.max_reweightings);
  v.Value("measured_huber_scale", &p.measured_huber_scale);
  v.Value("formulation", &p.formulation);
  v.Value("modes_per_span", &p.modes_per_span);
  v.Value("substeps", &p.substeps);
  v.Value("profile_intervals", &p.profile_intervals);
  v.Enum("reported_profile_prior", &p.reported_profile_prior, kReportedProfilePriorNames);
  v.Value("coarse_modes_per_span", &p.coarse_modes_per_span);
  v.Value("profile_std", &p.profile_std);
  v.Value("threads", &p.threads);
  v.Value("parameters", &p.parameters);
  v.Value("per_crossing", &p.per_crossing);
  v.Section("prior_sigma", [&p](V& s) {
    for (auto& [name, sigma] : p.prior_sigma) s.Value(name.c_str(), &sigma);
  });
}

template <class V>
void VisitEvaluate(V& v, EvaluateOptions& p) {
  v.Value("range_m", &p.range_m);
  v.Value("shortest_wavelength_m", &p.shortest_wavelength_m);
  v.Value("grid_spacing_m", &p.grid_spacing_m);
}

template <class V>
void VisitOutput(V& v, OutputOptions& p) {
  v.Value("profile_spacing_m", &p.profile_spacing_m);
}

template <class V>
void VisitConfig(V& v, Config& c) {
  v.Section("vehicle", [&c](V& s) { VisitVehicle(s, c.vehicle); });
  v.Section("bridge", [&c](V& s) { VisitBridge(s, c.bridge); });
  v.Section("track", [&c](V& s) { VisitTrack(s, c.track); });
  v.Section("run", [&c](V& s) { VisitRun(s, c.run); });
  v.Section("measurement", [&c](V& s) { VisitMeasurement(s, c.measurement); });
  v.Section("estimator", [&c](V& s) { VisitEstimator(s, c.estimator); });
  v.Section("filter", [&c](V& s) { VisitFilter(s, c.filter); });
  v.Section("calibration", [&c](V& s) { VisitCalibration(s, c.calibration); });
  v.Section("evaluate", [&c](V& s) { VisitEvaluate(s, c.evaluate); });
  v.Section("output", [&c](V& s) { VisitOutput(s, c.output); });
}

std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

// Reading state shared by the section readers: where each key was found, what went wrong.
struct ReadContext {
  std::string source;
  std::map<std::string, std::string> overridden;  // key path -> its --set text, KEY=VALUE
  std::map<std::string, std::string> where;       // key path -> "file:line:col" or "--set"
  std::vector<std::string> problems;

  std::string Locate(const std::string& path, const YAML::Node& node) const {
    if (const auto it = overridden.find(path); it != overridden.end()) return "--set " + it->second;
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return source;
    std::ostringstream out;
    out << source << ":" << mark.line + 1 << ":" << mark.column + 1;
    return out.str();
  }
  void Problem(const std::string& path, const std::string& text) {
    auto it = where.find(path);
    problems.push_back((it != where.end() ? it->second : source) + ": " + path + ": " + text);
  }
};

// No setting takes .nan or .inf: a NaN slips through every range check (a comparison with it
// is false), so it is refused here, for every key at once.
bool Convert(const YAML::Node& n, double* out, std::string* expected) {
  *expected = "a finite number";
  if (!n.IsScalar()) return false;
  try {
    *out = n.as<double>();
    return std::isfinite(*out);
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool Convert(const YAML::Node& n, int* out, std::string* expected) {
  *expected = "an integer";
  if (!n.IsScalar()) return false;
  try {
    *out = n.as<int>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool Convert(const YAML::Node& n, std::uint64_t* out, std::string* expected) {
  *expected = "a non-negative integer";
  if (!n.IsScalar() || n.Scalar().find('-') != std::string::npos) return false;
  try {
    *out = n.as<std::uint64_t>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool Convert(const YAML::Node& n, bool* out, std::string* expected) {
  *expected = "true or false";
  if (!n.IsScalar()) return false;
  try {
    *out = n.as<bool>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

bool Convert(const YAML::Node& n, std::string* out, std::string* expected) {
  *expected = "a text";
  if (!n.IsScalar()) return false;
  *out = n.Scalar();
  return true;
}

bool Convert(const YAML::Node& n, std::vector<std::array<double, 2>>* out, std::string* expected) {
  *expected = "a list of [t_s, speed_kmh] pairs";
  if (!n.IsSequence()) return false;
  std::vector<std::array<double, 2>> rows;
  for (const YAML::Node& row : n) {
    if (!row.IsSequence() || row.size() != 2) return false;
    std::array<double, 2> values{};
    std::string ignored;
    for (int i = 0; i < 2; ++i) {
      if (!Convert(row[i], &values[i], &ignored)) return false;
    }
    rows.push_back(values);
  }
  *out = std::move(rows);
  return true;
}

bool Convert(const YAML::Node& n, std::vector<std::string>* out, std::string* expected) {
  *expected = "a list of names";
  if (!n.IsSequence()) return false;
  std::vector<std::string> names;
  for (const YAML::Node& item : n) {
    if (!item.IsScalar()) return false;
    names.push_back(item.Scalar());
  }
  *out = std::move(names);
  return true;
}

bool Convert(const YAML::Node& n, std::vector<double>* out, std::string* expected) {
  *expected = "a list of numbers";
  if (!n.IsSequence()) return false;
  std::vector<double> values(n.size());
  std::string ignored;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!Convert(n[i], &values[i], &ignored)) return false;
  }
  *out = std::move(values);
  return true;
}

bool Convert(const YAML::Node& n, std::array<double, 2>* out, std::string* expected) {
  std::vector<double> values;
  if (!Convert(n, &values, expected) || values.size() != 2) {
    *expected = "a list of two numbers";
    return false;
  }
  *out = {values[0], values[1]};
  return true;
}

class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string prefix, ReadContext* context)
      : node_(node), prefix_(std::move(prefix)), context_(context) {}

  template <class T>
  void Value(const char* key, T* out) {
    const std::optional<YAML::Node> found = Find(key);
    if (!found) return;
    const YAML::Node& n = *found;
    std::string expected;
    if (!Convert(n, out, &expected)) {
      context_->Problem(Path(key), "expected " + expected + ", found " + Describe(n));
    }
  }

  template <class E>
  void Enum(const char* key, E* out, const EnumNames<E>& names) {
    const std::optional<YAML::Node> found = Find(key);
    if (!found) return;
    const YAML::Node& n = *found;
    std::string valid;
    for (const auto& [name, value] : names) {
      if (n.IsScalar() && n.Scalar() == name) {
        *out = value;
        return;
      }
      valid += (valid.empty() ? "" : " | ") + std::string(name);
    }
    context_->Problem(Path(key), "expected one of " + valid + ", found " + Describe(n));
  }

  template <class Fn>
  void Section(const char* key, Fn fn) {
    const std::optional<YAML::Node> found = Find(key);
    if (!found || found->IsNull()) return;
    const YAML::Node& n = *found;
    if (!n.IsMap()) {
      context_->Problem(Path(key), "expected a map of keys, found " + Describe(n));
      return;
    }
    YamlReader sub(n, Path(key), context_);
    fn(sub);
    sub.ReportUnknownKeys();
  }

  // Keys present in the node that no Value/Enum/Section asked for.
  void ReportUnknownKeys(const std::set<std::string>& ignored = {}) {
    for (const auto& entry : node_) {
      const std::string key = entry.first.Scalar();
      if (std::find(known_.begin(), known_.end(), key) != known_.end() || ignored.count(key)) {
        continue;
      }
      const std::string path = Path(key.c_str());
      context_->where.emplace(path, context_->Locate(path, entry.first));
      context_->Problem(path, "unknown key; did you mean '" + NearestName(key, known_) + "'?");
    }
  }

 private:
  std::string Path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  // The value of `key`, if the node has it (a key with an empty value is present, and null).
  std::optional<YAML::Node> Find(const char* key) {
    known_.push_back(key);
    for (const auto& entry : node_) {
      if (entry.first.Scalar() == key) {
        context_->where.emplace(Path(key), context_->Locate(Path(key), entry.first));
        return entry.second;
      }
    }
    return std::nullopt;
  }

  YAML::Node node_;
  std::string prefix_;
  ReadContext* context_;
  std::vector<std::string> known_;
};

class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter* out) : out_(out) {}

  template <class T>
  void Value(const char* key, T* value) {
    *out_ << YAML::Key << key << YAML::Value << *value;
  }
  void Value(const char* key, std::vector<std::string>* names) {
    *out_ << YAML::Key << key << YAML::Value << YAML::Flow << *names;
  }
  void Value(const char* key, std::vector<double>* values) {
    *out_ << YAML::Key << key << YAML::Value << YAML::Flow << *values;
  }
  void Value(const char* key, std::array<double, 2>* values) {
    *out_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << (*values)[0]
          << (*values)[1] << YAML::EndSeq;
  }
  void Value(const char* key, std::vector<std::array<double, 2>>* rows) {
    *out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const auto& row : *rows) {
      *out_ << YAML::Flow << YAML::BeginSeq << row[0] << row[1] << YAML::EndSeq;
    }
    *out_ << YAML::EndSeq;
  }
  template <class E>
  void Enum(const char* key, E* value, const EnumNames<E>& names) {
    for (const auto& [name, v] : names) {
      if (v == *value) *out_ << YAML::Key << key << YAML::Value << name;
    }
  }
  template <class Fn>
  void Section(const char* key, Fn fn) {
    *out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    fn(*this);
    *out_ << YAML::EndMap;
  }

 private:
  YAML::Emitter* out_;
};

void ApplyOverride(const std::string& text, YAML::Node* root, ReadContext* context) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    context->problems.push_back("--set " + text + ": expected key.path=value, found no '='");
    return;
  }
  const std::string path = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    context->problems.push_back("--set " + text + ": the value is not valid YAML (" + e.msg + ")");
    return;
  }
  std::vector<std::string> parts;
  std::stringstream stream(path);
  for (std::string part; std::getline(stream, part, '.');) parts.push_back(part);
  YAML::Node current = *root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!current[parts[i]] || !current[parts[i]].IsMap()) {
      current[parts[i]] = YAML::Node(YAML::NodeType::Map);
    }
    current.reset(current[parts[i]]);
  }
  current[parts.back()] = value;
  context->overridden[path] = text;
}

// Checks that go beyond one key's type: ranges and consistency.
void Validate(const Config& c, ReadContext* context) {
  std::vector<std::string> messages;
  std::string why;
  if (!c.vehicle.IsValid(&why)) messages.push_back(why);
  if (!c.bridge.IsValid(&why)) messages.push_back(why);
  if (!c.track.IsValid(&why)) messages.push_back(why);
  if (c.track.profile == ProfileKind::kSpectrum) {
    try {
      ParseTrackSpectrumKind(c.track.spectrum);
    } catch (const InputError&) {
      messages.push_back("track.spectrum expected one of " + ValidTrackSpectrumNames() +
                         ", found '" + c.track.spectrum + "'\n");
    }
  }
  const auto check = [&messages](const auto& options) {
    std::string problems;
    if (!options.IsValid(&problems)) messages.push_back(problems);
  };
  check(c.run);
  check(c.measurement);
  check(c.estimator);
  check(c.filter);
  check(c.calibration);
  check(c.evaluate);
  check(c.output);
  // Across sections.
  std::ostringstream more;
  const bool has_vbi =
      std::find(c.filter.methods.begin(), c.filter.methods.end(), "vbi") != c.filter.methods.end();
  if ((c.run.HasStage("smoother") || c.run.HasStage("calibrate")) &&
      (!c.run.HasStage("filter") || !has_vbi)) {
    more << "run.stages lists smoother or calibrate, which start from the paper's filter: "
            "expected filter in run.stages and vbi in filter.methods\n";
  }
  messages.push_back(more.str());
  // Each message line starts with its key path; put the key's file position in front of it.
  for (const std::string& block : messages) {
    std::stringstream lines(block);
    for (std::string line; std::getline(lines, line);) {
      if (line.empty()) continue;
      const std::string path = line.substr(0, line.find(' '));
      context->Problem(path, line.substr(line.find(' ') + 1));
    }
  }
}

// Replaces the "0 = automatic" settings by the values they stand for, so that run.yaml states
// what was used and stays the same run when other settings change.
void Resolve(Config* c) {
  if (c->run.modes_per_span == 0) c->run.modes_per_span = 2 * c->estimator.modes_per_span;
  if (c->track.profile == ProfileKind::kSpectrum && c->track.components == 0) {
    c->track.components =
        DefaultComponentCount(c->track.min_wavelength_m, c->track.max_wavelength_m);
  }
}

}  // namespace

YAML::Node ParseYaml(const std::string& yaml_text, const std::string& source_name) {
  // No config nests deeply; a bound keeps the parser's recursion (and its message) sane.
  constexpr int kMaxFlowDepth = 32;
  int depth = 0, line = 1, column = 0;
  char quote = 0;
  for (const char ch : yaml_text) {
    ++column;
    if (ch == '\n') {
      ++line;
      column = 0;
      quote = 0;  // this scan's quotes end with the line: it only bounds the nesting
    } else if (quote != 0) {
      if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxFlowDepth) {
        throw InputError(source_name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": expected lists and maps nested at most " +
                         std::to_string(kMaxFlowDepth) + " deep, found deeper");
      }
    } else if (ch == ']' || ch == '}') {
      depth = std::max(0, depth - 1);
    }
  }
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream msg;
    msg << source_name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
        << ": not valid YAML: " << e.msg;
    throw InputError(msg.str());
  }
}

Config ParseConfig(const std::string& yaml_text, const std::string& source_name,
                   const std::vector<std::string>& overrides) {
  ReadContext context;
  context.source = source_name;
  YAML::Node root = ParseYaml(yaml_text, source_name);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw InputError(source_name + ": expected a map of sections (vehicle, bridge, ...), found " +
                     Describe(root));
  }
  for (const std::string& text : overrides) ApplyOverride(text, &root, &context);

  Config config;
  YamlReader reader(root, "", &context);
  VisitConfig(reader, config);
  reader.ReportUnknownKeys({"provenance"});
  if (context.problems.empty()) Validate(config, &context);
  if (context.problems.empty()) Resolve(&config);
  if (!context.problems.empty()) {
    std::string message;
    for (const std::string& p : context.problems) message += (message.empty() ? "" : "\n") + p;
    throw InputError(message);
  }
  return config;
}

Config LoadConfig(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot read the config file (missing or unreadable)");
  std::stringstream text;
  text << file.rdbuf();
  return ParseConfig(text.str(), path, overrides);
}

std::string ConfigToYaml(const Config& config, const YAML::Node& provenance) {
  YAML::Emitter out;
  out.SetDoublePrecision(15);
  out << YAML::BeginMap;
  Config copy = config;
  YamlWriter writer(&out);
  VisitConfig(writer, copy);
  if (provenance && !provenance.IsNull())
    out << YAML::Key << "provenance" << YAML::Value << provenance;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::string> ConfigKeyPaths() {
  std::vector<std::string> paths;
  // Walks the written default config, so that the list is the writer's (and so the reader's).
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& node,
                                                                        const std::string& prefix) {
    for (const auto& entry : node) {
      const std::string path =
          prefix.empty() ? entry.first.Scalar() : prefix + "." + entry.first.Scalar();
      if (entry.second.IsMap()) {
        walk(entry.second, path);
      } else {
        paths.push_back(path);
      }
    }
  };
  walk(YAML::Load(ConfigToYaml(Config())), "");
  return paths;
}

}  // namespace railvbi
