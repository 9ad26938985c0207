#include "railvbi/model/vbi_model.h"

#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "railvbi/core/constants.h"
#include "railvbi/model/mode_subset_basis.h"

namespace railvbi {
namespace {

// One axle's view of the system: its car-body lever e (1 for bounce, +L1 or -L2 for pitch),
// its suspension and wheel, and the bridge shapes G, G', G'' under it (zero off the bridge).
struct Axle {
  double x_m;
  double lever_m;
  double spring_Npm;
  double damper_Nspm;
  double wheel_mass_kg;
  double body_share_N;  // the car body's weight carried by this axle
};

// Which of a VbiMatrices' members a term group adds to (Accumulate); the others stay empty.
enum Member { kM = 1, kC = 2, kK = 4, kf = 8, kF = 16, kFSlope = 32, kFCurvature = 64, kAll = 127 };
constexpr int kGroupMembers[VbiTerms::kNumGroups] = {
    kM | kf,                                    // kBodyMass
    kM,                                         // kBodyInertia
    kM | kC | kK | kf | kFSlope | kFCurvature,  // kWheels
    kK | kF,                                    // kSprings
    kC | kK | kFSlope,                          // kDampers
    kM,                                         // kBridgeMass
    kK,                                         // kBridgeStiffness
    kC,                                         // kBridgeDamping
};

void ZeroMatrices(int n, int members, VbiMatrices* s) {
  const auto zero = [members](int member, int rows, int cols, Eigen::MatrixXd* m) {
    if (members & member) {
      m->setZero(rows, cols);
    } else {
      m->resize(0, 0);
    }
  };
  zero(kM, n, n, &s->M);
  zero(kC, n, n, &s->C);
  zero(kK, n, n, &s->K);
  if (members & kf) {
    s->f.setZero(n);
  } else {
    s->f.resize(0);
  }
  zero(kF, n, 2, &s->F);
  zero(kFSlope, n, 2, &s->F_slope);
  zero(kFCurvature, n, 2, &s->F_curvature);
}

// dst += m * src, an empty src being zero.
template <class Source, class Matrix>
void AddScaled(double m, const Source& src, Matrix* dst) {
  if (src.size() > 0) *dst += m * src;
}

// The nonzero entries of `dense` (exact zeros dropped, so every product skips what it would add 0
// for, and sums keep their order and values), which may be nonzero only on the rows and columns
// `touched` marks and on the diagonal; those entries are zeroed again.
Eigen::SparseMatrix<double> TakeNonzeros(const std::vector<int>& touched,
                                         const std::vector<char>& is_touched,
                                         Eigen::MatrixXd* dense) {
  Eigen::SparseMatrix<double> out;
  if (dense->size() == 0) return out;
  const int n = static_cast<int>(dense->rows());
  const auto nonzero = [](double value) { return !(std::abs(value) <= 0.0); };
  // A column's candidate rows: the touched ones, or (outside them) its diagonal.
  const auto each_entry = [&](const auto& visit) {
    for (int j = 0; j < n; ++j) {
      if (!is_touched[j]) {
        visit(j, j);
      } else {
        for (const int i : touched) visit(i, j);
      }
    }
  };
  Eigen::Index count = 0;
  each_entry([&](int i, int j) { count += nonzero((*dense)(i, j)); });
  out.resize(n, n);
  out.reserve(count);
  int column = -1;
  each_entry([&](int i, int j) {
    double& value = (*dense)(i, j);
    while (column < j) out.startVec(++column);
    if (nonzero(value)) out.insertBack(i, j) = value;
    value = 0.0;
  });
  out.finalize();
  return out;
}

}  // namespace

VbiModel::VbiModel(const VehicleParams& vehicle, std::shared_ptr<const ModalBasis> bridge_basis,
                   Fidelity fidelity)
    : vehicle_(vehicle),
      basis_(std::move(bridge_basis)),
      fidelity_(fidelity),
      num_modes_(basis_ ? basis_->num_modes() : 0) {}

VbiModel VbiModel::OnModes(std::vector<int> modes) const {
  CHECK(basis_ != nullptr || modes.empty()) << "a model without a bridge has no modes";
  if (!basis_) return *this;
  return VbiModel(vehicle_, std::make_shared<ModeSubsetBasis>(basis_, std::move(modes)),
                  fidelity_);
}

void VbiModel::Assemble(const VehicleKinematics& kin, VbiMatrices* out) const {
  ZeroMatrices(num_dofs(), kAll, out);
  Accumulate(kin, [out](VbiTerms::Group) -> VbiMatrices& { return *out; }, nullptr);
}

void VbiModel::AssembleTerms(const VehicleKinematics& kin, VbiTerms* out) const {
  // Assembled dense (the same code path as Assemble) into matrices that are zero between calls
  // (this thread's), then kept as nonzeros: the terms touch only the car body and the modes
  // under the axles (and the bridge's diagonal), and only those entries are read out and zeroed
  // again, so a step costs what the spans under the axles hold, not the square of all modes.
  const int n = num_dofs();
  thread_local std::array<VbiMatrices, VbiTerms::kNumGroups> dense;
  thread_local int dense_dofs = -1;
  if (dense_dofs != n) {
    for (int g = 0; g < VbiTerms::kNumGroups; ++g) ZeroMatrices(n, kGroupMembers[g], &dense[g]);
    dense_dofs = n;
  }
  std::vector<int> touched;
  Accumulate(kin, [](VbiTerms::Group g) -> VbiMatrices& { return dense[g]; }, &touched);
  std::vector<char> is_touched(n, 0);
  for (const int i : touched) is_touched[i] = 1;
  for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
    VbiMatrices& from = dense[g];
    VbiTerms::Part& to = out->group[g];
    to.M = TakeNonzeros(touched, is_touched, &from.M);
    to.C = TakeNonzeros(touched, is_touched, &from.C);
    to.K = TakeNonzeros(touched, is_touched, &from.K);
    to.f = from.f;
    from.f.setZero();
    for (auto [loads, kept] : {std::pair{&from.F, &to.F}, {&from.F_slope, &to.F_slope},
                               {&from.F_curvature, &to.F_curvature}}) {
      *kept = *loads;
      loads->setZero();
    }
  }
}

