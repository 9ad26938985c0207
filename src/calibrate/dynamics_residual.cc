#include "railvbi/calibrate/dynamics_residual.h"

#include <glog/logging.h>

#include <algorithm>
#include <array>
#include <numeric>

namespace railvbi {
namespace {

constexpr double kTimeWeight[3] = {0.25, 0.5, 0.25};  // (p_{k-1} + 2 p_k + p_{k+1}) / 4

// y += w A x and Y += w A over A's nonzeros (an empty A, a member its group never has, adds
// nothing); written out, as Eigen's sparse products would make a temporary per call.
void AddProduct(double w, const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x,
                Eigen::VectorXd* y) {
  for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
    const double wx = w * x(j);
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      (*y)(it.row()) += it.value() * wx;
  }
}
void AddScaled(double w, const Eigen::SparseMatrix<double>& A, Eigen::MatrixXd* Y) {
  for (Eigen::Index j = 0; j < A.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it)
      (*Y)(it.row(), j) += w * it.value();
}
void AddColumn(double w, const Eigen::MatrixXd& A, int column, Eigen::VectorXd* y) {
  if (A.size() > 0) *y += w * A.col(column);
}

// d/dq_{k-1}, d/dq_k, d/dq_{k+1} (rows) of D2q, Dq and the K average (columns).
using StateCoefficients = std::array<std::array<double, 3>, 3>;
StateCoefficients StateCoefficientsOf(double dt) {
  return {{{1.0 / (dt * dt), -1.0 / (2.0 * dt), 0.25},
           {-2.0 / (dt * dt), 0.0, 0.5},
           {1.0 / (dt * dt), 1.0 / (2.0 * dt), 0.25}}};
}

}  // namespace

DynamicsResidual::DynamicsResidual(const CrossingDynamics& dynamics, int k, const ProfileGrid& grid,
                                   const Eigen::VectorXd& sqrt_information,
                                   const ThetaLayout& layout, int crossing)
    : dynamics_(dynamics),
      k_(k),
      n_(dynamics.num_dofs()),
      layout_(layout),
      crossing_(crossing),
      sqrt_information_(sqrt_information) {
  CHECK(k >= 1 && k + 1 < dynamics.num_samples());
  CHECK_EQ(sqrt_information.size(), n_);
  for (int t = 0; t < 3; ++t) {
    for (int j = 0; j < 2; ++j) {
      const double x = dynamics.x_front_m(k - 1 + t) - j * dynamics.axle_spacing_m();
      AxleRead read{t, j, grid.At(x), {}};
      for (int m = 0; m < 4; ++m) {
        const int knot = read.stencil.first + m;
        auto it = std::find(knots_.begin(), knots_.end(), knot);
        if (it == knots_.end()) it = knots_.insert(knots_.end(), knot);
        read.block[m] = static_cast<int>(it - knots_.begin());
      }
      reads_.push_back(read);
    }
  }
  std::vector<char> coupled(n_, 0);
  for (int t = 0; t < 3; ++t) {
    for (const VbiTerms::Part& part : dynamics.terms(k - 1 + t).group) {
      for (const Eigen::SparseMatrix<double>* A : {&part.M, &part.C, &part.K}) {
        for (Eigen::Index j = 0; j < A->outerSize(); ++j) {
          for (Eigen::SparseMatrix<double>::InnerIterator it(*A, j); it; ++it) {
            if (it.row() != j) coupled[it.row()] = coupled[j] = 1;
          }
        }
      }
      for (const Eigen::MatrixXd* F : {&part.F, &part.F_slope, &part.F_curvature}) {
        for (Eigen::Index i = 0; i < F->rows(); ++i) {
          if ((F->row(i).array() != 0.0).any()) coupled[i] = 1;
        }
      }
    }
  }
  every_state_.resize(n_);
  std::iota(every_state_.begin(), every_state_.end(), 0);
  slot_.assign(n_, -1);
  for (int i = 0; i < n_; ++i) {
    if (!coupled[i]) continue;
    slot_[i] = static_cast<int>(coupled_.size());
    coupled_.push_back(i);
  }
  set_num_residuals(n_);
  std::vector<int32_t>* sizes = mutable_parameter_block_sizes();
  sizes->assign({n_, n_, n_, layout_.size()});
  sizes->insert(sizes->end(), knots_.size(), 1);
}

