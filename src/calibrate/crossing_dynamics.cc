#include "railvbi/calibrate/crossing_dynamics.h"

#include <glog/logging.h>

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "railvbi/core/input_error.h"

namespace railvbi {

CrossingDynamics::CrossingDynamics(const VbiModel& model, const Crossing& c)
    : axle_spacing_m_(model.vehicle().axle_spacing_m()), num_dofs_(model.num_dofs()) {
  const int N = c.num_samples();
  // Fewer leave the states undetermined (3 samples: 3n unknowns, n + 2 equations).
  if (N < 10) {
    throw InputError("measurements: the smoother needs at least 10 samples, found " +
                     std::to_string(N));
  }
  dt_s_ = (c.t_s(N - 1) - c.t_s(0)) / (N - 1);
  for (int k = 1; k < N; ++k) {
    if (std::abs(c.t_s(k) - c.t_s(k - 1) - dt_s_) > 1e-6 * dt_s_) {
      std::ostringstream msg;
      msg << "measurements: the smoother needs uniform sampling; expected t_s steps of " << dt_s_
          << " s, found " << c.t_s(k) - c.t_s(k - 1) << " s at sample " << k;
      throw InputError(msg.str());
    }
  }
  terms_.resize(N);
  x_front_m_.resize(N);
  for (int k = 0; k < N; ++k) {
    model.AssembleTerms({c.x_front_m(k), c.v_mps(k), c.a_mps2(k)}, &terms_[k]);
    x_front_m_[k] = c.x_front_m(k);
  }
}

VbiMatrices CrossingDynamics::Combined(int k, const VbiTerms::Multipliers& m) const {
  VbiMatrices s;
  terms_[k].Combine(m, &s);
  return s;
}

std::vector<Eigen::VectorXd> CrossingDynamics::Loads(const Profile& profile,
                                                     const VbiTerms::Multipliers& m) const {
  std::vector<Eigen::VectorXd> loads(terms_.size());
  for (size_t k = 0; k < terms_.size(); ++k) {
    Eigen::Vector2d R, dR, d2R;
    for (int j = 0; j < 2; ++j) {
      const ProfileSample s = profile.At(x_front_m_[k] - j * axle_spacing_m_);
      R(j) = s.R_m, dR(j) = s.dR, d2R(j) = s.d2R_1pm;
    }
    loads[k] = Combined(static_cast<int>(k), m).Load(R, dR, d2R);
  }
  return loads;
}

Eigen::VectorXd CrossingDynamics::Residual(int k, const std::vector<Eigen::VectorXd>& q,
                                           const std::vector<Eigen::VectorXd>& p,
                                           const VbiTerms::Multipliers& m) const {
  CHECK(k >= 1 && k + 1 < num_samples());
  const VbiMatrices before = Combined(k - 1, m), now = Combined(k, m), after = Combined(k + 1, m);
  const double dt = dt_s_;
  return now.M * (q[k + 1] - 2.0 * q[k] + q[k - 1]) / (dt * dt) +
         now.C * (q[k + 1] - q[k - 1]) / (2.0 * dt) +
         0.25 * (before.K * q[k - 1] + 2.0 * now.K * q[k] + after.K * q[k + 1]) -
         0.25 * (p[k - 1] + 2.0 * p[k] + p[k + 1]);
}

std::vector<Eigen::VectorXd> CrossingDynamics::Simulate(const Eigen::VectorXd& q0,
                                                        const Eigen::VectorXd& q1,
                                                        const std::vector<Eigen::VectorXd>& p,
                                                        const VbiTerms::Multipliers& m) const {
  const int N = num_samples();
  const double dt = dt_s_;
  std::vector<Eigen::VectorXd> q(N);
  q[0] = q0;
  q[1] = q1;
  VbiMatrices before = Combined(0, m), now = Combined(1, m);
  for (int k = 1; k + 1 < N; ++k) {
    const VbiMatrices after = Combined(k + 1, m);
    const Eigen::MatrixXd lhs = now.M / (dt * dt) + now.C / (2.0 * dt) + 0.25 * after.K;
    const Eigen::VectorXd rhs =
        0.25 * (p[k - 1] + 2.0 * p[k] + p[k + 1]) - now.M * (q[k - 1] - 2.0 * q[k]) / (dt * dt) +
        now.C * q[k - 1] / (2.0 * dt) - 0.25 * (before.K * q[k - 1] + 2.0 * now.K * q[k]);
    q[k + 1] = lhs.partialPivLu().solve(rhs);
    before = now;
    now = after;
  }
  return q;
}

}  // namespace railvbi
