#include "railvbi/pipeline/experiment_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "railvbi/evaluate/method_style.h"
#include "railvbi/pipeline/experiment_results.h"

namespace railvbi {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Number(const std::string& text) {
  if (text.empty()) return kNaN;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return *end == '\0' ? value : kNaN;
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  int n = 0;
  for (const double v : values) {
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n > 0 ? sum / n : kNaN;
}

std::string Format(double value, const char* format = "%.4g") {
  if (!std::isfinite(value)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// The sweep's grid keys (axes and zip groups; not the drawn keys, which differ per repetition).
std::vector<std::string> GridKeys(const Sweep& sweep) {
  std::vector<std::string> keys;
  for (const SweepAxis& axis : sweep.axes)
    keys.insert(keys.end(), axis.keys.begin(), axis.keys.end());
  return keys;
}

// Rows grouped by their grid point, in the order the points first appear.
struct GridPoint {
  std::vector<std::string> values;  // one per grid key
  std::vector<size_t> rows;
};
std::vector<GridPoint> GroupByGrid(const ResultTable& table, const std::vector<std::string>& keys) {
  std::vector<int> columns;
  for (const std::string& key : keys) columns.push_back(table.Column(key));
  std::vector<GridPoint> points;
  for (size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> values;
    for (const int c : columns) values.push_back(c >= 0 ? table.rows[r][c] : "");
    auto it = std::find_if(points.begin(), points.end(),
                           [&values](const GridPoint& p) { return p.values == values; });
    if (it == points.end()) it = points.insert(points.end(), GridPoint{values, {}});
    it->rows.push_back(r);
  }
  return points;
}

std::vector<std::string> MethodsIn(const ResultTable& table) {
  std::vector<std::string> methods;
  const int column = table.Column("method");
  for (const auto& row : table.rows) {
    if (column >= 0 && std::find(methods.begin(), methods.end(), row[column]) == methods.end())
      methods.push_back(row[column]);
  }
  return methods;
}

// The calibrated parameters' names: the <p> of every <p>_true column that has a <p>_std.
std::vector<std::string> CalibratedNames(const ResultTable& table) {
  std::vector<std::string> names;
  for (const std::string& column : table.columns) {
    const size_t at = column.rfind("_true");
    if (at == std::string::npos || at + 5 != column.size()) continue;
    const std::string name = column.substr(0, at);
    if (table.Column(name + "_estimate") >= 0 && table.Column(name + "_std") >= 0)
      names.push_back(name);
  }
  return names;
}

std::vector<double> ColumnValues(const ResultTable& table, const std::string& column,
                                 const std::vector<size_t>& rows) {
  std::vector<double> values;
  const int c = table.Column(column);
  for (const size_t r : rows) values.push_back(c >= 0 ? Number(table.rows[r][c]) : kNaN);
  return values;
}

std::vector<size_t> RowsOf(const ResultTable& table, const std::vector<size_t>& rows,
                           const std::string& method) {
  std::vector<size_t> out;
  const int c = table.Column("method");
  for (const size_t r : rows) {
    if (c >= 0 && table.rows[r][c] == method) out.push_back(r);
  }
  return out;
}

// An axis' values in order of appearance, each at x = its number (or its position).
struct AxisPositions {
  std::vector<std::string> values;
  std::vector<double> x;
  bool numeric = true;
};
AxisPositions PositionsOf(const ResultTable& table, const std::string& key) {
  AxisPositions p;
  const int c = table.Column(key);
  for (const auto& row : table.rows) {
    if (std::find(p.values.begin(), p.values.end(), row[c]) == p.values.end())
      p.values.push_back(row[c]);
  }
  for (size_t i = 0; i < p.values.size(); ++i) {
    p.x.push_back(Number(p.values[i]));
    if (!std::isfinite(p.x.back())) p.numeric = false;
  }
  if (!p.numeric) {
    for (size_t i = 0; i < p.x.size(); ++i) p.x[i] = static_cast<double>(i + 1);
  } else {
    // Drawn in increasing x, so the lines do not double back.
    std::vector<size_t> order(p.x.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&p](size_t a, size_t b) { return p.x[a] < p.x[b]; });
    AxisPositions sorted;
    for (const size_t i : order) {
      sorted.values.push_back(p.values[i]);
      sorted.x.push_back(p.x[i]);
    }
    return sorted;
  }
  return p;
}

std::string AxisLabel(const std::string& key, const AxisPositions& p) {
  if (p.numeric) return key;
  std::string label = key + " (";
  for (size_t i = 0; i < p.values.size(); ++i)
    label += (i ? ", " : "") + std::to_string(i + 1) + ": " + p.values[i];
  return label + ")";
}

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<Figure> MetricFigures(const Sweep& sweep, const ResultTable& table,
                                  std::vector<std::string>* names) {
  std::vector<Figure> figures;
  const std::vector<std::string> keys = GridKeys(sweep);
  if (keys.empty()) return figures;
  const std::vector<std::string> methods = MethodsIn(table);
  const std::vector<MethodStyle> styles = MethodStyles(methods);  // as in every case's plots
  for (const std::string& metric : SummaryMetrics()) {
    if (table.Column(metric) < 0) continue;
    Figure figure;
    figure.title = metric + " (means over the other axes and the repetitions)";
    for (const std::string& key : keys) {
      const AxisPositions axis = PositionsOf(table, key);
      PlotPanel panel;
      panel.x_label = AxisLabel(key, axis);
      panel.y_label = metric;
      const int key_column = table.Column(key);
      double low = std::numeric_limits<double>::infinity(), high = 0.0;
      for (size_t m = 0; m < methods.size(); ++m) {
        std::vector<double> x, y;
        for (size_t i = 0; i < axis.values.size(); ++i) {
          std::vector<size_t> rows;
          for (size_t r = 0; r < table.rows.size(); ++r) {
            if (table.rows[r][key_column] == axis.values[i]) rows.push_back(r);
          }
          x.push_back(axis.x[i]);
          y.push_back(Mean(ColumnValues(table, metric, RowsOf(table, rows, methods[m]))));
          if (std::isfinite(y.back())) low = std::min(low, y.back()), high = std::max(high, y.back());
        }
        // A method without this figure (a filter has no stds to cover) gets no line.
        if (std::none_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); })) continue;
        panel.series.push_back(StyledSeries(styles[m], ToVector(x), ToVector(y)));
      }
      if (panel.series.empty()) continue;
      // Logarithmic where the methods differ by decades (the baselines' millimetres beside the
      // smoother's hundredths), linear where they do not (a coverage near 1).
      panel.log_y = low > 0.0 && high > 10.0 * low;
      figure.panels.push_back(panel);
    }
    if (figure.panels.empty()) continue;
    names->push_back("plots/" + metric + ".svg");
    figures.push_back(figure);
  }
  return figures;
}

