#include "railvbi/model/vbi_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "railvbi/core/constants.h"
#include "railvbi/model/modal_basis_sine.h"
#include "railvbi/track/sinusoid_profile.h"

namespace railvbi {
namespace {

class VbiModelTest : public ::testing::Test {
 protected:
  VbiModelTest() : basis_(std::make_shared<ModalBasisSine>(bridge_, 3)) {
    // Unequal axles so that front and rear terms cannot be swapped unnoticed.
    vehicle_.front_axle_to_cg_m = 7.0;
    vehicle_.rear_axle_to_cg_m = 9.0;
    vehicle_.spring_rear_Npm = 1.5e6;
    vehicle_.damper_rear_Nspm = 5.0e4;
    vehicle_.wheel_mass_rear_kg = 2.0e3;
  }
  BridgeParams bridge_;
  VehicleParams vehicle_;
  std::shared_ptr<ModalBasisSine> basis_;
};

// The paper's Eq. 12-13: the vehicle on rigid track.
TEST_F(VbiModelTest, VehicleAloneMatchesThePapersVehicleMatrices) {
  const VbiModel model(vehicle_, nullptr, Fidelity::kPaper);
  VbiMatrices s;
  model.Assemble({-100.0, 50.0, 0.0}, &s);
  ASSERT_EQ(model.num_dofs(), 2);
  const double k1 = vehicle_.spring_front_Npm, k2 = vehicle_.spring_rear_Npm;
  const double c1 = vehicle_.damper_front_Nspm, c2 = vehicle_.damper_rear_Nspm;
  const double L1 = vehicle_.front_axle_to_cg_m, L2 = vehicle_.rear_axle_to_cg_m;
  Eigen::Matrix2d K, C, F;
  K << k1 + k2, k1 * L1 - k2 * L2, k1 * L1 - k2 * L2, k1 * L1 * L1 + k2 * L2 * L2;
  C << c1 + c2, c1 * L1 - c2 * L2, c1 * L1 - c2 * L2, c1 * L1 * L1 + c2 * L2 * L2;
  F << k1, k2, k1 * L1, -k2 * L2;  // p_v = [k1 Rf + k2 Rr, k1 L1 Rf - k2 L2 Rr]
  EXPECT_TRUE(s.K.isApprox(K, 1e-14));
  EXPECT_TRUE(s.C.isApprox(C, 1e-14));
  EXPECT_TRUE(s.F.isApprox(F, 1e-14));
  EXPECT_EQ(s.M.diagonal(),
            Eigen::Vector2d(vehicle_.body_mass_kg, vehicle_.body_pitch_inertia_kgm2));
  EXPECT_EQ(s.f.norm(), 0.0);
}

// The paper's scenarios II and III (Eqs. 15-16), written out from its block formulas.
TEST_F(VbiModelTest, AxleTermsMatchThePapersScenarioBlocks) {
  const VbiModel model(vehicle_, basis_, Fidelity::kPaper);
  const int m = 3;
  for (double x_front : {25.0, 40.0}) {  // II: both axles on span 1; III: one on each span
    VbiMatrices s;
    model.Assemble({x_front, 60.0, 0.0}, &s);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(8, 8), C = M, K = M;
    Eigen::VectorXd f = Eigen::VectorXd::Zero(8);
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(8, 2);
    M(0, 0) = vehicle_.body_mass_kg;
    M(1, 1) = vehicle_.body_pitch_inertia_kgm2;
    for (int i = 0; i < 2 * m; ++i) {
      const double w = basis_->omega_radps()(i), mn = basis_->modal_mass_kg()(i);
      M(2 + i, 2 + i) = mn;
      C(2 + i, 2 + i) = 2.0 * bridge_.damping_ratio * w * mn;
      K(2 + i, 2 + i) = w * w * mn;
    }
    const double xs[2] = {x_front, x_front - vehicle_.axle_spacing_m()};
    const double k[2] = {vehicle_.spring_front_Npm, vehicle_.spring_rear_Npm};
    const double c[2] = {vehicle_.damper_front_Nspm, vehicle_.damper_rear_Nspm};
    const double mw[2] = {vehicle_.wheel_mass_front_kg, vehicle_.wheel_mass_rear_kg};
    const double lever[2] = {vehicle_.front_axle_to_cg_m, -vehicle_.rear_axle_to_cg_m};
    const double w[2] = {vehicle_.static_load_front_N(), vehicle_.static_load_rear_N()};
    for (int j = 0; j < 2; ++j) {
      const int span = xs[j] < bridge_.span_length_m ? 0 : 1;
      Eigen::VectorXd N = Eigen::VectorXd::Zero(m);
      for (int n = 1; n <= m; ++n) {
        N(n - 1) =
            std::sin(n * kPi * (xs[j] - span * bridge_.span_length_m) / bridge_.span_length_m);
      }
      const int b = 2 + span * m;
      Eigen::Vector2d e(1.0, lever[j]);
      // Vehicle block, M*_bb = mw N^T N, C*_bb = c N^T N, K*_bb = k N^T N,
      // K_vb = K_bv^T = -k [N; lever N], likewise C, p_b = (w - k R) N^T, p_v = k e R.
      K.topLeftCorner(2, 2) += k[j] * e * e.transpose();
      C.topLeftCorner(2, 2) += c[j] * e * e.transpose();
      M.block(b, b, m, m) += mw[j] * N * N.transpose();
      C.block(b, b, m, m) += c[j] * N * N.transpose();
      K.block(b, b, m, m) += k[j] * N * N.transpose();
      K.block(0, b, 2, m) -= k[j] * e * N.transpose();
      K.block(b, 0, m, 2) -= k[j] * N * e.transpose();
      C.block(0, b, 2, m) -= c[j] * e * N.transpose();
      C.block(b, 0, m, 2) -= c[j] * N * e.transpose();
      f.segment(b, m) += w[j] * N;
      F.col(j).head(2) += k[j] * e;
      F.col(j).segment(b, m) -= k[j] * N;
    }
    EXPECT_TRUE(s.M.isApprox(M, 1e-12)) << "x_front " << x_front;
    EXPECT_TRUE(s.C.isApprox(C, 1e-12)) << "x_front " << x_front;
    EXPECT_TRUE(s.K.isApprox(K, 1e-12)) << "x_front " << x_front;
    EXPECT_TRUE(s.f.isApprox(f, 1e-12)) << "x_front " << x_front;
    EXPECT_TRUE(s.F.isApprox(F, 1e-12)) << "x_front " << x_front;
    EXPECT_EQ(s.F_slope.norm(), 0.0);
    EXPECT_EQ(s.F_curvature.norm(), 0.0);
  }
}

TEST_F(VbiModelTest, NoBridgeTermsWhenBothAxlesAreOffTheBridge) {
  const VbiModel model(vehicle_, basis_, Fidelity::kFull);
  VbiMatrices s;
  model.Assemble({100.0, 60.0, 1.0}, &s);  // rear axle at 84 m > 64 m
  EXPECT_EQ(s.f.norm(), 0.0);
  EXPECT_EQ(s.K.topRightCorner(2, 6).norm(), 0.0);
  EXPECT_EQ(s.F.bottomRows(6).norm(), 0.0);
}

// A smooth made-up trajectory q(t) of every coordinate, for the consistency test below.
Eigen::VectorXd Trajectory(double t, int n, int derivative) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) {
    const double amp = 1e-3 / (1 + i), w = 3.0 + 2.0 * i, phase = 0.3 * i;
    const double arg = w * t + phase;
    const double values[3] = {amp * std::sin(arg), amp * w * std::cos(arg),
                              -amp * w * w * std::sin(arg)};
    q(i) = values[derivative];
  }
  return q;
}

