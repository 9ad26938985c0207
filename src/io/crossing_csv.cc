#include "railvbi/io/crossing_csv.h"

#include <glog/logging.h>

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "railvbi/core/input_error.h"
#include "railvbi/core/interpolation.h"
#include "railvbi/core/local_quadratic_fit.h"
#include "railvbi/io/csv_reader.h"

namespace railvbi {
namespace {

// Central differences inside, one-sided at the ends.
Eigen::VectorXd Derivative(const Eigen::VectorXd& y, const Eigen::VectorXd& t) {
  const Eigen::Index n = y.size();
  Eigen::VectorXd d(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index lo = i == 0 ? 0 : i - 1, hi = i + 1 == n ? n - 1 : i + 1;
    d(i) = (y(hi) - y(lo)) / (t(hi) - t(lo));
  }
  return d;
}

// A quantity's units: suffix and factor to SI.
struct Unit {
  const char* suffix;
  double to_si;
};
constexpr double kG = 9.80665;
constexpr double kDegree = 3.14159265358979323846 / 180.0;
const std::vector<Unit> kAcceleration = {{"mps2", 1.0}, {"mmps2", 1e-3}, {"g", kG}};
const std::vector<Unit> kAngularAcceleration = {
    {"radps2", 1.0}, {"mradps2", 1e-3}, {"degps2", kDegree}};
const std::vector<Unit> kTime = {{"s", 1.0}, {"ms", 1e-3}};
const std::vector<Unit> kLength = {{"m", 1.0}, {"mm", 1e-3}, {"km", 1e3}};
const std::vector<Unit> kSpeed = {{"mps", 1.0}, {"kmh", 1.0 / 3.6}};

struct ContractColumn {
  const char* name;  // the contract's (SI) name
  const char* stem;  // the name without its unit
  const std::vector<Unit>* units;
};
const ContractColumn kContractColumns[] = {
    {"t_s", "t", &kTime},
    {"x_front_m", "x_front", &kLength},
    {"v_mps", "v", &kSpeed},
    {"a_mps2", "a", &kAcceleration},
    {"yc_dd_mps2", "yc_dd", &kAcceleration},
    {"theta_dd_radps2", "theta_dd", &kAngularAcceleration},
    {"wheel_f_dd_mps2", "wheel_f_dd", &kAcceleration},
    {"wheel_r_dd_mps2", "wheel_r_dd", &kAcceleration},
    {"stroke_f_m", "stroke_f", &kLength},
    {"stroke_r_m", "stroke_r", &kLength},
};

std::string Suffixes(const std::vector<Unit>& units) {
  std::string out;
  for (const Unit& u : units) out += std::string(out.empty() ? "_" : ", _") + u.suffix;
  return out;
}

// The unit of the file's column `column` for `c`: its suffix after `stem_` (or after the last
// '_' for a mapped name). Throws InputError when the suffix is not one of c's units.
const Unit& UnitOf(const std::string& path, const ContractColumn& c, const std::string& column,
                   size_t suffix_at) {
  const std::string suffix = suffix_at == std::string::npos ? "" : column.substr(suffix_at);
  for (const Unit& u : *c.units) {
    if (suffix == u.suffix) return u;
  }
  throw InputError(path + ": column '" + column + "' (" + c.name + "): expected a unit suffix " +
                   Suffixes(*c.units) + ", found '" + (suffix.empty() ? "none" : "_" + suffix) +
                   "'");
}

// The SI column of `c` in `table`, if the file has one.
std::optional<Eigen::VectorXd> ContractColumnOf(const CsvTable& table, const ContractColumn& c,
                                                const std::map<std::string, std::string>& names) {
  const std::string& path = table.source();
  const auto mapped = names.find(c.name);
  if (mapped != names.end() && !mapped->second.empty()) {
    const std::string& column = mapped->second;
    if (!table.Has(column)) {
      throw InputError(path + ": measurement.columns." + c.name + " names a column '" + column +
                       "', which the file does not have");
    }
    const size_t underscore = column.rfind('_');
    const Unit& unit =
        UnitOf(path, c, column, underscore == std::string::npos ? underscore : underscore + 1);
    return table.Column(column) * unit.to_si;
  }
  const std::string prefix = std::string(c.stem) + "_";
  std::optional<std::string> found;
  for (const std::string& column : table.header()) {
    if (column.rfind(prefix, 0) != 0) continue;
    if (found) {
      throw InputError(path + ": expected one column for " + c.name + ", found '" + *found +
                       "' and '" + column + "'");
    }
    found = column;
  }
  if (!found) return std::nullopt;
  const Unit& unit = UnitOf(path, c, *found, prefix.size());
  return table.Column(*found) * unit.to_si;
}

const ContractColumn& Contract(const std::string& name) {
  for (const ContractColumn& c : kContractColumns)
    if (name == c.name) return c;
  LOG(FATAL) << "not a contract column: " << name;
  return kContractColumns[0];
}

}  // namespace

std::map<std::string, std::string> ContractColumnNames() {
  std::map<std::string, std::string> names;
  for (const ContractColumn& c : kContractColumns) names[c.name] = "";
  return names;
}

Crossing ReadCrossingCsv(const std::string& path, double start_x_m,
                         const std::map<std::string, std::string>& names, bool gaps_allowed,
                         double speed_window_s) {
  const CsvTable table = CsvTable::Read(path, [gaps_allowed](const std::string&) {
    return gaps_allowed;
  });
  if (table.num_rows() < 2) {
    throw InputError(path + ": expected at least 2 samples, found " +
                     std::to_string(table.num_rows()));
  }
  const auto column = [&](const char* name) {
    return ContractColumnOf(table, Contract(name), names);
  };
  const auto required = [&](const char* name) {
    std::optional<Eigen::VectorXd> c = column(name);
    if (!c) {
      std::string found;
      for (const std::string& h : table.header()) found += (found.empty() ? "" : ", ") + h;
      throw InputError(path + ": expected a column '" + name + "' (or " + Contract(name).stem +
                       "_ with another unit), found only " + found);
    }
    return *c;
  };
  Crossing c;
  c.t_s = required("t_s");
  for (Eigen::Index i = 0; i < c.t_s.size(); ++i) {
    if (!std::isfinite(c.t_s(i))) {
      throw InputError(path + ": data row " + std::to_string(i + 1) +
                       ": t_s: expected a finite time stamp (a lost sample's time must be "
                       "known), found nan");
    }
  }
  for (Eigen::Index i = 1; i < c.t_s.size(); ++i) {
    if (!(c.t_s(i) > c.t_s(i - 1))) {
      throw InputError(path + ": t_s must increase, found " + std::to_string(c.t_s(i)) + " after " +
                       std::to_string(c.t_s(i - 1)) + " (data row " + std::to_string(i + 1) + ")");
    }
  }
  c.yc_dd_mps2 = required("yc_dd_mps2");
  c.theta_dd_radps2 = required("theta_dd_radps2");
  // Every other channel bridged over gaps: the train kept moving, the car body's samples are lost.
  const auto bridged = [&](const char* name) -> std::optional<Eigen::VectorXd> {
    std::optional<Eigen::VectorXd> y = column(name);
    if (!y || y->allFinite()) return y;
    if (!y->array().isFinite().any()) {
      throw InputError(path + ": " + name + ": expected numbers, found only NaN");
    }
    return FillNonFiniteLinearly(c.t_s, *y);
  };
  const std::optional<Eigen::VectorXd> x = bridged("x_front_m"), v = bridged("v_mps");
  if (!x && !v) {
    throw InputError(path +
                     ": expected a column x_front_m or v_mps (the train's position or "
                     "speed), found neither");
  }
  std::optional<Eigen::VectorXd> a = bridged("a_mps2");
  if (x && !v && speed_window_s > 0.0 && c.t_s.size() >= 3) {
    const LocalQuadraticFit fit = FitLocalQuadratics(c.t_s, *x, speed_window_s);
    c.x_front_m = fit.value;
    c.v_mps = fit.slope;
    if (!a) a = fit.curvature;
  } else if (x) {
    c.x_front_m = *x;
    c.v_mps = v ? *v : Derivative(c.x_front_m, c.t_s);
  } else {
    c.v_mps = *v;
    c.x_front_m.resize(c.t_s.size());
    c.x_front_m(0) = start_x_m;
    for (Eigen::Index i = 1; i < c.t_s.size(); ++i) {
      c.x_front_m(i) =
          c.x_front_m(i - 1) + 0.5 * (c.v_mps(i) + c.v_mps(i - 1)) * (c.t_s(i) - c.t_s(i - 1));
    }
  }
  c.a_mps2 = a ? *a : Derivative(c.v_mps, c.t_s);
  const std::optional<Eigen::VectorXd> wheel[4] = {
      bridged("wheel_f_dd_mps2"), bridged("wheel_r_dd_mps2"), bridged("stroke_f_m"),
      bridged("stroke_r_m")};
  // Finite fields can still give a non-finite speed or acceleration (steps of 1e-320 s).
  for (const auto& [name, y] : {std::pair<const char*, const Eigen::VectorXd*>{"x_front_m", &c.x_front_m},
                                {"v_mps", &c.v_mps}, {"a_mps2", &c.a_mps2}}) {
    for (Eigen::Index i = 0; i < y->size(); ++i) {
      if (!std::isfinite((*y)(i))) {
        throw InputError(path + ": data row " + std::to_string(i + 1) + ": " + name +
                         " (as read or derived from t_s and the position or speed): expected a "
                         "finite number, found " + std::to_string((*y)(i)));
      }
    }
  }
  if (wheel[0] && wheel[1] && wheel[2] && wheel[3]) {
    c.wheel_f_dd_mps2 = *wheel[0];
    c.wheel_r_dd_mps2 = *wheel[1];
    c.stroke_f_m = *wheel[2];
    c.stroke_r_m = *wheel[3];
  }
  return c;
}

}  // namespace railvbi