// Each calibrate case's estimate / truth with its 2-sigma bar, against each axis; the
// parameters side by side around each axis value.
std::vector<Figure> ParameterFigures(const Sweep& sweep, const ResultTable& table,
                                     std::vector<std::string>* names) {
  const std::vector<std::string> parameters = CalibratedNames(table);
  const std::vector<std::string> keys = GridKeys(sweep);
  if (parameters.empty() || keys.empty()) return {};
  Figure figure;
  figure.title = "calibrated parameters: estimate / truth, bars 2σ (one mark per case)";
  for (const std::string& key : keys) {
    const AxisPositions axis = PositionsOf(table, key);
    double step = 1.0;  // the smallest gap between axis values, for the side-by-side offsets
    for (size_t i = 1; i < axis.x.size(); ++i)
      step = i == 1 ? axis.x[i] - axis.x[i - 1] : std::min(step, axis.x[i] - axis.x[i - 1]);
    PlotPanel panel;
    panel.x_label = AxisLabel(key, axis);
    panel.y_label = "estimate / truth";
    const int key_column = table.Column(key);
    for (size_t p = 0; p < parameters.size(); ++p) {
      const double offset =
          step * 0.12 * (static_cast<double>(p) - 0.5 * static_cast<double>(parameters.size() - 1));
      std::vector<double> x, y, bar_x, bar_y;
      for (size_t i = 0; i < axis.values.size(); ++i) {
        std::vector<size_t> rows;
        for (size_t r = 0; r < table.rows.size(); ++r) {
          if (table.rows[r][key_column] == axis.values[i]) rows.push_back(r);
        }
        rows = RowsOf(table, rows, "calibrate");
        const auto estimate = ColumnValues(table, parameters[p] + "_estimate", rows);
        const auto std = ColumnValues(table, parameters[p] + "_std", rows);
        const auto truth = ColumnValues(table, parameters[p] + "_true", rows);
        for (size_t k = 0; k < rows.size(); ++k) {
          const double ratio = estimate[k] / truth[k], half = 2.0 * std[k] / truth[k];
          if (!std::isfinite(ratio)) continue;
          x.push_back(axis.x[i] + offset);
          y.push_back(ratio);
          bar_x.insert(bar_x.end(), {axis.x[i] + offset, axis.x[i] + offset, kNaN});
          bar_y.insert(bar_y.end(), {ratio - half, ratio + half, kNaN});
        }
      }
      PlotSeries marks;
      marks.label = parameters[p];
      marks.colour = PaletteColour(static_cast<int>(p));
      marks.style = LineStyle::kPoints;
      marks.x = ToVector(x);
      marks.y = ToVector(y);
      PlotSeries bars;
      bars.colour = marks.colour;
      bars.line_width_px = 1.0;
      bars.x = ToVector(bar_x);
      bars.y = ToVector(bar_y);
      panel.series.push_back(marks);
      panel.series.push_back(bars);
    }
    PlotSeries truth;  // where an exact estimate lies
    truth.label = "truth";
    truth.colour = RgbColour{0, 0, 0};
    truth.style = LineStyle::kDotted;
    truth.line_width_px = 1.0;
    truth.x = Eigen::Vector2d(axis.x.front() - 0.5 * step, axis.x.back() + 0.5 * step);
    truth.y = Eigen::Vector2d(1.0, 1.0);
    panel.series.push_back(truth);
    figure.panels.push_back(panel);
  }
  names->push_back("plots/parameters.svg");
  return {figure};
}