// One code path for the summed and the split forms.
template <class Target>
void VbiModel::Accumulate(const VehicleKinematics& kin, const Target& target,
                          std::vector<int>* touched) const {
  const double chi = fidelity_ == Fidelity::kFull ? 1.0 : 0.0;
  const double v = kin.speed_mps;
  const double a = kin.accel_mps2;
  VbiMatrices& body_mass = target(VbiTerms::kBodyMass);
  VbiMatrices& wheels = target(VbiTerms::kWheels);
  VbiMatrices& springs = target(VbiTerms::kSprings);
  VbiMatrices& dampers = target(VbiTerms::kDampers);
  body_mass.M(0, 0) += vehicle_.body_mass_kg;
  target(VbiTerms::kBodyInertia).M(1, 1) += vehicle_.body_pitch_inertia_kgm2;
  if (basis_) {
    const auto& omega = basis_->omega_radps();
    const auto& mass = basis_->modal_mass_kg();
    const double zeta = basis_->damping_ratio();
    for (int i = 0; i < num_modes_; ++i) {
      target(VbiTerms::kBridgeMass).M(2 + i, 2 + i) += mass(i);
      target(VbiTerms::kBridgeDamping).C(2 + i, 2 + i) += 2.0 * zeta * omega(i) * mass(i);
      target(VbiTerms::kBridgeStiffness).K(2 + i, 2 + i) += omega(i) * omega(i) * mass(i);
    }
  }

  const double g_body = vehicle_.body_mass_kg * kGravity_mps2 / vehicle_.axle_spacing_m();
  const Axle axles[2] = {{kin.x_front_m, vehicle_.front_axle_to_cg_m, vehicle_.spring_front_Npm,
                          vehicle_.damper_front_Nspm, vehicle_.wheel_mass_front_kg,
                          g_body * vehicle_.rear_axle_to_cg_m},
                         {kin.x_front_m - vehicle_.axle_spacing_m(), -vehicle_.rear_axle_to_cg_m,
                          vehicle_.spring_rear_Npm, vehicle_.damper_rear_Nspm,
                          vehicle_.wheel_mass_rear_kg, g_body * vehicle_.front_axle_to_cg_m}};

  // Each axle's terms on its support: the car body and the modes whose shapes (or their slope
  // or curvature) are nonzero under it, all others adding exact zeros.
  std::vector<int> support;
  Eigen::VectorXd e_minus_g, g, dg, d2g;  // on the support
  ModeShapesAt shapes;
  if (touched != nullptr) *touched = {0, 1};
  for (int j = 0; j < 2; ++j) {
    const Axle& axle = axles[j];
    support = {0, 1};
    if (basis_) {
      basis_->Evaluate(axle.x_m, &shapes);
      for (int i = 0; i < num_modes_; ++i)
        if (shapes.phi(i) != 0.0 || shapes.dphi(i) != 0.0 || shapes.d2phi(i) != 0.0)
          support.push_back(2 + i);
    }
    const Eigen::Index s = static_cast<Eigen::Index>(support.size());
    g.setZero(s);
    dg.setZero(s);
    d2g.setZero(s);
    for (Eigen::Index k = 2; k < s; ++k) {
      g(k) = shapes.phi(support[k] - 2);
      dg(k) = shapes.dphi(support[k] - 2);
      d2g(k) = shapes.d2phi(support[k] - 2);
    }
    e_minus_g = -g;
    e_minus_g(0) += 1.0;
    e_minus_g(1) += axle.lever_m;
    if (touched != nullptr) touched->insert(touched->end(), support.begin() + 2, support.end());

    // Suspension: s_j = c (e q' - y_w') + k (e q - y_w); it acts on the car body (+e) and on
    // the bridge under the wheel (-G).
    const auto& on = support;
    dampers.C(on, on).noalias() += axle.damper_Nspm * e_minus_g * e_minus_g.transpose();
    springs.K(on, on).noalias() += axle.spring_Npm * e_minus_g * e_minus_g.transpose();
    springs.F.col(j)(on) += axle.spring_Npm * e_minus_g;
    // Wheel inertia and static load on the bridge: G (w - m_w y_w''), w = body share + wheel.
    wheels.M(on, on).noalias() += axle.wheel_mass_kg * g * g.transpose();
    wheels.f(on) += axle.wheel_mass_kg * kGravity_mps2 * g;
    body_mass.f(on) += axle.body_share_N * g;
    if (chi != 0.0) {
      wheels.C(on, on).noalias() += 2.0 * axle.wheel_mass_kg * v * g * dg.transpose();
      wheels.K(on, on).noalias() += axle.wheel_mass_kg * g * (v * v * d2g + a * dg).transpose();
      dampers.K(on, on).noalias() -= axle.damper_Nspm * v * e_minus_g * dg.transpose();
      dampers.F_slope.col(j)(on) += axle.damper_Nspm * v * e_minus_g;
      wheels.F_slope.col(j)(on) -= axle.wheel_mass_kg * a * g;
      wheels.F_curvature.col(j)(on) -= axle.wheel_mass_kg * v * v * g;
    }
  }
  if (touched != nullptr) {
    std::sort(touched->begin(), touched->end());
    touched->erase(std::unique(touched->begin(), touched->end()), touched->end());
  }
}

