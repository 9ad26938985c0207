#include "railvbi/calibrate/crossing_problem.h"

#include <glog/logging.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "railvbi/calibrate/dynamics_residual.h"
#include "railvbi/calibrate/measurement_residual.h"
#include "railvbi/calibrate/prior_residuals.h"
#include "railvbi/core/input_error.h"
#include "railvbi/core/interpolation.h"

namespace railvbi {

bool SmootherOptions::IsValid(std::string* why) const {
  std::ostringstream problems;
  const auto positive = [&problems](const char* name, double value) {
    if (!(value > 0.0))
      problems << "calibration." << name << " must be > 0, found " << value << "\n";
  };
  positive("grid_spacing_m", grid_spacing_m);
  positive("dynamics_sigma", dynamics_sigma);
  positive("roughness_sigma_m", roughness_sigma_m);
  positive("gauge_sigma_m", gauge_sigma_m);
  positive("initial_bridge_sigma_m", initial_bridge_sigma_m);
  if (num_threads < 0)
    problems << "calibration.threads must be >= 0 (0: the hardware's), found " << num_threads
             << "\n";
  for (int p = 0; p < kNumModelParameters; ++p) {
    if (!(prior_sigma(p) > 0.0)) {
      problems << "calibration.prior_sigma." << ModelParameterName(static_cast<ModelParameter>(p))
               << " must be > 0, found " << prior_sigma(p) << "\n";
    }
  }
  if (!(huber_scale >= 0.0))
    problems << "calibration.huber_scale must be >= 0 (0: no robust loss), found " << huber_scale
             << "\n";
  if (substeps < 1) problems << "calibration.substeps must be >= 1, found " << substeps << "\n";
  for (size_t i = 0; i < calibrated.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (calibrated[i] == calibrated[j]) {
        problems << "calibration.parameters: '" << ModelParameterName(calibrated[i])
                 << "' is listed twice\n";
      }
    }
  }
  for (ModelParameter p : per_crossing) {
    if (!IsVehicleParameter(p)) {
      problems << "calibration.per_crossing: '" << ModelParameterName(p)
               << "' is not a vehicle parameter\n";
    } else if (std::find(calibrated.begin(), calibrated.end(), p) == calibrated.end()) {
      problems << "calibration.per_crossing: '" << ModelParameterName(p)
               << "' is not among the calibrated parameters\n";
    }
  }
  if (max_iterations < 1)
    problems << "calibration.max_iterations must be >= 1, found " << max_iterations << "\n";
  const std::string text = problems.str();
  if (why != nullptr) *why = text;
  return text.empty();
}

ProfileGrid SmootherGrid(const VbiModel& nominal, const std::vector<CrossingInput>& crossings,
                         const SmootherOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (crossings.empty()) throw InputError("smoother: no crossing to smooth");
  const double spacing_m = options.grid_spacing_m;
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -x_min;
  for (const CrossingInput& c : crossings) {
    x_min = std::min(x_min, c.crossing->x_front_m.minCoeff() - nominal.vehicle().axle_spacing_m());
    x_max = std::max(x_max, c.crossing->x_front_m.maxCoeff());
  }
  return ProfileGrid(x_min, x_max, spacing_m);
}

Eigen::VectorXd StartCoefficients(const ProfileGrid& grid,
                                  const std::vector<CrossingInput>& crossings) {
  const int knots = grid.num_knots();
  Eigen::VectorXd knot_x(knots), sum = Eigen::VectorXd::Zero(knots), count = sum;
  for (int i = 0; i < knots; ++i) knot_x(i) = grid.knot_x(i);
  for (const CrossingInput& c : crossings) {
    const Eigen::VectorXd& x = c.start.profile_x_m;
    const Eigen::VectorXd R =
        InterpolateLinear(x, c.start.profile_R_m, knot_x, OutsideRange::kHoldEnds);
    for (int i = 0; i < knots; ++i) {
      if (knot_x(i) >= x(0) && knot_x(i) <= x(x.size() - 1)) sum(i) += R(i), count(i) += 1.0;
    }
  }
  Eigen::VectorXd coefficients =
      InterpolateLinear(crossings.front().start.profile_x_m, crossings.front().start.profile_R_m,
                        knot_x, OutsideRange::kHoldEnds);
  for (int i = 0; i < knots; ++i) {
    if (count(i) > 0.0) coefficients(i) = sum(i) / count(i);
  }
  return coefficients;
}

std::pair<double, double> GaugeTargets(const Eigen::VectorXd& c) {
  const Eigen::Index knots = c.size();
  const double mid = 0.5 * static_cast<double>(knots - 1);
  double slope = 0.0, s2 = 0.0;
  for (Eigen::Index i = 0; i < knots; ++i) {
    slope += (static_cast<double>(i) - mid) * c(i);
    s2 += (static_cast<double>(i) - mid) * (static_cast<double>(i) - mid);
  }
  return {c.mean(), slope / s2};
}