// Histograms of z = (estimate - truth) / std, one panel per parameter, beside the standard
// normal density the z of honest stds follow.
std::vector<Figure> CoverageFigures(const ResultTable& table, std::vector<std::string>* names) {
  std::vector<size_t> all(table.rows.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::vector<size_t> rows = RowsOf(table, all, "calibrate");
  const std::vector<CoverageSummary> summaries = SummarizeCoverage(table, rows);
  if (summaries.empty()) return {};
  constexpr double kBin = 0.5, kEdge = 5.0;
  Figure figure;
  figure.title = "(estimate - truth) / std of every calibration, against N(0, 1)";
  for (const CoverageSummary& s : summaries) {
    const auto estimate = ColumnValues(table, s.parameter + "_estimate", rows);
    const auto std = ColumnValues(table, s.parameter + "_std", rows);
    const auto truth = ColumnValues(table, s.parameter + "_true", rows);
    const int bins = static_cast<int>(2 * kEdge / kBin);
    std::vector<double> counts(bins, 0.0);
    for (size_t k = 0; k < rows.size(); ++k) {
      const double z = (estimate[k] - truth[k]) / std[k];
      if (!std::isfinite(z) || !(std[k] > 0.0)) continue;
      const int b = std::clamp(static_cast<int>(std::floor((z + kEdge) / kBin)), 0, bins - 1);
      counts[b] += 1.0;
    }
    std::vector<double> hx, hy, nx, ny;  // the histogram as a step line; the density
    for (int b = 0; b < bins; ++b) {
      const double x0 = -kEdge + b * kBin;
      const double density = counts[b] / (s.cases * kBin);
      hx.insert(hx.end(), {x0, x0 + kBin});
      hy.insert(hy.end(), {density, density});
    }
    for (int i = 0; i <= 200; ++i) {
      const double z = -kEdge + 2 * kEdge * i / 200.0;
      nx.push_back(z);
      ny.push_back(std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI));
    }
    PlotPanel panel;
    char title[256];
    std::snprintf(title, sizeof title,
                  "%s (%d cases): 68%% interval held %.0f%%, 95%% held %.0f%%; mean %+.2f, "
                  "sd %.2f; %d beyond 4σ",
                  s.parameter.c_str(), s.cases, 100.0 * s.coverage68, 100.0 * s.coverage95,
                  s.mean_z, s.std_z, s.beyond4);
    panel.title = title;
    panel.x_label = "(estimate - truth) / std (the end bins hold all beyond ±5)";
    panel.y_label = "density";
    panel.x_spans = {{"95% interval", -1.96, 1.96, XSpan::Style::kShaded}};
    PlotSeries histogram;
    histogram.label = s.parameter;
    histogram.colour = PaletteColour(0);
    histogram.x = ToVector(hx);
    histogram.y = ToVector(hy);
    PlotSeries normal;
    normal.label = "N(0, 1)";
    normal.colour = RgbColour{0, 0, 0};
    normal.style = LineStyle::kDashed;
    normal.line_width_px = 1.0;
    normal.x = ToVector(nx);
    normal.y = ToVector(ny);
    panel.series = {histogram, normal};
    figure.panels.push_back(panel);
  }
  names->push_back("plots/coverage.svg");
  return {figure};
}

}  // namespace

