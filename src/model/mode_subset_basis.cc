#include "railvbi/model/mode_subset_basis.h"

#include <glog/logging.h>

#include <utility>

namespace railvbi {
namespace {

Eigen::VectorXd Pick(const Eigen::VectorXd& values, const std::vector<int>& modes) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(modes.size()));
  for (size_t i = 0; i < modes.size(); ++i) {
    CHECK(modes[i] >= 0 && modes[i] < values.size()) << "mode " << modes[i] << " out of range";
    out(static_cast<Eigen::Index>(i)) = values(modes[i]);
  }
  return out;
}

}  // namespace

ModeSubsetBasis::ModeSubsetBasis(std::shared_ptr<const ModalBasis> full, std::vector<int> modes)
    : ModalBasis(full->spans(), full->span_length_m(), full->damping_ratio(),
                 Pick(full->omega_radps(), modes), Pick(full->modal_mass_kg(), modes)),
      full_(std::move(full)),
      modes_(std::move(modes)) {}

void ModeSubsetBasis::EvaluateOnSpan(int span, double local_m, ModeShapesAt* out) const {
  const ModeShapesAt all = full_->Evaluate(span * span_length_m() + local_m);
  for (size_t i = 0; i < modes_.size(); ++i) {
    const auto slot = static_cast<Eigen::Index>(i);
    out->phi(slot) = all.phi(modes_[i]);
    out->dphi(slot) = all.dphi(modes_[i]);
    out->d2phi(slot) = all.d2phi(modes_[i]);
  }
}

}  // namespace railvbi
