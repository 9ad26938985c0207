#ifndef RAILVBI_MODEL_MODE_SUBSET_BASIS_H_
#define RAILVBI_MODEL_MODE_SUBSET_BASIS_H_

#include <memory>
#include <vector>

#include "railvbi/model/modal_basis.h"

namespace railvbi {

// A view of some modes of another basis, in the order given: the same bridge (spans, lengths,
// damping), with only those modes' frequencies, masses and shapes. The filter works on the
// modes the vehicle can feel at the time (LiveModeWindows) through a VbiModel on such a view.
class ModeSubsetBasis : public ModalBasis {
 public:
  ModeSubsetBasis(std::shared_ptr<const ModalBasis> full, std::vector<int> modes);

  const std::vector<int>& modes() const { return modes_; }

 protected:
  void EvaluateOnSpan(int span, double local_m, ModeShapesAt* out) const override;

 private:
  std::shared_ptr<const ModalBasis> full_;
  std::vector<int> modes_;
};

}  // namespace railvbi

#endif  // RAILVBI_MODEL_MODE_SUBSET_BASIS_H_
