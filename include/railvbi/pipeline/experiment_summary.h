#ifndef RAILVBI_PIPELINE_EXPERIMENT_SUMMARY_H_
#define RAILVBI_PIPELINE_EXPERIMENT_SUMMARY_H_

#include <string>
#include <utility>
#include <vector>

#include "railvbi/evaluate/plot.h"
#include "railvbi/io/experiment_files.h"
#include "railvbi/io/sweep.h"

namespace railvbi {

// The profile metrics the summaries show, in this order.
const std::vector<std::string>& SummaryMetrics();

// How well one calibrated parameter's reported std held over a set of cases: z = (estimate -
// truth) / std per case.
struct CoverageSummary {
  std::string parameter;
  int cases = 0;                              // with an estimate, a std > 0 and a truth
  double median_abs_error_pct = 0.0;          // |estimate / truth - 1|
  double spread_pct = 0.0;                    // std of estimate / truth - 1
  double mean_z = 0.0, std_z = 0.0;           // bias and spread in stds
  double coverage68 = 0.0, coverage95 = 0.0;  // fraction with |z| <= 1, <= 1.96
  int beyond4 = 0;                            // |z| > 4
  std::string worst_case;                     // the case of the largest |z|
  double worst_z = 0.0;
  // The profile-likelihood intervals' (columns <p>_lower68 .. <p>_upper95): the fraction of
  // the cases with both bounds whose truth they hold; NaN without such columns or cases.
  double profile_coverage68 = 0.0, profile_coverage95 = 0.0;
};

// The coverage of every calibrated parameter (columns <p>_estimate, <p>_std, <p>_true, and the
// profile-likelihood bounds when there) over the calibrate rows of `rows` (indices into the
// table).
std::vector<CoverageSummary> SummarizeCoverage(const ResultTable& table,
                                               const std::vector<size_t>& rows);

// results.md: the cases and failures, per metric a table of every grid point (the sweep's
// axes; means over the repetitions) by method, and the calibrated parameters' coverage per
// grid point.
std::string ResultsMarkdown(const Sweep& sweep, const ResultTable& table);

// The summary plots (file name under the results folder, figure): each metric against each
// axis with one line per method (means over the other axes and the repetitions); the
// calibrated parameters over their truth with 2-sigma bars against each axis; with
// repetitions, the distribution of (estimate - truth) / std per parameter with the coverage of
// the 68% and 95% intervals. Axes whose values are not numbers are placed at 1, 2, ... in order.
std::vector<std::pair<std::string, Figure>> ExperimentFigures(const Sweep& sweep,
                                                              const ResultTable& table);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_EXPERIMENT_SUMMARY_H_
