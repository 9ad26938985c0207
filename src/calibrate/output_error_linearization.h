#ifndef RAILVBI_CALIBRATE_OUTPUT_ERROR_LINEARIZATION_H_
#define RAILVBI_CALIBRATE_OUTPUT_ERROR_LINEARIZATION_H_

// OutputErrorProblem's private parts that its files share (src/calibrate/output_error_*.cc):
// the linearization at one theta and the steps' terms. Not part of the library's interface.

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <mutex>
#include <vector>

#include "railvbi/calibrate/grouped_qr.h"
#include "railvbi/calibrate/output_error_problem.h"
#include "railvbi/calibrate/split_recurrence_step.h"
#include "railvbi/calibrate/sweep_qr.h"
#include "railvbi/core/matrix_pool.h"

namespace railvbi {

// The inner problem at one theta: A z = b in least squares, its QR, the solution and, with the
// sensitivity, the reduced Jacobian of the free parameters.
// Its columns are in z's order (KnotColumn, QIndex); its rows in the factorization's layout
// (row_position_: GroupedQR's groups one after another, each in Linearize's order).
struct OutputErrorProblem::Linearization {
  explicit Linearization(MatrixPool* from) : pool(from) {}
  ~Linearization() { qr.Release(pool); }
  Linearization(const Linearization&) = delete;
  Linearization& operator=(const Linearization&) = delete;

  // The factorization, either one.
  Eigen::VectorXd AbsDiagonal() const { return sweep ? sweep->AbsDiagonal() : qr.AbsDiagonal(); }
  void ApplyQTranspose(Eigen::Ref<Eigen::MatrixXd> x) const {
    sweep ? sweep->ApplyQTranspose(x) : qr.ApplyQTranspose(x);
  }
  void ApplyQ(Eigen::Ref<Eigen::MatrixXd> x) const { sweep ? sweep->ApplyQ(x) : qr.ApplyQ(x); }
  // R^-1 y for y the first nz rows of Q^T b (R's coordinates, in the factorization's order): the
  // solution, in z's order.
  Eigen::MatrixXd SolveR(const Eigen::MatrixXd& y) const {
    if (sweep) return sweep->SolveR(y);
    return qr.RBlock().triangularView<Eigen::Upper>().solve(y);
  }
  // R (upper triangular, R^T R = A^T A, zero below the diagonal) in z's order; formed once, by
  // the first caller (safe from concurrent ones).
  const Eigen::MatrixXd& UpperR() const {
    std::call_once(upper_r_formed, [this] {
      upper_r =
          sweep ? sweep->UpperR() : Eigen::MatrixXd(qr.RBlock().triangularView<Eigen::Upper>());
    });
    return upper_r;
  }

  MatrixPool* pool;  // the problem's: the factor's matrix comes from it and goes back to it
  Eigen::VectorXd theta;
  GroupedQR qr;
  // Instead of qr: one crossing's sweep, or the joint one (InnerFactorization::kJointSweep).
  std::unique_ptr<SweepQR> sweep;
  mutable std::once_flag upper_r_formed;
  mutable Eigen::MatrixXd upper_r;
  // A single sweep only (the spectrum prior solves it again): the right-hand side, in the
  // row layout.
  Eigen::VectorXd b;
  Eigen::VectorXd z;
  Eigen::VectorXd residual;  // A z - b
  double cost = 0.0;         // 0.5 |residual|^2 + the parameters' prior
  // Per crossing and step, the recurrence solved for q_{k+1} (it depends on theta only):
  // q_{k+1} = T_previous q_{k-1} + T_current q_k - J_next^-1 (the rest), in its coupled blocks.
  std::vector<std::vector<SplitRecurrenceStep>> steps;
  int threads = 1;  // for the crossings' passes (Linearize's and the sensitivity's)
  // With the sensitivity: D = P_perp E (rows x free) and X = (A^T A)^-1 A^T E (nz x free), E =
  // d residual / d theta at fixed z (kept for a single sweep only, as b).
  Eigen::MatrixXd sensitivity, reduced_jacobian, coupling;
};

// Per crossing and step what Linearize's passes read besides the recurrence (L.steps): the
// recurrence's Jacobian in the profile and its rest at zero states and profile.
struct OutputErrorProblem::StepTerms {
  std::vector<std::vector<Eigen::MatrixXd>> J_knots;  // per step; column i: d r / d c_knots[i]
  std::vector<std::vector<Eigen::VectorXd>> r0;
};

// Row d (a car-body channel) of the second difference x[2] - 2 x[1] + x[0] of three consecutive
// steps' values (the states, or their derivatives in z or theta): over dt^2, that channel's
// acceleration at the middle step, what a measurement row compares with the measured sample.
template <class Matrix>
auto SecondDifference(const Matrix (&x)[3], Eigen::Index d) {
  return x[2].row(d) - 2.0 * x[1].row(d) + x[0].row(d);
}
inline double SecondDifference(const Eigen::VectorXd (&x)[3], Eigen::Index d) {
  return x[2](d) - 2.0 * x[1](d) + x[0](d);
}

// The stage (of `begin`'s) that holds step k: the last one beginning at or before it (stages may
// be empty).
inline int StageOf(const std::vector<size_t>& begin, size_t k) {
  const int s =
      static_cast<int>(std::upper_bound(begin.begin(), begin.end(), k) - begin.begin()) - 1;
  return std::clamp(s, 0, static_cast<int>(begin.size()) - 2);
}

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_OUTPUT_ERROR_LINEARIZATION_H_
