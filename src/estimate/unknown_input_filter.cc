#include "railvbi/estimate/unknown_input_filter.h"

#include <glog/logging.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "railvbi/core/input_error.h"
#include "railvbi/estimate/mode_windows.h"
#include "railvbi/estimate/zoh_discretization.h"

namespace railvbi {
namespace {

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

// The free motion of each bridge mode over one step, [q; q'] -> Phi_i [q; q'], for the modes
// outside the filter's live block. The transitions are kept for the last step length and
// recomputed when the step changes by more than 1e-9 of itself (time stamps differ by rounding
// from one interval to the next).
class FreeModes {
 public:
  explicit FreeModes(const VbiModel& model) : model_(model) {}

  const Eigen::Matrix2d& Transition(int mode, double dt_s) {
    if (!(std::abs(dt_s - dt_s_) <= 1e-9 * dt_s)) {
      const ModalBasis* basis = model_.bridge_basis();
      transitions_.resize(static_cast<size_t>(model_.num_modes()));
      for (int i = 0; i < model_.num_modes(); ++i) {
        const double w = basis->omega_radps()(i), zeta = basis->damping_ratio();
        Eigen::Matrix2d A;
        A << 0.0, 1.0, -w * w, -2.0 * zeta * w;
        transitions_[static_cast<size_t>(i)] = (A * dt_s).exp();
      }
      dt_s_ = dt_s;
    }
    return transitions_[static_cast<size_t>(mode)];
  }