// Fidelity full from first principles: along any trajectory, M q'' + C q' + K q - p must equal
// the equations of MODEL.md 4 written with the wheel motion y_w(t) = u_b(x_j(t), t) + R(x_j(t))
// differentiated numerically in time. This checks every moving-contact term (the 2 v m_w G G'^T
// in C, the m_w G (v^2 G'' + a G')^T and -c v (e - G) G'^T in K, and the c v R',
// m_w (v^2 R'' + a R') loads) and Wheels() at once.
TEST_F(VbiModelTest, FullFidelityEquationsMatchFirstPrinciplesAlongATrajectory) {
  const VbiModel model(vehicle_, basis_, Fidelity::kFull);
  SinusoidProfileOptions sinusoid;
  sinusoid.amplitude_m = 3e-3;
  sinusoid.wavelength_m = 7.0;
  const SinusoidProfile profile(sinusoid);
  const int n = model.num_dofs();
  const double x0 = 20.0, v0 = 55.0, a = -3.0;  // decelerating, both axles on span 1 around t=0.1
  auto kinematics = [&](double t) {
    return VehicleKinematics{x0 + v0 * t + 0.5 * a * t * t, v0 + a * t, a};
  };
  auto wheel_y = [&](double t, int j) {
    const VehicleKinematics kin = kinematics(t);
    const double x = kin.x_front_m - j * vehicle_.axle_spacing_m();
    return basis_->Evaluate(x).phi.dot(Trajectory(t, n, 0).tail(6)) + profile.At(x).R_m;
  };
  for (double t : {0.0, 0.1, 0.2}) {
    const VehicleKinematics kin = kinematics(t);
    const Eigen::VectorXd q = Trajectory(t, n, 0), qd = Trajectory(t, n, 1),
                          qdd = Trajectory(t, n, 2);
    Eigen::Vector2d R, dR, d2R;
    for (int j = 0; j < 2; ++j) {
      const ProfileSample s = profile.At(kin.x_front_m - j * vehicle_.axle_spacing_m());
      R(j) = s.R_m, dR(j) = s.dR, d2R(j) = s.d2R_1pm;
    }
    VbiMatrices sys;
    model.Assemble(kin, &sys);
    const Eigen::VectorXd residual = sys.M * qdd + sys.C * qd + sys.K * q - sys.Load(R, dR, d2R);

    const VbiModel::WheelMotion wheels = model.Wheels(kin, q, qd, qdd, R, dR, d2R);
    // Central differences: truncation h^2 y'''/6 with y''' ~ v^3 R''' ~ 400 m/s^3 here, so
    // h = 1e-5 s for y' (error ~1e-8) and 1e-4 s for y'' (error ~1e-5 of ~7 m/s^2).
    const double h = 1e-4, h1 = 1e-5;
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(n);
    expected(0) = vehicle_.body_mass_kg * qdd(0);
    expected(1) = vehicle_.body_pitch_inertia_kgm2 * qdd(1);
    for (int i = 0; i < 6; ++i) {
      const double w = basis_->omega_radps()(i), mn = basis_->modal_mass_kg()(i);
      expected(2 + i) =
          mn * (qdd(2 + i) + 2.0 * bridge_.damping_ratio * w * qd(2 + i) + w * w * q(2 + i));
    }
    const double lever[2] = {vehicle_.front_axle_to_cg_m, -vehicle_.rear_axle_to_cg_m};
    const double k[2] = {vehicle_.spring_front_Npm, vehicle_.spring_rear_Npm};
    const double c[2] = {vehicle_.damper_front_Nspm, vehicle_.damper_rear_Nspm};
    const double mw[2] = {vehicle_.wheel_mass_front_kg, vehicle_.wheel_mass_rear_kg};
    const double w[2] = {vehicle_.static_load_front_N(), vehicle_.static_load_rear_N()};
    for (int j = 0; j < 2; ++j) {
      const double y = wheel_y(t, j);
      const double yd = (wheel_y(t + h1, j) - wheel_y(t - h1, j)) / (2 * h1);
      const double ydd = (wheel_y(t + h, j) - 2 * y + wheel_y(t - h, j)) / (h * h);
      EXPECT_NEAR(wheels.y_m(j), y, 1e-12);
      EXPECT_NEAR(wheels.yd_mps(j), yd, 1e-7);
      EXPECT_NEAR(wheels.ydd_mps2(j), ydd, 1e-4 * std::abs(ydd) + 1e-5);
      const double s = c[j] * (qd(0) + lever[j] * qd(1) - wheels.yd_mps(j)) +
                       k[j] * (q(0) + lever[j] * q(1) - wheels.y_m(j));
      expected(0) += s;
      expected(1) += lever[j] * s;
      const Eigen::VectorXd phi =
          basis_->Evaluate(kin.x_front_m - j * vehicle_.axle_spacing_m()).phi;
      expected.tail(6) -= phi * (w[j] - mw[j] * wheels.ydd_mps2(j) + s);
    }
    EXPECT_LT((residual - expected).norm(), 1e-9 * expected.norm()) << "t = " << t;
  }
}