void DynamicsResidual::LoadPerUnit(const AxleRead& read, const VbiTerms::Multipliers& s,
                                   const std::vector<int>& rows, Eigen::VectorXd per_unit[3]) const {
  const VbiTerms& terms = dynamics_.terms(k_ - 1 + read.time);
  const Eigen::Index m = static_cast<Eigen::Index>(rows.size());
  for (int d = 0; d < 3; ++d) per_unit[d].setZero(m);
  for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
    const VbiTerms::Part& at = terms.group[g];
    const Eigen::MatrixXd* F[3] = {&at.F, &at.F_slope, &at.F_curvature};
    for (int d = 0; d < 3; ++d) {
      if (F[d]->size() == 0) continue;
      for (Eigen::Index a = 0; a < m; ++a) per_unit[d](a) += s(g) * (*F[d])(rows[a], read.axle);
    }
  }
  for (int d = 0; d < 3; ++d) {
    for (Eigen::Index a = 0; a < m; ++a)
      per_unit[d](a) *= -kTimeWeight[read.time] * sqrt_information_(rows[a]);
  }
}

bool DynamicsResidual::Evaluate(double const* const* parameters, double* residuals,
                                double** jacobians) const {
  using Vec = Eigen::Map<const Eigen::VectorXd>;
  const Vec q0(parameters[0], n_), q1(parameters[1], n_), q2(parameters[2], n_);
  const ParameterVector theta = layout_.Effective(parameters[3], crossing_);
  const VbiTerms::Multipliers s = GroupMultipliers(theta);
  const double dt = dynamics_.dt_s();
  const VbiTerms* terms[3] = {&dynamics_.terms(k_ - 1), &dynamics_.terms(k_),
                              &dynamics_.terms(k_ + 1)};

  // R, R', R'' of each axle at each time.
  double R[3][2][3] = {};
  for (const AxleRead& read : reads_) {
    for (int m = 0; m < 4; ++m) {
      const double c = parameters[4 + read.block[m]][0];
      R[read.time][read.axle][0] += read.stencil.w[m] * c;
      R[read.time][read.axle][1] += read.stencil.dw[m] * c;
      R[read.time][read.axle][2] += read.stencil.d2w[m] * c;
    }
  }
  const Eigen::VectorXd d2q = (q2 - 2.0 * q1 + q0) / (dt * dt);
  const Eigen::VectorXd dq = (q2 - q0) / (2.0 * dt);

  // Each group's unscaled residual r_g, and the total.
  Eigen::MatrixXd r_group(n_, VbiTerms::kNumGroups);
  Eigen::VectorXd r(n_);
  for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
    const VbiTerms::Part& now = terms[1]->group[g];
    r.setZero();
    AddProduct(1.0, now.M, d2q, &r);
    AddProduct(1.0, now.C, dq, &r);
    AddProduct(0.25, terms[0]->group[g].K, q0, &r);
    AddProduct(0.5, now.K, q1, &r);
    AddProduct(0.25, terms[2]->group[g].K, q2, &r);
    for (int t = 0; t < 3; ++t) {
      const VbiTerms::Part& at = terms[t]->group[g];
      if (at.f.size() > 0) r -= kTimeWeight[t] * at.f;
      for (int j = 0; j < 2; ++j) {
        AddColumn(-kTimeWeight[t] * R[t][j][0], at.F, j, &r);
        AddColumn(-kTimeWeight[t] * R[t][j][1], at.F_slope, j, &r);
        AddColumn(-kTimeWeight[t] * R[t][j][2], at.F_curvature, j, &r);
      }
    }
    r_group.col(g) = r;
  }
  Eigen::Map<Eigen::VectorXd> out(residuals, n_);
  out = sqrt_information_.asDiagonal() * (r_group * s);
  if (jacobians == nullptr) return true;

  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const auto W = sqrt_information_.asDiagonal();
  const StateCoefficients coefficient = StateCoefficientsOf(dt);
  for (int b = 0; b < 3; ++b) {
    if (jacobians[b] == nullptr) continue;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n_, n_);
    for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
      const VbiTerms::Part& now = terms[1]->group[g];
      AddScaled(s(g) * coefficient[b][0], now.M, &J);
      if (coefficient[b][1] != 0.0) AddScaled(s(g) * coefficient[b][1], now.C, &J);
      AddScaled(s(g) * coefficient[b][2], terms[b]->group[g].K, &J);
    }
    Eigen::Map<RowMajor>(jacobians[b], n_, n_) = W * J;
  }
  if (jacobians[3] != nullptr) {
    // d e / d theta_p = W sum_g s_g A_gp r_g, in the column of the block this crossing reads.
    const Eigen::MatrixXd d_theta = W * (r_group * s.asDiagonal() * TermGroupExponents());
    Eigen::Map<RowMajor> J(jacobians[3], n_, layout_.size());
    J.setZero();
    for (int p = 0; p < kNumModelParameters; ++p)
      J.col(layout_.Index(static_cast<ModelParameter>(p), crossing_)) = d_theta.col(p);
  }
  for (size_t i = 0; i < knots_.size(); ++i) {
    if (jacobians[4 + i] != nullptr) Eigen::Map<Eigen::VectorXd>(jacobians[4 + i], n_).setZero();
  }
  for (const AxleRead& read : reads_) {
    Eigen::VectorXd per_unit[3];
    LoadPerUnit(read, s, every_state_, per_unit);
    for (int m = 0; m < 4; ++m) {
      double* jac = jacobians[4 + read.block[m]];
      if (jac == nullptr) continue;
      Eigen::Map<Eigen::VectorXd>(jac, n_) += read.stencil.w[m] * per_unit[0] +
                                              read.stencil.dw[m] * per_unit[1] +
                                              read.stencil.d2w[m] * per_unit[2];
    }
  }
  return true;
}