 private:
  const VbiModel& model_;
  double dt_s_ = -1.0;
  std::vector<Eigen::Matrix2d> transitions_;
};

// Where the states of a model on some modes (VbiModel::OnModes) sit in the full model's state
// [yc, theta, modes; their rates].
std::vector<int> FullStateIndices(int full_dofs, const std::vector<int>& modes) {
  std::vector<int> dofs = {0, 1};
  for (int i : modes) dofs.push_back(2 + i);
  std::vector<int> index = dofs;
  for (int d : dofs) index.push_back(full_dofs + d);
  return index;
}

// R = D^-1 (y - H x - G f): with two channels and two unknown inputs, D is square and the
// paper's weighted solution (D^T W D)^-1 D^T W (...) of Eqs. 49-50 is this for every W.
Eigen::Vector2d IdentifyInput(const ContinuousStateSpace& s, const Eigen::VectorXd& x,
                              const Eigen::Vector2d& y) {
  return s.D.partialPivLu().solve(y - s.H * x - s.g);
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
  const Eigen::Matrix2d& P = options.measurement_covariance;
  // In the projected reading the gain is zero and no output depends on the covariance; it is
  // propagated only when the update uses it (literal) or a test reads it.
  const bool literal = options.innovation == Innovation::kLiteral;
  const bool track_covariance = literal || options.check_covariance;

  FilterEstimate out;
  out.R_f_m.resize(N);
  out.R_r_m.resize(N);
  out.x.resize(N, 2 * n);
  if (options.check_covariance) {
    out.covariance_min_eigenvalue.resize(N);
    out.covariance_asymmetry.resize(N);
  }

  Eigen::VectorXd xhat = Eigen::VectorXd::Zero(2 * n);
  double initial_variance = 1.0;
  if (options.start == FilterStart::kStatic) {
    VbiMatrices standing;
    model.Assemble({c.x_front_m(0), 0.0, 0.0}, &standing);
    xhat.head(n) = standing.K.partialPivLu().solve(standing.f);
    initial_variance = options.initial_covariance;
  }

  // The filter works on a live block: the car body and the modes whose window (ModeWindows)
  // overlaps the step. The others move freely: they are neither read by the measurements nor
  // driven by the vehicle, so the block's estimates are those of the whole state, at a cost per
  // sample set by the modes the vehicle touches, not by the bridge's length. A mode joins the
  // block uncorrelated with it (its covariance its own free propagation from the start), and
  // leaves it marginalized: in the literal reading the whole-state filter would still correct
  // a mode left behind through its correlation with the block, which changes no later R.
  const std::vector<ModeWindow> windows = ModeWindows(model, c);
  FreeModes free_modes(model);
  std::vector<Eigen::Matrix2d> free_covariance(static_cast<size_t>(model.num_modes()),
                                               initial_variance * Eigen::Matrix2d::Identity());
  std::vector<int> live;
  std::vector<bool> is_live(static_cast<size_t>(model.num_modes()), false);
  VbiModel live_model = model.OnModes(live);
  std::vector<int> index = FullStateIndices(n, live);
  Eigen::MatrixXd Phat = initial_variance * Eigen::MatrixXd::Identity(4, 4);
  const auto make_live = [&](int from, int to) {
    std::vector<int> modes;
    for (int i = 0; i < model.num_modes(); ++i)
      if (windows[static_cast<size_t>(i)].Overlaps(from, to)) modes.push_back(i);
    if (modes == live) return false;
    const std::vector<int> new_index = FullStateIndices(n, modes);
    if (track_covariance) {
      std::vector<int> old_slot(2 * static_cast<size_t>(n), -1);
      for (size_t s = 0; s < index.size(); ++s) old_slot[static_cast<size_t>(index[s])] = int(s);
      const auto size = static_cast<Eigen::Index>(new_index.size());
      Eigen::MatrixXd next = Eigen::MatrixXd::Zero(size, size);
      const Eigen::Index half = size / 2;
      for (Eigen::Index a = 0; a < size; ++a) {
        for (Eigen::Index b = 0; b < size; ++b) {
          const int oa = old_slot[static_cast<size_t>(new_index[a])];
          const int ob = old_slot[static_cast<size_t>(new_index[b])];
          if (oa >= 0 && ob >= 0) next(a, b) = Phat(oa, ob);
        }
      }
      for (size_t j = 0; j < modes.size(); ++j) {
        const int i = modes[j];
        if (is_live[static_cast<size_t>(i)]) continue;
        const Eigen::Index q = 2 + static_cast<Eigen::Index>(j), qd = half + q;
        const Eigen::Matrix2d& Pi = free_covariance[static_cast<size_t>(i)];
        next(q, q) = Pi(0, 0);
        next(q, qd) = Pi(0, 1);
        next(qd, q) = Pi(1, 0);
        next(qd, qd) = Pi(1, 1);
      }
      Phat = std::move(next);
    }
    std::fill(is_live.begin(), is_live.end(), false);
    for (int i : modes) is_live[static_cast<size_t>(i)] = true;
    live = std::move(modes);
    index = new_index;
    live_model = model.OnModes(live);
    return true;
  };
  const auto live_state = [&]() {
    Eigen::VectorXd x(static_cast<Eigen::Index>(index.size()));
    for (size_t s = 0; s < index.size(); ++s) x(static_cast<Eigen::Index>(s)) = xhat(index[s]);
    return x;
  };

  const Eigen::MatrixX2d y = BridgedCarBodyChannels(c);
  const auto measured = [&y](int k) { return Eigen::Vector2d(y.row(k).transpose()); };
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

  make_live(0, 0);
  ContinuousStateSpace previous = StateSpaceAt(live_model, c, 0);
  Eigen::Vector2d R = IdentifyInput(previous, live_state(), measured(0));
  record(0, R);
  for (int k = 1; k < N; ++k) {
    const double dt = c.t_s(k) - c.t_s(k - 1);
    if (!(dt > 0.0)) {
      std::ostringstream msg;
      msg << "measurements: t_s must increase, found t_s = " << c.t_s(k) << " after "
          << c.t_s(k - 1) << " (sample " << k << ")";
      throw InputError(msg.str());
    }
    if (make_live(k - 1, k)) previous = StateSpaceAt(live_model, c, k - 1);
    for (int i = 0; i < model.num_modes(); ++i) {
      if (is_live[static_cast<size_t>(i)]) continue;
      const Eigen::Matrix2d& Phi = free_modes.Transition(i, dt);
      const Eigen::Vector2d qi = Phi * Eigen::Vector2d(xhat(2 + i), xhat(n + 2 + i));
      xhat(2 + i) = qi(0);
      xhat(n + 2 + i) = qi(1);
      if (track_covariance) {
        Eigen::Matrix2d& Pi = free_covariance[static_cast<size_t>(i)];
        Pi = Phi * Pi * Phi.transpose() + options.process_noise * Eigen::Matrix2d::Identity();
      }
    }

    // Prediction with the matrices of step k-1 held over the interval (Eqs. 35-37, 47), the
    // input the one identified at k-1: x = Phi x + gamma + Omega R.
    Eigen::VectorXd x = ZohStep(previous, dt, live_state(), R);
    const ContinuousStateSpace current = StateSpaceAt(live_model, c, k);
    if (track_covariance) {
      const DiscreteStep step = DiscretizeZoh(previous, dt);
      const Eigen::MatrixXd C = step.Omega * previous.D.inverse();
      const Eigen::MatrixXd PhiBar = step.Phi - C * previous.H;
      const auto size = PhiBar.rows();
      Eigen::MatrixXd Ppred = PhiBar * Phat * PhiBar.transpose() + C * P * C.transpose() +
                              options.process_noise * Eigen::MatrixXd::Identity(size, size);
      Ppred = 0.5 * (Ppred + Ppred.transpose());
      // Update (Eqs. 39, 45, 46). Projected: W = I - D D+ = 0, no update.
      Eigen::MatrixXd gain = Eigen::MatrixXd::Zero(size, 2);
      if (literal) {
        const Eigen::Matrix2d S = current.H * Ppred * current.H.transpose() + P;
        gain = S.ldlt().solve(current.H * Ppred).transpose();
        x += gain * (measured(k) - current.H * x - current.g);
      }
      Phat = JosephUpdate(Ppred, gain, current.H, P);
    }
    for (size_t s = 0; s < index.size(); ++s) xhat(index[s]) = x(static_cast<Eigen::Index>(s));
    R = IdentifyInput(current, x, measured(k));
    record(k, R);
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
