#ifndef RAILVBI_CORE_TRIANGULAR_GRAM_H_
#define RAILVBI_CORE_TRIANGULAR_GRAM_H_

#include <Eigen/Core>

namespace railvbi {

// U^T U for a square upper-triangular U (what lies below its diagonal is not read), by halves:
// U = [A B; 0 C] gives [A^T A, A^T B; B^T A, B^T B + C^T C] with A^T A and C^T C again by
// halves, a third of a general product's flops and two thirds of a triangular one's.
Eigen::MatrixXd UpperTriangularGram(const Eigen::Ref<const Eigen::MatrixXd>& U);

}  // namespace railvbi

#endif  // RAILVBI_CORE_TRIANGULAR_GRAM_H_