void VbiTerms::Combine(const Multipliers& multipliers, VbiMatrices* out) const {
  ZeroMatrices(static_cast<int>(group[kBodyMass].M.rows()), kAll, out);
  for (int i = 0; i < kNumGroups; ++i) {
    const double m = multipliers(i);
    AddScaled(m, group[i].M, &out->M);
    AddScaled(m, group[i].C, &out->C);
    AddScaled(m, group[i].K, &out->K);
    AddScaled(m, group[i].f, &out->f);
    AddScaled(m, group[i].F, &out->F);
    AddScaled(m, group[i].F_slope, &out->F_slope);
    AddScaled(m, group[i].F_curvature, &out->F_curvature);
  }
}

VbiModel::WheelMotion VbiModel::Wheels(const VehicleKinematics& kin, const Eigen::VectorXd& q,
                                       const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                       const Eigen::Vector2d& R, const Eigen::Vector2d& dR,
                                       const Eigen::Vector2d& d2R) const {
  CHECK_EQ(q.size(), num_dofs());
  const double v = kin.speed_mps;
  const double a = kin.accel_mps2;
  const double x[2] = {kin.x_front_m, kin.x_front_m - vehicle_.axle_spacing_m()};
  WheelMotion w;
  ModeShapesAt shapes;
  for (int j = 0; j < 2; ++j) {
    double u = 0.0, ud = 0.0, udd = 0.0;
    if (basis_) {
      basis_->Evaluate(x[j], &shapes);
      const auto qb = q.tail(num_modes_);
      const auto qbd = qd.tail(num_modes_);
      const auto qbdd = qdd.tail(num_modes_);
      u = shapes.phi.dot(qb);
      ud = shapes.phi.dot(qbd) + v * shapes.dphi.dot(qb);
      udd = shapes.phi.dot(qbdd) + 2.0 * v * shapes.dphi.dot(qbd) +
            (v * v * shapes.d2phi + a * shapes.dphi).dot(qb);
    }
    w.y_m(j) = u + R(j);
    w.yd_mps(j) = ud + v * dR(j);
    w.ydd_mps2(j) = udd + v * v * d2R(j) + a * dR(j);
  }
  return w;
}

}  // namespace railvbi
