#ifndef RAILVBI_IO_METRICS_FILES_H_
#define RAILVBI_IO_METRICS_FILES_H_

#include <string>
#include <utility>
#include <vector>

#include "railvbi/evaluate/profile_metrics.h"

namespace railvbi {

using MethodMetrics = std::vector<std::pair<std::string, ProfileMetrics>>;

// metrics.json (CONTRACT.md): evaluated_range_m, the truth's D1/D2 standard deviations, and per
// method the raw figures under their contract names plus the same with _detrended and
// _bandlimited suffixes. NaN (undefined) is written as null. The range and the truth's figures
// are stated once for all rows, so every row must have the same (CHECK): score the methods
// together (EvaluateProfiles).
std::string MetricsJson(const MethodMetrics& metrics);

// metrics.md: the same as tables a person reads (one row per method, the three ways), under a
// line with the range and the truth's D1/D2 (the same CHECK).
std::string MetricsMarkdown(const MethodMetrics& metrics);

}  // namespace railvbi

#endif  // RAILVBI_IO_METRICS_FILES_H_
