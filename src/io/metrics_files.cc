#include "railvbi/io/metrics_files.h"

#include <glog/logging.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "railvbi/io/json_text.h"

namespace railvbi {
namespace {

// The figures of one way (raw, detrended, band-limited) with their metrics.json names.
std::vector<std::pair<std::string, double>> Fields(const ProfileFigures& f) {
  return {{"peak_error_pct", f.peak_error_pct}, {"max_abs_error_mm", f.max_abs_error_mm},
          {"rms_error_mm", f.rms_error_mm},     {"correlation", f.correlation},
          {"d1_std_mm", f.d1_std_mm},           {"d2_std_mm", f.d2_std_mm}};
}

// Both NaN counts as the same: a figure undefined for the truth is undefined in every row.
bool Same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// The first row, whose range and truth figures the files state once for all rows.
const ProfileMetrics& CommonTruth(const MethodMetrics& metrics) {
  const ProfileMetrics& first = metrics.front().second;
  for (const auto& [method, m] : metrics) {
    CHECK(Same(m.x0_m, first.x0_m) && Same(m.x1_m, first.x1_m) &&
          Same(m.truth_d1_std_mm, first.truth_d1_std_mm) &&
          Same(m.truth_d2_std_mm, first.truth_d2_std_mm))
        << method << " was scored on another range or grid than " << metrics.front().first
        << " (score them together: EvaluateProfiles)";
  }
  return first;
}

}  // namespace

std::string MetricsJson(const MethodMetrics& metrics) {
  std::ostringstream out;
  out << "{\n";
  if (!metrics.empty()) {
    const ProfileMetrics& first = CommonTruth(metrics);
    out << "  \"evaluated_range_m\": [" << JsonNumber(first.x0_m) << ", " << JsonNumber(first.x1_m)
        << "],\n";
    out << "  \"truth\": {\"d1_std_mm\": " << JsonNumber(first.truth_d1_std_mm)
        << ", \"d2_std_mm\": " << JsonNumber(first.truth_d2_std_mm) << "}";
  }
  for (const auto& [method, m] : metrics) {
    out << ",\n  " << JsonString(method) << ": {";
    bool first_field = true;
    const std::pair<const char*, const ProfileFigures*> ways[] = {
        {"", &m}, {"_detrended", &m.detrended}, {"_bandlimited", &m.bandlimited}};
    for (const auto& [suffix, figures] : ways) {
      for (const auto& [name, value] : Fields(*figures)) {
        out << (first_field ? "" : ", ") << "\"" << name << suffix << "\": " << JsonNumber(value);
        first_field = false;
      }
    }
    out << ", \"truth_d1_std_mm\": " << JsonNumber(m.truth_d1_std_mm)
        << ", \"truth_d2_std_mm\": " << JsonNumber(m.truth_d2_std_mm)
        << ", \"std_coverage68\": " << JsonNumber(m.std_coverage68)
        << ", \"std_coverage95\": " << JsonNumber(m.std_coverage95) << "}";
  }
  out << "\n}\n";
  return out.str();
}

std::string MetricsMarkdown(const MethodMetrics& metrics) {
  std::ostringstream out;
  if (metrics.empty()) return "no estimates\n";
  const ProfileMetrics& first = CommonTruth(metrics);
  char range[96];
  std::snprintf(range, sizeof(range), "%.2f - %.2f m", first.x0_m, first.x1_m);
  out << "Evaluated range of the front axle: " << range << ". Truth: D1 (3-25 m) std "
      << JsonNumber(first.truth_d1_std_mm) << " mm, D2 (25-70 m) std "
      << JsonNumber(first.truth_d2_std_mm) << " mm.\n";
  const std::pair<const char*, int> ways[] = {
      {"raw", 0},
      {"detrended (constant and slope of the error removed)", 1},
      {"band-limited (both low-passed, then detrended)", 2}};
  for (const auto& [title, way] : ways) {
    out << "\n### " << title << "\n\n"
        << "| method | peak error % | max abs error mm | RMS error mm | correlation | D1 std mm "
           "| D2 std mm |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [method, m] : metrics) {
      const ProfileFigures& f = way == 0 ? m : way == 1 ? m.detrended : m.bandlimited;
      char row[256];
      std::snprintf(row, sizeof(row), "| %s | %.2f | %.3f | %.3f | %.4f | %.3f | %.3f |\n",
                    method.c_str(), f.peak_error_pct, f.max_abs_error_mm, f.rms_error_mm,
                    f.correlation, f.d1_std_mm, f.d2_std_mm);
      out << row;
    }
  }
  return out.str();
}

}  // namespace railvbi