TEST_F(VbiModelTest, PaperFidelityMatricesAreSymmetric) {
  const VbiModel model(vehicle_, basis_, Fidelity::kPaper);
  VbiMatrices s;
  model.Assemble({40.0, 60.0, 2.0}, &s);
  EXPECT_TRUE(s.M.isApprox(s.M.transpose()));
  EXPECT_TRUE(s.C.isApprox(s.C.transpose()));
  EXPECT_TRUE(s.K.isApprox(s.K.transpose()));
}

// The parameter groups re-weighted by the multipliers of scaled parameters give the assembly
// of the scaled model: every term is linear in its group's parameter.
TEST_F(VbiModelTest, TermGroupsScaleLikeTheirParameters) {
  const double fk = 0.8, fc = 1.3, fmc = 1.2, fJc = 0.9, fE = 0.85, fmb = 1.1, fzeta = 0.7;
  VehicleParams scaled = vehicle_;
  scaled.spring_front_Npm *= fk;
  scaled.spring_rear_Npm *= fk;
  scaled.damper_front_Nspm *= fc;
  scaled.damper_rear_Nspm *= fc;
  scaled.body_mass_kg *= fmc;
  scaled.body_pitch_inertia_kgm2 *= fJc;
  BridgeParams bridge = bridge_;
  bridge.youngs_modulus_Pa *= fE;
  bridge.mass_per_length_kgpm *= fmb;
  bridge.damping_ratio *= fzeta;
  const VbiModel nominal(vehicle_, basis_, Fidelity::kFull);
  const VbiModel expected_model(scaled, std::make_shared<ModalBasisSine>(bridge, 3),
                                Fidelity::kFull);
  for (double x_front : {10.0, 40.0, 70.0}) {
    const VehicleKinematics kin{x_front, 60.0, -2.0};
    VbiTerms terms;
    nominal.AssembleTerms(kin, &terms);
    VbiTerms::Multipliers m;
    m << fmc, fJc, 1.0, fk, fc, fmb, fE, fzeta * std::sqrt(fE * fmb);
    VbiMatrices combined, expected;
    terms.Combine(m, &combined);
    expected_model.Assemble(kin, &expected);
    EXPECT_TRUE(combined.M.isApprox(expected.M, 1e-12)) << x_front;
    EXPECT_TRUE(combined.C.isApprox(expected.C, 1e-12)) << x_front;
    EXPECT_TRUE(combined.K.isApprox(expected.K, 1e-12)) << x_front;
    EXPECT_TRUE(combined.f.isApprox(expected.f, 1e-12)) << x_front;
    EXPECT_TRUE(combined.F.isApprox(expected.F, 1e-12)) << x_front;
    EXPECT_TRUE(combined.F_slope.isApprox(expected.F_slope, 1e-12)) << x_front;
    EXPECT_TRUE(combined.F_curvature.isApprox(expected.F_curvature, 1e-12)) << x_front;
  }
}