bool DynamicsResidual::EvaluateRecurrence(const double* theta, Recurrence* out) const {
  const VbiTerms::Multipliers s = GroupMultipliers(layout_.Effective(theta, crossing_));
  if (!s.allFinite()) return false;
  const double dt = dynamics_.dt_s();
  const VbiTerms* terms[3] = {&dynamics_.terms(k_ - 1), &dynamics_.terms(k_),
                              &dynamics_.terms(k_ + 1)};
  const Eigen::Index m = static_cast<Eigen::Index>(coupled_.size());
  const StateCoefficients coefficient = StateCoefficientsOf(dt);
  const Eigen::VectorXd& W = sqrt_information_;
  for (int b = 0; b < 3; ++b) {
    out->blocks[b].setZero(m, m);
    out->diagonals[b].setZero(n_);
    const auto add = [&](double w, const Eigen::SparseMatrix<double>& A) {
      for (Eigen::Index j = 0; j < A.outerSize(); ++j) {
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
          const double value = w * W(it.row()) * it.value();
          if (slot_[j] >= 0) {  // both coupled (a free state's only entry is its diagonal)
            DCHECK_GE(slot_[it.row()], 0) << "a term the constructor's pattern did not see";
            out->blocks[b](slot_[it.row()], slot_[j]) += value;
          } else {
            out->diagonals[b](j) += value;
          }
        }
      }
    };
    for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
      const VbiTerms::Part& now = terms[1]->group[g];
      add(s(g) * coefficient[b][0], now.M);
      if (coefficient[b][1] != 0.0) add(s(g) * coefficient[b][1], now.C);
      add(s(g) * coefficient[b][2], terms[b]->group[g].K);
    }
    for (Eigen::Index a = 0; a < m; ++a) out->diagonals[b](coupled_[a]) = out->blocks[b](a, a);
  }
  out->rest.setZero(n_);
  for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
    for (int t = 0; t < 3; ++t) {
      const Eigen::VectorXd& f = terms[t]->group[g].f;
      if (f.size() > 0) out->rest -= (s(g) * kTimeWeight[t]) * f;
    }
  }
  out->rest = W.asDiagonal() * out->rest;
  // The profile's load, as in Evaluate, on the coupled rows.
  out->J_knots.setZero(n_, static_cast<Eigen::Index>(knots_.size()));
  for (const AxleRead& read : reads_) {
    Eigen::VectorXd per_unit[3];
    LoadPerUnit(read, s, coupled_, per_unit);
    for (int q = 0; q < 4; ++q) {
      for (Eigen::Index a = 0; a < m; ++a) {
        out->J_knots(coupled_[a], read.block[q]) += read.stencil.w[q] * per_unit[0](a) +
                                                    read.stencil.dw[q] * per_unit[1](a) +
                                                    read.stencil.d2w[q] * per_unit[2](a);
      }
    }
  }
  return true;
}

}  // namespace railvbi