const std::vector<std::string>& SummaryMetrics() {
  static const std::vector<std::string> metrics = {
      "rms_error_mm_detrended", "max_abs_error_mm",           "rms_error_mm",
      "peak_error_pct",         "peak_error_pct_bandlimited", "std_coverage95"};
  return metrics;
}

// The fraction of `rows` with both bounds <p>_lower<level>, <p>_upper<level> whose truth they
// hold (NaN without the columns or any such row).
double IntervalCoverage(const ResultTable& table, const std::string& name, const std::string& level,
                        const std::vector<size_t>& rows) {
  if (table.Column(name + "_lower" + level) < 0 || table.Column(name + "_upper" + level) < 0)
    return kNaN;
  const auto lower = ColumnValues(table, name + "_lower" + level, rows);
  const auto upper = ColumnValues(table, name + "_upper" + level, rows);
  const auto truth = ColumnValues(table, name + "_true", rows);
  int cases = 0, held = 0;
  for (size_t k = 0; k < rows.size(); ++k) {
    if (!std::isfinite(lower[k]) || !std::isfinite(upper[k]) || !std::isfinite(truth[k]))
      continue;
    ++cases;
    if (lower[k] <= truth[k] && truth[k] <= upper[k]) ++held;
  }
  return cases > 0 ? static_cast<double>(held) / cases : kNaN;
}

