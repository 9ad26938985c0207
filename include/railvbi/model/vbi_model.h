#ifndef RAILVBI_MODEL_VBI_MODEL_H_
#define RAILVBI_MODEL_VBI_MODEL_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <vector>

#include "railvbi/model/fidelity.h"
#include "railvbi/model/modal_basis.h"
#include "railvbi/model/vehicle_params.h"

namespace railvbi {

// Where the vehicle is and how it moves at one instant.
struct VehicleKinematics {
  double x_front_m = 0.0;   // front axle position from the left abutment
  double speed_mps = 0.0;   // v
  double accel_mps2 = 0.0;  // a = dv/dt
};

// The coupled equations of motion at one instant (MODEL.md 4):
//   M q'' + C q' + K q = p,  p = f + F R + F_slope R' + F_curvature R'',
// with q = [yc, theta, bridge modal coordinates] and R = [R_f, R_r] (likewise R', R'') the
// irregularity under the front and rear axles. F_slope and F_curvature are zero at
// fidelity paper (the irregularity then acts through the springs only: p = f + F R).
struct VbiMatrices {
  Eigen::MatrixXd M, C, K;
  Eigen::VectorXd f;            // static axle loads on the bridge
  Eigen::MatrixXd F;            // n x 2, the spring route k (e - G)
  Eigen::MatrixXd F_slope;      // n x 2, multiplies R': c v (e - G) - m_w a G
  Eigen::MatrixXd F_curvature;  // n x 2, multiplies R'': -m_w v^2 G

  // The load p for irregularity samples [front, rear].
  Eigen::VectorXd Load(const Eigen::Vector2d& R, const Eigen::Vector2d& dR,
                       const Eigen::Vector2d& d2R) const {
    return f + F * R + F_slope * dR + F_curvature * d2R;
  }
};

// The same equations split by the physical parameter each term scales with, so that an
// estimator can re-weight them without re-assembling: every term of M, C, K and the loads is
// linear in exactly one of these groups' parameters (the bridge's modal damping
// 2 zeta omega M_n scales with zeta sqrt(E mb)). The sum with all multipliers 1 is VbiMatrices.
struct VbiTerms {
  enum Group {
    kBodyMass,         // mc: M(0,0) and the body's share of the static axle loads
    kBodyInertia,      // Jc
    kWheels,           // the wheels' masses: inertia, moving-contact terms, their weight
    kSprings,          // k1, k2 (the calibrator's k scales both)
    kDampers,          // c1, c2
    kBridgeMass,       // mb: the modal masses
    kBridgeStiffness,  // E: the modal stiffnesses
    kBridgeDamping,    // the modal damping
    kNumGroups
  };
  using Multipliers = Eigen::Matrix<double, kNumGroups, 1>;

  // One group's share of VbiMatrices. M, C, K hold only their nonzero entries: a group touches
  // the car body and the modes of the spans under the axles, or (the bridge's groups) only the
  // diagonal, so a crossing's terms at every sample (the calibrators keep them all) grow with
  // the modes rather than their square. The members a group never adds to (a spring has no
  // mass) are empty, read as zero.
  struct Part {
    Eigen::SparseMatrix<double> M, C, K;
    Eigen::VectorXd f;
    Eigen::MatrixXd F, F_slope, F_curvature;
  };
  std::array<Part, kNumGroups> group;

  // sum_g multipliers(g) * group[g].
  void Combine(const Multipliers& multipliers, VbiMatrices* out) const;
};

// Assembles the vehicle-bridge system by looping over the two axles: each adds its terms to the
// rows of the span it stands on, none when off the bridge (this one rule covers the paper's six
// scenarios and any number of spans). Without a modal basis the model is the vehicle alone on
// rigid track (the "no VBI" model): q = [yc, theta].
class VbiModel {
 public:
  // `bridge_basis` may be null (vehicle on rigid track).
  VbiModel(const VehicleParams& vehicle, std::shared_ptr<const ModalBasis> bridge_basis,
           Fidelity fidelity);

  int num_dofs() const { return 2 + num_modes_; }
  int num_modes() const { return num_modes_; }
  Fidelity fidelity() const { return fidelity_; }
  const VehicleParams& vehicle() const { return vehicle_; }
  const ModalBasis* bridge_basis() const { return basis_.get(); }

  // The same vehicle on the same bridge with only the given bridge modes (indices into this
  // model's modes, in that order): q = [yc, theta, those modes' coordinates].
  VbiModel OnModes(std::vector<int> modes) const;

  // M, C, K, f, F (and the derivative routes) at the given instant.
  void Assemble(const VehicleKinematics& kinematics, VbiMatrices* out) const;
  // The same, split into the parameter groups of VbiTerms.
  void AssembleTerms(const VehicleKinematics& kinematics, VbiTerms* out) const;

  // Wheel displacement y_wj = G_j q + R_j and its time derivatives, with the full contact
  // kinematics whatever the fidelity (what an axle-box sensor would see).
  struct WheelMotion {
    Eigen::Vector2d y_m, yd_mps, ydd_mps2;  // [front, rear]
  };
  WheelMotion Wheels(const VehicleKinematics& kinematics, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                     const Eigen::Vector2d& R, const Eigen::Vector2d& dR,
                     const Eigen::Vector2d& d2R) const;

 private:
  // Adds every term to target(its group); `touched` (if not null): the car body and the modes
  // the axles' terms touch, sorted (the bridge's own terms touch only the diagonal).
  template <class Target>
  void Accumulate(const VehicleKinematics& kinematics, const Target& target,
                  std::vector<int>* touched) const;

  VehicleParams vehicle_;
  std::shared_ptr<const ModalBasis> basis_;
  Fidelity fidelity_;
  int num_modes_;
};

}  // namespace railvbi

#endif  // RAILVBI_MODEL_VBI_MODEL_H_
