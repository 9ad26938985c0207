#ifndef RAILVBI_ESTIMATE_ZOH_DISCRETIZATION_H_
#define RAILVBI_ESTIMATE_ZOH_DISCRETIZATION_H_

#include <Eigen/Core>

#include "railvbi/model/vbi_model.h"

namespace railvbi {

// The paper's state space at one instant (MODEL.md 6), x = [q; q']:
//   x' = A x + B f + E R,   y = H x + G f + D R   (y: the two car-body accelerations)
// with A = [0 I; -M^-1 K, -M^-1 C], B = [0; M^-1], E = [0; M^-1 F], H = -Ca M^-1 [K C],
// G = Ca M^-1, D = Ca M^-1 F. Only the spring route F of the irregularity enters: its
// derivatives are not states, so at fidelity full the moving-contact terms act through M, C, K
// alone. `b` = B f is kept instead of B, since f is known at every step.
struct ContinuousStateSpace {
  Eigen::MatrixXd A;  // 2n x 2n
  Eigen::VectorXd b;  // 2n, B f
  Eigen::MatrixXd E;  // 2n x 2
  Eigen::MatrixXd H;  // 2 x 2n
  Eigen::Vector2d g;  // G f
  Eigen::Matrix2d D;
};

ContinuousStateSpace MakeStateSpace(const VbiMatrices& system);

// Zero-order hold over one step dt of the inputs f and R:
//   x_{k+1} = Phi x_k + gamma + Omega R_k,  Phi = e^(A dt),
//   gamma = int_0^dt e^(A s) ds b,  Omega = int_0^dt e^(A s) ds E,
// from one Van Loan block exponential exp([[A, b, E], [0, 0, 0]] dt), never through
// A^-1 (e^(A dt) - I), which loses accuracy when A dt is small or A badly conditioned.
// The block is balanced first (BalancingScales): its norm is then about the fastest mode's
// omega dt instead of omega^2 dt, which spares the exponential most of its squarings.
struct DiscreteStep {
  Eigen::MatrixXd Phi;
  Eigen::VectorXd gamma;
  Eigen::MatrixXd Omega;
};

DiscreteStep DiscretizeZoh(const ContinuousStateSpace& model, double dt_s);

// The same step's result Phi x + gamma + Omega R without forming Phi: the action of the Van
// Loan exponential on [x; 1; R], summed as a Taylor series of the balanced block (split into
// steps of norm <= 2, each series stopped when its terms fall below the sum's rounding). It
// costs about 25 products of the state matrix with a vector instead of about ten products of
// matrices, and agrees with DiscretizeZoh to rounding (tested).
Eigen::VectorXd ZohStep(const ContinuousStateSpace& model, double dt_s, const Eigen::VectorXd& x,
                        const Eigen::Vector2d& R);

// The diagonal similarity t that balances A (A_ij t_j / t_i): 1 for each displacement and, for
// each velocity, its degree of freedom's frequency sqrt(|(M^-1 K)_ii|) (at least 1 rad/s), so
// that an oscillator's block [[0, 1], [-w^2, -2 z w]] becomes [[0, w], [-w, -2 z w]].
Eigen::VectorXd BalancingScales(const Eigen::MatrixXd& A);

}  // namespace railvbi

#endif  // RAILVBI_ESTIMATE_ZOH_DISCRETIZATION_H_