std::vector<CoverageSummary> SummarizeCoverage(const ResultTable& table,
                                               const std::vector<size_t>& rows) {
  std::vector<CoverageSummary> out;
  const int case_column = table.Column("case");
  for (const std::string& name : CalibratedNames(table)) {
    const auto estimate = ColumnValues(table, name + "_estimate", rows);
    const auto std = ColumnValues(table, name + "_std", rows);
    const auto truth = ColumnValues(table, name + "_true", rows);
    CoverageSummary s;
    s.parameter = name;
    std::vector<double> z, abs_error, error;
    for (size_t k = 0; k < rows.size(); ++k) {
      const double zk = (estimate[k] - truth[k]) / std[k];
      if (!std::isfinite(zk) || !(std[k] > 0.0)) continue;
      z.push_back(zk);
      error.push_back(estimate[k] / truth[k] - 1.0);
      abs_error.push_back(std::abs(error.back()));
      if (std::abs(zk) > std::abs(s.worst_z)) {
        s.worst_z = zk;
        s.worst_case = case_column >= 0 ? table.rows[rows[k]][case_column] : "";
      }
    }
    s.cases = static_cast<int>(z.size());
    if (s.cases == 0) continue;
    std::sort(abs_error.begin(), abs_error.end());
    const size_t n = abs_error.size();
    s.median_abs_error_pct =
        100.0 * (n % 2 ? abs_error[n / 2] : 0.5 * (abs_error[n / 2 - 1] + abs_error[n / 2]));
    s.mean_z = Mean(z);
    const double mean_error = Mean(error);
    double zz = 0.0, ee = 0.0;
    for (size_t k = 0; k < z.size(); ++k) {
      zz += (z[k] - s.mean_z) * (z[k] - s.mean_z);
      ee += (error[k] - mean_error) * (error[k] - mean_error);
      if (std::abs(z[k]) <= 1.0) s.coverage68 += 1.0;
      if (std::abs(z[k]) <= 1.96) s.coverage95 += 1.0;
      if (std::abs(z[k]) > 4.0) ++s.beyond4;
    }
    s.std_z = z.size() > 1 ? std::sqrt(zz / (z.size() - 1)) : kNaN;
    s.spread_pct = z.size() > 1 ? 100.0 * std::sqrt(ee / (z.size() - 1)) : kNaN;
    s.coverage68 /= s.cases;
    s.coverage95 /= s.cases;
    s.profile_coverage68 = IntervalCoverage(table, name, "68", rows);
    s.profile_coverage95 = IntervalCoverage(table, name, "95", rows);
    out.push_back(s);
  }
  return out;
}

