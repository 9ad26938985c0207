#ifndef RAILVBI_IO_ESTIMATE_FILES_H_
#define RAILVBI_IO_ESTIMATE_FILES_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "railvbi/estimate/method_estimate.h"
#include "railvbi/io/output_folder.h"

namespace railvbi {

// The files of one method's folder (filter/, filter_no_vbi/, inertial/, axlebox/).
std::vector<std::string> EstimateFileNames();

// Writes estimate.csv (t_s, x_front_m, R_f_m, R_r_m, then the states), profile.csv (x_m, R_m:
// the front axle's estimate along its path) and run.yaml (`run_yaml`, the resolved config) into
// `folder`, without committing it.
void WriteMethodEstimate(const MethodEstimate& estimate, const std::string& run_yaml,
                         OutputFolder* folder);

// An estimate.csv read back as `method`'s estimate: t_s, x_front_m, R_f_m, R_r_m, and every
// other column, in file order, as the states.
MethodEstimate ReadMethodEstimate(const std::string& estimate_csv, const std::string& method);

// A profile.csv (x_m, R_m, optionally R_std_m) read back.
struct ProfileFile {
  Eigen::VectorXd x_m, R_m;
  Eigen::VectorXd R_std_m;  // empty without the column; NaN where it was not computed
};
// A profile.csv of a method folder: x_m, R_m, and R_std_m when the file has it.
ProfileFile ReadProfileCsv(const std::string& path);

// The measurement covariance P of the two car-body channels that `simulate` recorded in the
// run.yaml beside `measurements_csv`; nothing if there is no such run.yaml or entry.
std::optional<Eigen::Matrix2d> ReadRecordedMeasurementCovariance(
    const std::string& measurements_csv);

}  // namespace railvbi

#endif  // RAILVBI_IO_ESTIMATE_FILES_H_