CrossingProblem::CrossingProblem(const VbiModel& nominal,
                                 const std::vector<CrossingInput>& crossings,
                                 const SmootherOptions& options)
    : options_(options),
      grid_(SmootherGrid(nominal, crossings, options)),
      layout_(static_cast<int>(crossings.size()), options.per_crossing),
      theta_(Eigen::VectorXd::Zero(layout_.size())) {
  if (options.substeps != 1) {
    throw InputError("calibration.substeps: expected 1 for the weak formulation, found " +
                     std::to_string(options.substeps));
  }
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(problem_options);

  const int knots = grid_.num_knots();
  coefficients_ = StartCoefficients(grid_, crossings);

  dynamics_.reserve(crossings.size());
  q_.resize(crossings.size());

  for (size_t c = 0; c < crossings.size(); ++c) {
    dynamics_.push_back(std::make_unique<CrossingDynamics>(nominal, *crossings[c].crossing));
    AddCrossing(static_cast<int>(c), crossings[c]);
  }

  for (int i = 1; i + 1 < knots; ++i) {
    problem_->AddResidualBlock(RoughnessResidual::Create(options.roughness_sigma_m), nullptr,
                               &coefficients_(i - 1), &coefficients_(i), &coefficients_(i + 1));
  }
  // The gauge: the profile's mean and slope over the grid stay those of the initial guess.
  const auto [mean0, slope0] = GaugeTargets(coefficients_);
  std::vector<double*> all_knots;
  for (int i = 0; i < knots; ++i) all_knots.push_back(&coefficients_(i));
  problem_->AddResidualBlock(GaugeResidual::Create(knots, mean0, slope0, options.gauge_sigma_m),
                             nullptr, all_knots);

  const std::vector<CalibratedParameter> free = FreeParameters();
  if (free.empty()) {
    problem_->SetParameterBlockConstant(theta_.data());
  } else {
    Eigen::VectorXd sigma(layout_.size());
    for (int i = 0; i < layout_.size(); ++i)
      sigma(i) = options.prior_sigma(i % kNumModelParameters);
    problem_->AddResidualBlock(
        ParameterPriorResidual::Create(Eigen::VectorXd::Zero(layout_.size()), sigma), nullptr,
        theta_.data());
    std::vector<bool> is_free(layout_.size(), false);
    for (const CalibratedParameter& f : free) is_free[layout_.Index(f)] = true;
    std::vector<int> fixed;
    for (int i = 0; i < layout_.size(); ++i) {
      if (!is_free[i]) fixed.push_back(i);
    }
    if (!fixed.empty()) {
      problem_->SetManifold(theta_.data(), new ceres::SubsetManifold(layout_.size(), fixed));
    }
  }
}

void CrossingProblem::set_theta(const Eigen::VectorXd& theta) {
  CHECK_EQ(theta.size(), theta_.size()) << "set_theta: another layout";
  theta_ = theta;  // in place: the same size
}

void CrossingProblem::AddCrossing(int c, const CrossingInput& input) {
  const CrossingDynamics& dynamics = *dynamics_[c];
  const Crossing& crossing = *input.crossing;
  const int N = dynamics.num_samples(), n = dynamics.num_dofs();
  CHECK_EQ(input.start.q.rows(), N);
  CHECK_EQ(input.start.q.cols(), n);
  Eigen::MatrixXd& q = q_[c];
  q = input.start.q.transpose();
  const Eigen::Vector2d measurement_info =
      input.measurement_covariance.diagonal().cwiseSqrt().cwiseInverse();
  for (int k = 1; k + 1 < N; ++k) {
    // Whitening of the force balance: dynamics_sigma times each row's mass.
    VbiMatrices nominal_k;
    dynamics.terms(k).Combine(VbiTerms::Multipliers::Ones(), &nominal_k);
    const Eigen::VectorXd info = (options_.dynamics_sigma * nominal_k.M.diagonal()).cwiseInverse();
    auto* residual = new DynamicsResidual(dynamics, k, grid_, info, layout_, c);
    std::vector<double*> blocks = {q.col(k - 1).data(), q.col(k).data(), q.col(k + 1).data(),
                                   theta_.data()};
    for (int knot : residual->knots()) blocks.push_back(&coefficients_(knot));
    problem_->AddResidualBlock(residual, nullptr, blocks);

    if (!crossing.observed(k)) continue;  // a lost sample: no measurement
    ceres::LossFunction* loss =
        options_.huber_scale > 0.0 ? new ceres::HuberLoss(options_.huber_scale) : nullptr;
    problem_->AddResidualBlock(
        MeasurementResidual::Create(
            Eigen::Vector2d(crossing.yc_dd_mps2(k), crossing.theta_dd_radps2(k)), dynamics.dt_s(),
            measurement_info, n),
        loss, {q.col(k - 1).data(), q.col(k).data(), q.col(k + 1).data()});
  }
  if (n > 2) {
    for (int k = 0; k < 2; ++k) {
      problem_->AddResidualBlock(
          InitialBridgeStateResidual::Create(q.col(k), options_.initial_bridge_sigma_m), nullptr,
          q.col(k).data());
    }
  }
}

