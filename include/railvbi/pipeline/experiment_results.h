#ifndef RAILVBI_PIPELINE_EXPERIMENT_RESULTS_H_
#define RAILVBI_PIPELINE_EXPERIMENT_RESULTS_H_

#include <functional>
#include <string>
#include <vector>

#include "railvbi/io/experiment_files.h"
#include "railvbi/io/sweep.h"
#include "railvbi/pipeline/sweep_cases.h"

namespace railvbi {

// The case folder's files the runner reads back.
inline constexpr const char* kCaseConfigFile = "case.yaml";  // the resolved config it was given
inline constexpr const char* kCaseRecordFile = "case.json";  // written when its run ended
inline constexpr const char* kCaseLogFile = "log.txt";       // its run's output

// results.csv (CONTRACT.md): one row per case and method of the sweep, in case order:
// `case`, the sweep's varying keys as named, `repeat`, `method`, the method's metrics.json
// fields, for calibrate each parameter's `<p>_<field>` (estimate, std, true, ...) and the
// identifiability verdict, the solver's termination, iterations and final_cost (smoother,
// calibrate), `error` (why the
// case failed; empty when it did not) and `wall_s`. Columns are the union over the cases, so
// the same case folders give the same table whatever order or shard they were run in.
// `case_dir` gives each case's folder. A case without a record is listed as not run.
ResultTable CollectResults(const Sweep& sweep, const std::vector<SweepCase>& cases,
                           const std::function<std::string(const SweepCase&)>& case_dir);

// How many of the table's cases failed (a row with an error; each case counted once).
int CountFailedCases(const ResultTable& table);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_EXPERIMENT_RESULTS_H_