// The terms kept as nonzeros on three spans, along a crossing (both axles off, entering,
// straddling a pier, exactly on the piers, leaving): summed, the whole assembly; each group's
// entries on the car body and the modes of the spans under the axles (or the diagonal) alone,
// and no stored zero; the step's terms the same after terms at other positions (the scratch
// the assembly reuses is left zero).
TEST_F(VbiModelTest, TermsHoldOnlyTheModesUnderTheAxles) {
  BridgeParams bridge = bridge_;
  bridge.spans = 3;
  constexpr int kModesPerSpan = 3;
  const VbiModel model(vehicle_, std::make_shared<ModalBasisSine>(bridge, kModesPerSpan),
                       Fidelity::kFull);
  const int n = model.num_dofs();
  const double L = bridge.span_length_m, spacing = vehicle_.axle_spacing_m();
  std::vector<double> positions = {-1.0, L, 2.0 * L, L + spacing, 3.0 * L + spacing + 1.0};
  for (double x = 0.3; x < 3.0 * L + spacing; x += 2.9) positions.push_back(x);
  const auto span_of = [&](double x) { return x > 0.0 && x < 3.0 * L ? int(x / L) : -1; };
  for (const double x : positions) {
    const VehicleKinematics kin{x, 60.0, -2.0};
    VbiTerms terms;
    model.AssembleTerms(kin, &terms);
    VbiMatrices combined, expected;
    terms.Combine(VbiTerms::Multipliers::Ones(), &combined);
    model.Assemble(kin, &expected);
    for (const auto& [a, b] : {std::pair{&combined.M, &expected.M}, {&combined.C, &expected.C},
                               {&combined.K, &expected.K}}) {
      EXPECT_LE((*a - *b).cwiseAbs().maxCoeff(), 1e-14 * b->cwiseAbs().maxCoeff()) << x;
    }
    EXPECT_TRUE(combined.f.isApprox(expected.f, 1e-14)) << x;
    EXPECT_TRUE(combined.F.isApprox(expected.F, 1e-14)) << x;
    std::vector<char> under(n, 0);
    under[0] = under[1] = 1;
    for (const double axle : {x, x - spacing}) {
      // A mode's slope is nonzero at its span's ends: a pier belongs to both spans.
      for (int span : {span_of(axle), span_of(axle - 1e-9), span_of(axle + 1e-9)})
        for (int m = 0; m < kModesPerSpan && span >= 0; ++m)
          under[2 + span * kModesPerSpan + m] = 1;
    }
    for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
      for (const Eigen::SparseMatrix<double>* part :
           {&terms.group[g].M, &terms.group[g].C, &terms.group[g].K}) {
        for (int j = 0; j < part->outerSize(); ++j) {
          for (Eigen::SparseMatrix<double>::InnerIterator it(*part, j); it; ++it) {
            EXPECT_NE(it.value(), 0.0) << "group " << g << " at " << x;
            EXPECT_TRUE(it.row() == it.col() || (under[it.row()] && under[it.col()]))
                << "group " << g << " entry (" << it.row() << ", " << it.col() << ") at " << x;
          }
        }
      }
    }
  }
  // Assembled again after all the others: the same terms as the first time.
  const VehicleKinematics kin{positions[5], 60.0, -2.0};
  VbiTerms first, again;
  model.AssembleTerms(kin, &first);
  for (const double x : positions) model.AssembleTerms({x, 50.0, 1.0}, &again);
  model.AssembleTerms(kin, &again);
  for (int g = 0; g < VbiTerms::kNumGroups; ++g) {
    for (const auto& [a, b] : {std::pair{&first.group[g].M, &again.group[g].M},
                               {&first.group[g].C, &again.group[g].C},
                               {&first.group[g].K, &again.group[g].K}}) {
      ASSERT_EQ(a->rows(), b->rows()) << "group " << g;
      ASSERT_EQ(a->nonZeros(), b->nonZeros()) << "group " << g;
      if (a->size() > 0) {
        EXPECT_EQ((*a - *b).squaredNorm(), 0.0) << "group " << g;
      }
    }
    EXPECT_EQ(first.group[g].f, again.group[g].f) << "group " << g;
    EXPECT_EQ(first.group[g].F, again.group[g].F) << "group " << g;
    EXPECT_EQ(first.group[g].F_slope, again.group[g].F_slope) << "group " << g;
    EXPECT_EQ(first.group[g].F_curvature, again.group[g].F_curvature) << "group " << g;
  }
}

}  // namespace
}  // namespace railvbi
