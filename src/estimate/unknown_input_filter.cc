#include "railvbi/estimate/unknown_input_filter.h"

#include <glog/logging.h>

#include <Eigen/Dense>
#include <algorithm>
#include <vector>
#include <sstream>

#include "railvbi/core/input_error.h"
#include "railvbi/estimate/zoh_discretization.h"

namespace railvbi {
namespace {

// D+ = (D^T D)^-1 D^T.
Eigen::Matrix2d PseudoInverse(const Eigen::Matrix2d& D) {
  return (D.transpose() * D).ldlt().solve(D.transpose());
}

ContinuousStateSpace StateSpaceAt(const VbiModel& model, const Crossing& c, int k) {
  VbiMatrices system;
  model.Assemble({c.x_front_m(k), c.v_mps(k), c.a_mps2(k)}, &system);
  return MakeStateSpace(system);
}

// Joseph form (I - K H) P (I - K H)^T + K R K^T, symmetrized.
Eigen::MatrixXd JosephUpdate(const Eigen::MatrixXd& P, const Eigen::MatrixXd& gain,
                             const Eigen::MatrixXd& H, const Eigen::Matrix2d& R) {
  const Eigen::MatrixXd I_KH = Eigen::MatrixXd::Identity(P.rows(), P.cols()) - gain * H;
  const Eigen::MatrixXd updated = I_KH * P * I_KH.transpose() + gain * R * gain.transpose();
  return 0.5 * (updated + updated.transpose());
}

// The car body's channels with each run of lost samples (Crossing::missing) bridged by the
// quadratic that fits, in least squares, the 10 samples either side of it. The zero dynamics of the filter integrate the car body's
// acceleration twice, so a gap must be bridged by what the car body most likely did, not
// skipped: an error in its velocity at the gap's end stays, and grows as a displacement. A fit,
// not the line between the two samples at the gap's edges, so their noise does not become such
// an error.
Eigen::MatrixX2d BridgedCarBodyChannels(const Crossing& c) {
  const int N = c.num_samples();
  Eigen::MatrixX2d y(N, 2);
  y << c.yc_dd_mps2, c.theta_dd_radps2;
  for (int first = 0; first < N; ++first) {
    if (c.observed(first)) continue;
    int end = first;  // one past the gap
    while (end < N && !c.observed(end)) ++end;
    const int reach = 10;
    std::vector<int> rows;
    for (int k = std::max(0, first - reach); k < std::min(N, end + reach); ++k)
      if (c.observed(k)) rows.push_back(k);
    const double t0 = c.t_s(first), scale = c.t_s(std::min(N - 1, end)) - t0 + 1e-3;
    const auto powers = [&](int k) {
      const double s = (c.t_s(k) - t0) / scale;
      return Eigen::RowVector3d(1.0, s, s * s);
    };
    const int degree = std::min<int>(2, static_cast<int>(rows.size()) - 1);  // fewer near an end
    if (degree < 0) break;  // nothing observed: nothing to bridge with
    Eigen::MatrixXd basis(rows.size(), degree + 1);
    for (size_t i = 0; i < rows.size(); ++i) basis.row(i) = powers(rows[i]).head(degree + 1);
    const Eigen::MatrixXd fit = basis.colPivHouseholderQr().solve(y(rows, Eigen::all));
    for (int k = first; k < end; ++k) y.row(k) = powers(k).head(degree + 1) * fit;
    first = end;
  }
  return y;
}

}  // namespace

bool UnknownInputFilterOptions::IsValid(std::string* why) const {
  std::ostringstream problems;
  if (!(process_noise >= 0.0)) {
    problems << "filter.process_noise must be >= 0, found " << process_noise << "\n";
  }
  if (!(initial_covariance > 0.0)) {
    problems << "filter.initial_covariance must be > 0, found " << initial_covariance << "\n";
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(measurement_covariance);
  if (!measurement_covariance.isApprox(measurement_covariance.transpose()) ||
      !(eig.eigenvalues().minCoeff() > 0.0)) {
    problems << "filter: the measurement covariance must be symmetric positive definite, found "
             << measurement_covariance.format(Eigen::IOFormat(6, 0, ", ", "; ", "", "", "[", "]"))
             << "\n";
  }
  const std::string text = problems.str();
  if (why != nullptr) *why = text;
  return text.empty();
}

FilterEstimate RunUnknownInputFilter(const VbiModel& model, const Crossing& c,
                                     const UnknownInputFilterOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const int N = c.num_samples();
  if (N < 2) throw InputError("filter: the crossing has fewer than 2 samples");
  const int n = model.num_dofs();
  const int ns = 2 * n;
  const Eigen::Matrix2d& P = options.measurement_covariance;
  const Eigen::MatrixXd Q = options.process_noise * Eigen::MatrixXd::Identity(ns, ns);

  FilterEstimate out;
  out.R_f_m.resize(N);
  out.R_r_m.resize(N);
  out.x.resize(N, ns);
  if (options.check_covariance) {
    out.covariance_min_eigenvalue.resize(N);
    out.covariance_asymmetry.resize(N);
  }

  Eigen::VectorXd xhat = Eigen::VectorXd::Zero(ns);
  Eigen::MatrixXd Phat = Eigen::MatrixXd::Identity(ns, ns);
  if (options.start == FilterStart::kStatic) {
    VbiMatrices standing;
    model.Assemble({c.x_front_m(0), 0.0, 0.0}, &standing);
    xhat.head(n) = standing.K.partialPivLu().solve(standing.f);
    Phat *= options.initial_covariance;
  }

  const Eigen::MatrixX2d y = BridgedCarBodyChannels(c);
  const auto measured = [&y](int k) { return Eigen::Vector2d(y.row(k).transpose()); };
  // R = (D^T W D)^-1 D^T W (y - H x - G f), W = (H PHat H^T + P)^-1 (Eqs. 49-50).
  const auto identify = [&](const ContinuousStateSpace& s, const Eigen::VectorXd& x,
                            const Eigen::MatrixXd& Pstate, const Eigen::Vector2d& y) {
    const Eigen::Matrix2d weight = (s.H * Pstate * s.H.transpose() + P).inverse();
    const Eigen::Matrix2d normal = s.D.transpose() * weight * s.D;
    return Eigen::Vector2d(normal.ldlt().solve(s.D.transpose() * weight * (y - s.H * x - s.g)));
  };
  const auto record = [&](int k, const Eigen::Vector2d& R) {
    out.R_f_m(k) = R(0);
    out.R_r_m(k) = R(1);
    out.x.row(k) = xhat.transpose();
    if (options.check_covariance) {
      out.covariance_min_eigenvalue(k) =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Phat, Eigen::EigenvaluesOnly)
              .eigenvalues()
              .minCoeff();
      out.covariance_asymmetry(k) = (Phat - Phat.transpose()).cwiseAbs().maxCoeff();
    }
  };

  ContinuousStateSpace previous = StateSpaceAt(model, c, 0);
  record(0, identify(previous, xhat, Phat, measured(0)));
  for (int k = 1; k < N; ++k) {
    const double dt = c.t_s(k) - c.t_s(k - 1);
    if (!(dt > 0.0)) {
      std::ostringstream msg;
      msg << "measurements: t_s must increase, found t_s = " << c.t_s(k) << " after "
          << c.t_s(k - 1) << " (sample " << k << ")";
      throw InputError(msg.str());
    }
    // Prediction with the matrices of step k-1 held over the interval (Eqs. 35-37, 47).
    const DiscreteStep step = DiscretizeZoh(previous, dt);
    const Eigen::Matrix2d Dp = PseudoInverse(previous.D);
    const Eigen::MatrixXd C = step.Omega * Dp;
    const Eigen::MatrixXd PhiBar = step.Phi - C * previous.H;
    const Eigen::VectorXd xpred = PhiBar * xhat + step.gamma - C * previous.g + C * measured(k - 1);
    Eigen::MatrixXd Ppred = PhiBar * Phat * PhiBar.transpose() + C * P * C.transpose() + Q;
    Ppred = 0.5 * (Ppred + Ppred.transpose());

    // Update (Eqs. 39, 45, 46).
    const ContinuousStateSpace current = StateSpaceAt(model, c, k);
    const Eigen::MatrixXd S = current.H * Ppred * current.H.transpose() + P;
    const Eigen::MatrixXd Lstar = S.ldlt().solve(current.H * Ppred).transpose();
    const Eigen::Vector2d innovation = measured(k) - current.H * xpred - current.g;
    Eigen::MatrixXd gain = Lstar;
    if (options.innovation == Innovation::kProjected) {
      const Eigen::Matrix2d W = Eigen::Matrix2d::Identity() - current.D * PseudoInverse(current.D);
      gain = Lstar * W;
    }
    xhat = xpred + gain * innovation;
    Phat = JosephUpdate(Ppred, gain, current.H, P);
    record(k, identify(current, xhat, Phat, measured(k)));
    previous = current;
  }
  if (model.fidelity() == Fidelity::kFull) {
    const VehicleParams& v = model.vehicle();
    out.R_f_m = RemoveDamperLag(c.t_s, out.R_f_m, v.damper_front_Nspm / v.spring_front_Npm);
    out.R_r_m = RemoveDamperLag(c.t_s, out.R_r_m, v.damper_rear_Nspm / v.spring_rear_Npm);
  }
  return out;
}

Eigen::VectorXd RemoveDamperLag(const Eigen::VectorXd& t_s, const Eigen::VectorXd& u,
                                double tau_s) {
  CHECK_EQ(t_s.size(), u.size());
  Eigen::VectorXd R(u.size());
  if (u.size() == 0) return R;
  R(0) = u(0);  // the start error decays as exp(-t / tau)
  for (Eigen::Index k = 1; k < u.size(); ++k) {
    const double h = 0.5 * (t_s(k) - t_s(k - 1));
    R(k) = ((tau_s - h) * R(k - 1) + h * (u(k) + u(k - 1))) / (tau_s + h);
  }
  return R;
}

}  // namespace railvbi