ceres::Solver::Summary CrossingProblem::Solve(bool verbose) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  options.max_num_iterations = options_.max_iterations;
  // Linear in states and profile, bilinear with the parameters: Gauss-Newton steps. The
  // Levenberg-Marquardt damping is diag(J^T J) / radius, and the well-determined directions
  // outweigh the long profile waves by about 1e16 in J^T J: at a radius of 1e12 the damping
  // truncated the weak directions and the linear smoother took 5-8 iterations; at 1e20 it
  // takes one (and a second that confirms it).
  options.initial_trust_region_radius = 1e20;
  options.max_trust_region_radius = 1e32;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-10;
  options.minimizer_progress_to_stdout = false;
  options.logging_type = verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem_.get(), &summary);
  return summary;
}

std::vector<LinearCombination> CrossingProblem::KnotValues() const {
  const int n = grid_.num_knots();
  std::vector<LinearCombination> values(n);
  for (int i = 0; i < n; ++i) {
    // (c_{i-1} + 4 c_i + c_{i+1}) / 6, mirrored at the ends as Values() does.
    const int l = i > 0 ? i - 1 : i + 1, r = i + 1 < n ? i + 1 : i - 1;
    values[i] = {{&coefficients_(l), 1.0 / 6.0},
                 {&coefficients_(i), 4.0 / 6.0},
                 {&coefficients_(r), 1.0 / 6.0}};
  }
  return values;
}

VariableProjectionOptions CrossingProblem::InnerSolveOptions(bool with_variances) const {
  VariableProjectionOptions options;
  options.num_threads = options_.num_threads;
  options.max_iterations = options_.max_iterations;
  if (with_variances) options.variance_of = KnotValues();
  return options;
}

void CrossingProblem::PrepareCalibration() {
  CHECK(calibrating());
  const VariableProjectionOptions options = InnerSolveOptions(options_.profile_std);
  calibrator_ = std::make_unique<VariableProjection>(problem_.get(), theta_.data(), options);
}

VariableProjectionSummary CrossingProblem::Smooth(bool verbose) {
  CHECK(!calibrating());
  VariableProjectionOptions options = InnerSolveOptions(options_.profile_std);
  // No parameter steps: the iterations are the robust loss's reweighting passes (one solve
  // without a robust loss).
  options.max_inner_iterations = options_.max_iterations;
  // The long profile waves against the dynamics' stiffness can put J_z^T J_z beyond double
  // precision (the default job's 8 modes per span): a ridge there, as Ceres' damping would.
  options.max_ridge = 1e-8;
  VariableProjectionSummary summary =
      SolveByVariableProjection(problem_.get(), theta_.data(), options, verbose);
  if (options_.profile_std) profile_variance_ = summary.variance;
  return summary;
}

VariableProjectionSummary CrossingProblem::Calibrate(bool verbose) {
  if (calibrator_ == nullptr) PrepareCalibration();
  VariableProjectionSummary summary = calibrator_->Solve(verbose);
  reduced_information_ = summary.reduced_information;
  if (options_.profile_std) profile_variance_ = summary.variance;
  return summary;
}

}  // namespace railvbi

namespace railvbi {

std::optional<Eigen::VectorXd> CrossingProblem::ProfileStdAtKnots() {
  if (!profile_variance_) {
    // After Ceres' Solve(): the same factorization with theta held, no parameter step (the
    // inner solve repeats Ceres' solution of the same linear problem).
    profile_variance_ =
        SolveByVariableProjection(problem_.get(), theta_.data(), InnerSolveOptions(true)).variance;
  }
  if (!profile_variance_->allFinite()) return std::nullopt;
  return profile_variance_->cwiseMax(0.0).cwiseSqrt();
}

std::optional<Eigen::MatrixXd> CrossingProblem::ParameterCovariance() const {
  // A calibration that could not start leaves no information (0 x 0).
  if (!reduced_information_ ||
      reduced_information_->rows() != static_cast<Eigen::Index>(FreeParameters().size())) {
    return std::nullopt;
  }
  const Eigen::MatrixXd& info = *reduced_information_;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(info);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
  return Eigen::MatrixXd(ldlt.solve(Eigen::MatrixXd::Identity(info.rows(), info.cols())));
}

}  // namespace railvbi
