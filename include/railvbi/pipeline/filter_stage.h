#ifndef RAILVBI_PIPELINE_FILTER_STAGE_H_
#define RAILVBI_PIPELINE_FILTER_STAGE_H_

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/estimate/method_estimate.h"
#include "railvbi/io/config.h"
#include "railvbi/io/output_folder.h"
#include "railvbi/simulate/crossing.h"

namespace railvbi {

// The noise of the two car-body channels and where it came from (solver.json's
// measurement_sigma_source): "config" (filter.measurement_sigma, when set), "recorded" (the
// covariance a simulation recorded beside its measurements, floored at 1e-12 so that a
// noise-free run works), or "estimated" from the crossing itself (CarBodyNoiseSigma), when
// neither is there or filter.measurement_sigma_source is `estimated`. Throws InputError naming
// `source` when the noise cannot be estimated (too few samples).
struct MeasurementNoise {
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  std::string source;
};
MeasurementNoise ResolveMeasurementNoise(const Config& config,
                                         const std::optional<Eigen::Matrix2d>& recorded,
                                         const Crossing& crossing, const std::string& source);

// Runs the methods of config.filter.methods on a crossing: the paper's filter on the
// estimator's VBI model ("filter"), the same filter on the vehicle alone ("filter_no_vbi"), and
// the inertial-reference and axle-box baselines. `measurement_covariance` is the P of the two
// car-body channels. Baselines whose channels the crossing lacks are skipped, with a line in
// *notes. Throws InputError for bad settings.
std::vector<MethodEstimate> RunFilterMethods(const Config& config, const Crossing& crossing,
                                             const Eigen::Matrix2d& measurement_covariance,
                                             std::vector<std::string>* notes);

// The method folders of `filter` under `out_dir` (filter/, filter_no_vbi/, inertial/,
// axlebox/), made before the work so that a folder that would be refused (outputs present and
// !force) is refused first.
std::vector<std::unique_ptr<OutputFolder>> MakeFilterOutputFolders(const std::string& out_dir,
                                                                   bool force);

// Writes every estimate into its folder (estimate.csv, profile.csv, run.yaml), uncommitted. The
// folders of methods not run stay unwritten: their commit removes an earlier run's files, which
// compare must not score beside these.
void WriteFilterOutputs(const std::vector<MethodEstimate>& estimates, const std::string& run_yaml,
                        const std::vector<std::unique_ptr<OutputFolder>>& folders);

}  // namespace railvbi

#endif  // RAILVBI_PIPELINE_FILTER_STAGE_H_