std::string ResultsMarkdown(const Sweep& sweep, const ResultTable& table) {
  std::string md = "# Results of " + sweep.source + "\n\n";
  const std::vector<std::string> keys = GridKeys(sweep);
  const std::vector<GridPoint> points = GroupByGrid(table, keys);
  std::vector<std::string> cases;
  const int case_column = table.Column("case"), error_column = table.Column("error");
  for (const auto& row : table.rows) {
    if (std::find(cases.begin(), cases.end(), row[case_column]) == cases.end())
      cases.push_back(row[case_column]);
  }
  const int failed = CountFailedCases(table);
  md += std::to_string(cases.size()) + " cases (" + std::to_string(points.size()) +
        " grid points x " + std::to_string(sweep.repeat) + " repetitions), " +
        std::to_string(failed) + " failed. Figures are means over the repetitions" +
        (sweep.uniform.empty() ? "" : " (and the drawn keys)") + "; results.csv has every case.\n";
  const std::vector<std::string> methods = MethodsIn(table);
  const auto header = [&keys](const std::vector<std::string>& more) {
    std::string h = "|", rule = "|";
    for (const std::string& k : keys) {
      h += " " + k + " |";
      rule += "---|";
    }
    if (keys.empty()) {
      h += " cases |";
      rule += "---|";
    }
    for (const std::string& m : more) {
      h += " " + m + " |";
      rule += "---:|";
    }
    return h + "\n" + rule + "\n";
  };
  const auto point_cells = [&keys](const GridPoint& p) {
    std::string cells = "|";
    for (const std::string& v : p.values) cells += " " + v + " |";
    if (keys.empty()) cells += " all |";
    return cells;
  };
  for (const std::string& metric : SummaryMetrics()) {
    if (table.Column(metric) < 0) continue;
    md += "\n## " + metric + "\n\n" + header(methods);
    for (const GridPoint& p : points) {
      md += point_cells(p);
      for (const std::string& m : methods)
        md += " " + Format(Mean(ColumnValues(table, metric, RowsOf(table, p.rows, m)))) + " |";
      md += "\n";
    }
  }
  const std::vector<std::string> calibrated = CalibratedNames(table);
  size_t most = 0;  // the most calibrate rows at one grid point
  for (const GridPoint& p : points)
    most = std::max(most, RowsOf(table, p.rows, "calibrate").size());
  if (!calibrated.empty() && most == 1) {
    // One case per grid point: its errors, in percent and in reported stds.
    std::vector<std::string> columns;
    for (const std::string& name : calibrated) {
      columns.push_back(name + " error %");
      columns.push_back(name + " error / std");
    }
    md += "\n## Calibrated parameters: (estimate - truth) / truth and / std\n\n" + header(columns);
    for (const GridPoint& p : points) {
      const std::vector<size_t> rows = RowsOf(table, p.rows, "calibrate");
      if (rows.empty()) continue;
      md += point_cells(p);
      for (const std::string& name : calibrated) {
        const double estimate = ColumnValues(table, name + "_estimate", rows)[0];
        const double std = ColumnValues(table, name + "_std", rows)[0];
        const double truth = ColumnValues(table, name + "_true", rows)[0];
        md += " " + Format(100.0 * (estimate / truth - 1.0), "%+.2f") + " | " +
              Format((estimate - truth) / std, "%+.2f") + " |";
      }
      md += "\n";
    }
  } else if (!calibrated.empty()) {
    md +=
        "\n## Calibrated parameters: error and the honesty of the reported std\n\n"
        "z = (estimate - truth) / std; an honest std gives mean z near 0, sd z near 1 and "
        "coverages near 68% and 95%. The last column: how often the profile-likelihood "
        "intervals (lower68..upper68, lower95..upper95 of parameters.json) held the truth.\n\n" +
        header({"parameter", "cases", "median abs error %", "spread %", "mean z", "sd z",
                "68% held", "95% held", "beyond 4σ", "worst case (z)",
                "profile 68% / 95% held"});
    for (const GridPoint& p : points) {
      for (const CoverageSummary& s :
           SummarizeCoverage(table, RowsOf(table, p.rows, "calibrate"))) {
        md += point_cells(p) + " " + s.parameter + " | " + std::to_string(s.cases) + " | " +
              Format(s.median_abs_error_pct, "%.3f") + " | " + Format(s.spread_pct, "%.3f") +
              " | " + Format(s.mean_z, "%+.2f") + " | " + Format(s.std_z, "%.2f") + " | " +
              Format(100.0 * s.coverage68, "%.0f%%") + " | " +
              Format(100.0 * s.coverage95, "%.0f%%") + " | " + std::to_string(s.beyond4) + " | " +
              s.worst_case + " (" + Format(s.worst_z, "%+.2f") + ") | " +
              (std::isnan(s.profile_coverage68)
                   ? std::string("-")
                   : Format(100.0 * s.profile_coverage68, "%.0f%%") + " / " +
                         Format(100.0 * s.profile_coverage95, "%.0f%%")) +
              " |\n";
      }
    }
  }
  if (failed > 0) {
    md += "\n## Failed cases\n\n";
    std::vector<std::string> listed;
    for (const auto& row : table.rows) {
      if (row[error_column].empty() ||
          std::find(listed.begin(), listed.end(), row[case_column]) != listed.end())
        continue;
      listed.push_back(row[case_column]);
      md += "- " + row[case_column] + ": " + row[error_column] + "\n";
    }
  }
  return md;
}

std::vector<std::pair<std::string, Figure>> ExperimentFigures(const Sweep& sweep,
                                                              const ResultTable& table) {
  std::vector<std::string> names;
  std::vector<Figure> figures = MetricFigures(sweep, table, &names);
  for (Figure& f : ParameterFigures(sweep, table, &names)) figures.push_back(std::move(f));
  if (sweep.repeat > 1) {
    for (Figure& f : CoverageFigures(table, &names)) figures.push_back(std::move(f));
  }
  std::vector<std::pair<std::string, Figure>> out;
  for (size_t i = 0; i < figures.size(); ++i) out.emplace_back(names[i], std::move(figures[i]));
  return out;
}

}  // namespace railvbi
