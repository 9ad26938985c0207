#ifndef RAILVBI_CALIBRATE_DYNAMICS_RESIDUAL_H_
#define RAILVBI_CALIBRATE_DYNAMICS_RESIDUAL_H_

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "railvbi/calibrate/crossing_dynamics.h"
#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/calibrate/profile_grid.h"
#include "railvbi/calibrate/theta_layout.h"

namespace railvbi {

// The force balance at interior sample k of a crossing, whitened (MODEL.md 9):
//   e_k = W sum_g s_g(theta) [ M_gk D2q + C_gk Dq + (K_g,k-1 q_{k-1} + 2 K_gk q_k
//                               + K_g,k+1 q_{k+1}) / 4 - (p_g,k-1 + 2 p_gk + p_g,k+1) / 4 ],
//   D2q = (q_{k+1} - 2 q_k + q_{k-1}) / dt^2,  Dq = (q_{k+1} - q_{k-1}) / (2 dt),
//   p_gt = f_gt + F_gt R_t + F'_gt R'_t + F''_gt R''_t  (R of both axles from the B-spline),
//   s_g = exp(A_g theta) (TermGroupExponents),  W = diag(sqrt_information).
// Bilinear in the states and the profile given theta; analytic Jacobians.
// Parameter blocks: q_{k-1}, q_k, q_{k+1} (n each), theta (layout.size(): ThetaLayout), then one
// block of size 1 per profile coefficient in knots().
class DynamicsResidual final : public ceres::CostFunction {
 public:
  // The theta block is laid out by `layout`; this residual belongs to crossing `crossing`.
  DynamicsResidual(const CrossingDynamics& dynamics, int k, const ProfileGrid& grid,
                   const Eigen::VectorXd& sqrt_information,
                   const ThetaLayout& layout = ThetaLayout(), int crossing = 0);

  // The profile coefficients (global knot indices) the residual reads, in block order.
  const std::vector<int>& knots() const { return knots_; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  // The residual as the output-error pass solves it (OutputErrorProblem): linear in the states and
  // the profile, r = sum_b J_b q_b + J_knots c + rest (b: q_{k-1}, q_k, q_{k+1}) at theta, each
  // J_b given as its block on coupled() and its diagonal, J_knots nonzero only on coupled()'s
  // rows: Evaluate's Jacobians at zero states and profile, in work that follows the terms'
  // nonzeros rather than n^2. False when theta's multipliers are not finite.
  struct Recurrence {
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    RowMajor blocks[3];            // coupled x coupled
    Eigen::VectorXd diagonals[3];  // n, every state's own entry (a free state's whole row)
    Eigen::MatrixXd J_knots;       // n x knots()
    Eigen::VectorXd rest;          // n: the residual at zero states and profile
  };
  bool EvaluateRecurrence(const double* theta, Recurrence* out) const;
  // The states a term of this residual couples (sorted): an off-diagonal nonzero of a group's M,
  // C or K at the three samples touches both its row's and its column's state, a nonzero of the
  // profile's load its row's (the car body, and the modes of a span an axle is on). From the
  // nonzero patterns of every term Evaluate reads, which theta does not change.
  const std::vector<int>& coupled() const { return coupled_; }

 private:
  struct AxleRead {  // one axle at one of the three samples
    int time;        // 0, 1, 2 for k-1, k, k+1
    int axle;        // 0 front, 1 rear
    SplineStencil stencil;
    std::array<int, 4> block;  // positions of the stencil's coefficients in knots_
  };

  const CrossingDynamics& dynamics_;
  int k_;
  int n_;
  ThetaLayout layout_;
  int crossing_;
  Eigen::VectorXd sqrt_information_;
  std::vector<int> knots_;
  std::vector<AxleRead> reads_;
  std::vector<int> coupled_;
  std::vector<int> slot_;         // per state its place in coupled_, -1 for a free one
  std::vector<int> every_state_;  // 0 .. n-1

  // An axle read's load per unit R, R' and R'' (whitened, time-weighted, summed over the groups)
  // on `rows`: the profile's Jacobian is the stencil's combination of these.
  void LoadPerUnit(const AxleRead& read, const VbiTerms::Multipliers& s,
                   const std::vector<int>& rows, Eigen::VectorXd per_unit[3]) const;
};

}  // namespace railvbi

#endif  // RAILVBI_CALIBRATE_DYNAMICS_RESIDUAL_H_
