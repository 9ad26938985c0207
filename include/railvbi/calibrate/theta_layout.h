#ifndef RAILVBI_CALIBRATE_THETA_LAYOUT_H_
#define RAILVBI_CALIBRATE_THETA_LAYOUT_H_

#include <string>
#include <vector>

#include "railvbi/calibrate/model_parameters.h"

namespace railvbi {

// One scalar a calibration estimates: a parameter shared by every crossing (crossing -1), or
// one crossing's own value of a vehicle parameter.
struct CalibratedParameter {
  ModelParameter parameter;
  int crossing = -1;
  // "mc", or "mc[2]" for the second crossing's own (crossings counted from 1, in the order of
  // --measurements).
  std::string Name() const;
};

// Where the log-multipliers live in a calibrator's one theta block: the shared ones first
// (kNumModelParameters), then, when some vehicle parameters are per crossing, a further
// kNumModelParameters per crossing, of which only the per-crossing entries are read. Every
// crossing's dynamics reads the same block, so the calibrator sees one nonlinear block however
// many crossings there are.
class ThetaLayout {
 public:
  ThetaLayout() : ThetaLayout(1, {}) {}
  ThetaLayout(int num_crossings, std::vector<ModelParameter> per_crossing);

  int size() const;
  int num_crossings() const { return num_crossings_; }
  bool per_crossing(ModelParameter p) const;
  // The index in the block of the value crossing `crossing` uses for p.
  int Index(ModelParameter p, int crossing) const;
  // The index of a calibrated scalar (a shared one's is every crossing's).
  int Index(const CalibratedParameter& p) const {
    return Index(p.parameter, p.crossing < 0 ? 0 : p.crossing);
  }
  // The parameters crossing `crossing` uses.
  ParameterVector Effective(const double* theta, int crossing) const;
  // The block's free entries in index order (a SubsetManifold's tangent order) for these
  // calibrated parameters.
  std::vector<CalibratedParameter> Free(const std::vector<ModelParameter>& calibrated) const;

 private:
  int num_crossings_;
  std::vector<ModelParameter> per_crossing_;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_THETA_LAYOUT_H_
