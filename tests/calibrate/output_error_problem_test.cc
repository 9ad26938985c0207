// The output-error calibrator: its projected gradient against finite differences of its cost,
// and a calibration on a crossing of the truth simulator (a finer model than the estimator's).

#include "railvbi/calibrate/output_error_problem.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <tuple>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include <ceres/ceres.h>

#include "railvbi/calibrate/linearization_callback.h"
#include "railvbi/calibrate/parameter_solver.h"
#include "railvbi/calibrate/projected_cost_function.h"
#include "railvbi/calibrate/refined_kinematics.h"
#include "railvbi/calibrate/smoother_grid.h"
#include "railvbi/core/interpolation.h"
#include "railvbi/io/config_yaml.h"
#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/compare_stage.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/filter_stage.h"
#include "railvbi/pipeline/simulation.h"
#include "railvbi/pipeline/smoother_stage.h"

namespace railvbi {
namespace {

// Example 2's two spans, two estimator modes per span (the truth four, at full fidelity and a ten
// times finer step), 500 Hz, 2% noise: a small problem.
Config SmallJob() {
  return ParseConfig(
      "bridge: {spans: 2, span_length_m: 32.0}\n"
      "run: {speed_kmh: 280, fidelity: full, start_state: rest, time_step_s: 2.0e-4, "
      "modes_per_span: 4}\n"
      "measurement: {rate_hz: 500, noise_level: 0.02, seed: 3}\n"
      "estimator: {modes_per_span: 2, fidelity: full}\n"
      "track: {profile: spectrum, spectrum: german_low, seed: 5}\n"
      "filter: {methods: [vbi]}\n",
      "small job");
}

// The small job with the estimator's k 0.85, mc 1.15, E 0.9.
Config WrongStartSmallJob() {
  Config config = SmallJob();
  config.estimator.parameter_factors.k = 0.85;
  config.estimator.parameter_factors.mc = 1.15;
  config.estimator.parameter_factors.E = 0.9;
  return config;
}

struct SmallProblem {
  explicit SmallProblem(const Config& c) : config(c), sim(SimulateFromConfig(config)) {
    P = Eigen::Vector2d(sim.noise[0].sigma * sim.noise[0].sigma,
                        sim.noise[1].sigma * sim.noise[1].sigma)
            .asDiagonal();
    std::vector<std::string> notes;
    const MethodEstimate filter = RunFilterMethods(config, sim.measured, P, &notes).front();
    crossings = {{"", sim.measured, P, filter, true}};
    inputs = CrossingInputs(config, crossings);  // points into `crossings`
    options = SmootherOptionsOf(config.calibration);
    options.calibrated = {kSpringK, kBodyMassMc, kModulusE};
  }
  Config config;
  SimulatedCrossing sim;
  Eigen::Matrix2d P;
  std::vector<SmoothingCrossing> crossings;
  std::vector<CrossingInput> inputs;
  SmootherOptions options;
};

// The projected gradient against central differences of the cost, with the recurrence on the
// samples and on two steps per sample interval (the sensitivity recursion's measured steps).
class ProjectedGradient : public ::testing::TestWithParam<int> {};

TEST_P(ProjectedGradient, MatchesFiniteDifferencesOfTheCost) {
  SmallProblem s(SmallJob());
  s.options.substeps = GetParam();
  OutputErrorProblem problem(MakeEstimatorModel(s.config, true), s.inputs, s.options);
  Eigen::VectorXd theta = problem.theta();
  theta(kSpringK) = 0.05;
  theta(kBodyMassMc) = -0.03;
  theta(kModulusE) = 0.04;
  ASSERT_TRUE(problem.CostAt(theta).has_value());
  const Eigen::VectorXd gradient = problem.ReducedGradient();
  const int indices[3] = {kSpringK, kBodyMassMc, kModulusE};
  for (int j = 0; j < 3; ++j) {
    const double h = 1e-5;
    Eigen::VectorXd plus = theta, minus = theta;
    plus(indices[j]) += h;
    minus(indices[j]) -= h;
    const double numeric = (*problem.CostAt(plus) - *problem.CostAt(minus)) / (2 * h);
    EXPECT_NEAR(gradient(j), numeric, 1e-4 * std::abs(numeric) + 1e-6) << "parameter " << j;
  }
  // A negative control: the gradient is not the prior's alone.
  EXPECT_GT(std::abs(gradient(0) - theta(kSpringK) / 0.0625), 10.0);
}

INSTANTIATE_TEST_SUITE_P(Substeps, ProjectedGradient, ::testing::Values(1, 2));

// Two crossings of the same track (other noise): each factorized on its own rows and the
// stacked triangles once more (GroupedQR). The projected gradient against central
// differences of the cost (the sensitivity's rows in that layout); and on one and on two
// crossings, the same cost and residuals on one thread as on two (two threads run two crossings
// side by side, and split one crossing's forward pass and QR between them).
TEST(OutputErrorProblem, TwoCrossingsGradientAndThreads) {
  Config second_config = SmallJob();
  second_config.measurement.seed = 4;
  const SmallProblem first(SmallJob()), second(second_config);
  const std::vector<SmoothingCrossing> crossings = {first.crossings[0], second.crossings[0]};
  const VbiModel model = MakeEstimatorModel(first.config, true);
  // The inputs point into their crossings.
  const std::vector<SmoothingCrossing> only_first = {crossings[0]};
  const auto problem_on = [&](int num_crossings, int threads) {
    SmootherOptions options = first.options;
    options.substeps = 2;
    options.num_threads = threads;
    return std::make_unique<OutputErrorProblem>(
        model, CrossingInputs(first.config, num_crossings == 1 ? only_first : crossings), options);
  };
  const auto theta_of = [](const OutputErrorProblem& problem) {
    Eigen::VectorXd theta = problem.theta();
    theta(problem.layout().Index(kSpringK, 0)) = 0.05;
    theta(problem.layout().Index(kBodyMassMc, 0)) = -0.03;
    theta(problem.layout().Index(kModulusE, 0)) = 0.04;
    return theta;
  };
  for (const int num_crossings : {1, 2}) {
    std::vector<double> costs;
    std::vector<std::vector<Eigen::MatrixX2d>> residuals;
    for (const int threads : {1, 2}) {
      const auto problem = problem_on(num_crossings, threads);
      const std::optional<double> cost = problem->CostAt(theta_of(*problem));
      ASSERT_TRUE(cost.has_value());
      costs.push_back(*cost);
      residuals.push_back(problem->WhitenedMeasurementResiduals());
    }
    EXPECT_NEAR(costs[1], costs[0], 1e-12 * costs[0]) << num_crossings << " crossings";
    for (int c = 0; c < num_crossings; ++c) {
      EXPECT_LE((residuals[1][c] - residuals[0][c]).cwiseAbs().maxCoeff(),
                1e-9 * residuals[0][c].cwiseAbs().maxCoeff())
          << num_crossings << " crossings, crossing " << c;
    }
  }
  const auto problem = problem_on(2, 2);
  ASSERT_EQ(problem->num_crossings(), 2);
  const Eigen::VectorXd theta = theta_of(*problem);
  ASSERT_TRUE(problem->CostAt(theta).has_value());
  const Eigen::VectorXd gradient = problem->ReducedGradient();
  const std::vector<CalibratedParameter> free = problem->FreeParameters();
  ASSERT_EQ(gradient.size(), static_cast<Eigen::Index>(free.size()));
  for (size_t j = 0; j < free.size(); ++j) {
    const double h = 1e-5;
    Eigen::VectorXd plus = theta, minus = theta;
    plus(problem->layout().Index(free[j])) += h;
    minus(problem->layout().Index(free[j])) -= h;
    const double numeric = (*problem->CostAt(plus) - *problem->CostAt(minus)) / (2 * h);
    EXPECT_NEAR(gradient(j), numeric, 1e-4 * std::abs(numeric) + 1e-6) << "parameter " << j;
  }
}

// The factorizations' cases: one crossing of the wrong-start small job on `spans` spans, or two
// (the second faster, with other noise, starting 12 m on, more than a stage, and ending further
// along, with knots of its own at the end); two steps per sample interval on 3 spans.
struct FactorizationCase {
  FactorizationCase(int spans, int num_crossings, std::optional<double> roughness_sigma_m)
      : first(std::make_unique<SmallProblem>(Job(spans, roughness_sigma_m, false))),
        second(std::make_unique<SmallProblem>(Job(spans, roughness_sigma_m, true))),
        model(MakeEstimatorModel(first->config, true)) {
    crossings = first->crossings;
    if (num_crossings == 2) crossings.push_back(second->crossings[0]);
    inputs = CrossingInputs(first->config, crossings);  // points into `crossings`
    options = first->options;
    options.substeps = spans == 2 ? 1 : 2;
  }
  static Config Job(int spans, std::optional<double> roughness_sigma_m, bool faster) {
    Config config = WrongStartSmallJob();
    config.bridge.spans = spans;
    if (roughness_sigma_m) config.calibration.roughness_sigma_m = *roughness_sigma_m;
    if (faster) {
      config.run.speed_kmh = 330.0;
      config.run.tail_s = 0.4;
      config.run.start_x_m += 12.0;
      config.measurement.seed = 4;
    }
    return config;
  }
  std::unique_ptr<SmallProblem> first, second;
  VbiModel model;
  std::vector<SmoothingCrossing> crossings;
  std::vector<CrossingInput> inputs;
  SmootherOptions options;
};

// theta with the shared k, mc, E off the estimator's by +5%, -3%, +4% (log-multipliers).
Eigen::VectorXd OffTheta(const OutputErrorProblem& problem) {
  Eigen::VectorXd theta = problem.theta();
  theta(problem.layout().Index(kSpringK, 0)) = 0.05;
  theta(problem.layout().Index(kBodyMassMc, 0)) = -0.03;
  theta(problem.layout().Index(kModulusE, 0)) = 0.04;
  return theta;
}

// The robust loss's weights on every sample, a few lost (0).
std::vector<Eigen::VectorXd> SpreadWeights(std::vector<Eigen::VectorXd> weights) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Eigen::VectorXd& w : weights)
    for (Eigen::Index k = 0; k < w.size(); ++k) w(k) = k % 97 == 5 ? 0.0 : 0.2 + 0.8 * unit(rng);
  return weights;
}

// The inner problem's cost evaluated independently of its assembly and factorization: each
// crossing's states simulated forward from the solution's start states by its own
// DynamicsResidual (r_k = 0 solved for q_{k+1} from its Jacobian), the car body's accelerations
// their second differences over dt^2 against the measurements, whitened and weighted; the
// roughness, gauge and start-state priors written out from their definitions. Half the sum of
// squares, with theta's prior.
class IndependentCost {
 public:
  IndependentCost(const VbiModel& model, const std::vector<CrossingInput>& inputs,
                  const SmootherOptions& options, const OutputErrorProblem& problem,
                  const std::vector<Eigen::VectorXd>& weights)
      : inputs_(inputs), options_(options), weights_(weights), grid_(problem.grid()),
        layout_(problem.layout()) {
    for (const CrossingInput& in : inputs) {
      dynamics_.push_back(std::make_unique<CrossingDynamics>(
          model, RefinedKinematics(*in.crossing, options.substeps)));
      const int n = dynamics_.back()->num_dofs();
      std::vector<std::unique_ptr<DynamicsResidual>> steps;
      for (int j = 1; j + 1 < dynamics_.back()->num_samples(); ++j)
        steps.push_back(std::make_unique<DynamicsResidual>(
            *dynamics_.back(), j, grid_, Eigen::VectorXd::Ones(n), layout_,
            static_cast<int>(residuals_.size())));
      residuals_.push_back(std::move(steps));
    }
    std::tie(gauge_mean_, gauge_slope_) = GaugeTargets(StartCoefficients(grid_, inputs));
  }

  // Per crossing the whitened, weighted measurement residuals (samples - 2) x 2 of the states
  // simulated from q0, q1 on the profile `c` at `theta`.
  std::vector<Eigen::MatrixX2d> MeasurementResiduals(
      const Eigen::VectorXd& theta, const Eigen::VectorXd& c,
      const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& starts) const {
    std::vector<Eigen::MatrixX2d> out;
    for (size_t x = 0; x < inputs_.size(); ++x) {
      const CrossingDynamics& dynamics = *dynamics_[x];
      const int n = dynamics.num_dofs(), m = options_.substeps;
      std::vector<Eigen::VectorXd> q = {starts[x].first, starts[x].second};
      Eigen::VectorXd r(n);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J_next(n, n);
      for (const auto& residual : residuals_[x]) {
        const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
        std::vector<const double*> blocks = {q[q.size() - 2].data(), q.back().data(),
                                             zero.data(), theta.data()};
        for (const int knot : residual->knots()) blocks.push_back(&c(knot));
        std::vector<double*> jacobians(blocks.size(), nullptr);
        jacobians[2] = J_next.data();
        EXPECT_TRUE(residual->Evaluate(blocks.data(), r.data(), jacobians.data()));
        q.push_back(-J_next.lu().solve(r));  // the residual is linear in q_{k+1}
      }
      const Crossing& crossing = *inputs_[x].crossing;
      const Eigen::Vector2d w = inputs_[x].measurement_covariance.diagonal().cwiseSqrt().cwiseInverse();
      const double dt = dynamics.dt_s();
      Eigen::MatrixX2d e(crossing.num_samples() - 2, 2);
      for (int k = 1; k + 1 < crossing.num_samples(); ++k) {
        const int j = k * m;
        const Eigen::VectorXd a = (q[j + 1] - 2.0 * q[j] + q[j - 1]) / (dt * dt);
        const double weight = std::sqrt(weights_[x](k - 1));
        e(k - 1, 0) = weight * w(0) * (a(0) - crossing.yc_dd_mps2(k));
        e(k - 1, 1) = weight * w(1) * (a(1) - crossing.theta_dd_radps2(k));
      }
      out.push_back(e);
    }
    return out;
  }

  double Cost(const Eigen::VectorXd& theta, const Eigen::VectorXd& c,
              const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& starts) const {
    double sum = 0.0;
    for (const Eigen::MatrixX2d& e : MeasurementResiduals(theta, c, starts)) sum += e.squaredNorm();
    const Eigen::Index K = c.size();
    for (Eigen::Index i = 1; i + 1 < K; ++i)
      sum += std::pow((c(i - 1) - 2.0 * c(i) + c(i + 1)) / options_.roughness_sigma_m, 2);
    const auto [mean, slope] = GaugeTargets(c);
    sum += std::pow((mean - gauge_mean_) / options_.gauge_sigma_m, 2) +
           std::pow(static_cast<double>(K) * (slope - gauge_slope_) / options_.gauge_sigma_m, 2);
    for (size_t x = 0; x < inputs_.size(); ++x) {
      const Eigen::MatrixXd& filter_q = inputs_[x].start.q;
      const Eigen::VectorXd q0 = filter_q.row(0).transpose();
      const Eigen::VectorXd q1 = q0 + (filter_q.row(1).transpose() - q0) / options_.substeps;
      const Eigen::Index bridge = q0.size() - 2;  // the car body's two states have no prior
      sum += ((starts[x].first - q0).tail(bridge).squaredNorm() +
              (starts[x].second - q1).tail(bridge).squaredNorm()) /
             std::pow(options_.initial_bridge_sigma_m, 2);
    }
    for (const CalibratedParameter& p : layout_.Free(options_.calibrated))
      sum += std::pow(theta(layout_.Index(p)) / options_.prior_sigma(p.parameter), 2);
    return 0.5 * sum;
  }

 private:
  const std::vector<CrossingInput>& inputs_;
  SmootherOptions options_;
  std::vector<Eigen::VectorXd> weights_;
  const ProfileGrid& grid_;
  const ThetaLayout& layout_;
  std::vector<std::unique_ptr<CrossingDynamics>> dynamics_;
  std::vector<std::vector<std::unique_ptr<DynamicsResidual>>> residuals_;
  double gauge_mean_ = 0.0, gauge_slope_ = 0.0;
};

// Each factorization's solution against IndependentCost: its residuals and cost those of the
// states simulated from its start states, and its (profile, start states) the minimum of that
// cost: along random directions in them the cost's slope is nil against its curvature. One
// crossing (2 spans on the samples; 3 spans, spans entered and left mid-crossing, two steps per
// sample, the robust loss's weights with lost samples), two crossings (each crossing's sweep and
// the joint one).
TEST(OutputErrorProblem, TheSolutionMinimizesTheIndependentlyEvaluatedCost) {
  for (const auto& [spans, num_crossings] : {std::pair{2, 1}, {3, 1}, {2, 2}, {3, 2}}) {
    const FactorizationCase f(spans, num_crossings, std::nullopt);
    const std::vector<CrossingInput>& inputs = f.inputs;
    const SmootherOptions& options = f.options;
    const VbiModel& model = f.model;
    std::vector<OutputErrorProblem::InnerFactorization> factorizations = {
        OutputErrorProblem::InnerFactorization::kSweep};
    if (num_crossings == 2)
      factorizations.push_back(OutputErrorProblem::InnerFactorization::kJointSweep);
    for (const auto factorization : factorizations) {
      OutputErrorProblem problem(model, inputs, options);
      problem.set_factorization(factorization);
      std::vector<Eigen::VectorXd> weights = problem.measurement_weights();
      if (spans == 3) {
        weights = SpreadWeights(weights);
        problem.set_measurement_weights(weights);
      }
      const std::string what = std::to_string(spans) + " spans, " +
                               std::to_string(num_crossings) + " crossings" +
                               (factorization == OutputErrorProblem::InnerFactorization::kSweep
                                    ? ", each crossing's sweep"
                                    : ", joint sweep");
      const Eigen::VectorXd theta = OffTheta(problem);
      const std::optional<double> cost = problem.CostAt(theta);
      ASSERT_TRUE(cost) << what;
      const IndependentCost independent(model, inputs, options, problem, weights);
      const Eigen::VectorXd c = problem.ProfileCoefficients();
      std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> starts;
      for (int x = 0; x < num_crossings; ++x) starts.push_back(problem.StartStates(x));
      const std::vector<Eigen::MatrixX2d> expected =
          independent.MeasurementResiduals(theta, c, starts);
      for (int x = 0; x < num_crossings; ++x) {
        const Eigen::MatrixX2d e = problem.WhitenedMeasurementResiduals()[x];
        EXPECT_LE((e - expected[x]).cwiseAbs().maxCoeff(), 1e-6 * expected[x].cwiseAbs().maxCoeff())
            << what << ", crossing " << x;
      }
      const double at = independent.Cost(theta, c, starts);
      EXPECT_NEAR(at, *cost, 1e-7 * *cost) << what;
      std::printf("%s: cost %.9g, independently %.9g\n", what.c_str(), *cost, at);
      // The minimum: the slope along a direction (central differences, exact for a quadratic but
      // for the rounding) against the rise one std of the profile along it brings.
      std::mt19937 rng(17);
      std::normal_distribution<double> normal(0.0, 1.0);
      for (int trial = 0; trial < 3; ++trial) {
        Eigen::VectorXd dc(c.size());
        for (Eigen::Index i = 0; i < dc.size(); ++i) dc(i) = normal(rng);
        std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> ds = starts;
        for (auto& [q0, q1] : ds) {
          for (Eigen::Index i = 0; i < q0.size(); ++i) q0(i) = normal(rng), q1(i) = normal(rng);
        }
        const auto along = [&](double h) {
          std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> moved = starts;
          for (size_t x = 0; x < moved.size(); ++x) {
            moved[x].first += h * ds[x].first;
            moved[x].second += h * ds[x].second;
          }
          return independent.Cost(theta, c + h * dc, moved);
        };
        // A step that raises the cost by about one: h^2 = 2 / curvature.
        const double probe = 1e-9, rise = along(probe) + along(-probe) - 2.0 * at;
        const double h = std::sqrt(2.0 * probe * probe / std::max(rise, 1e-300));
        const double slope = (along(h) - along(-h)) / 2.0;  // per h
        const double curvature = along(h) + along(-h) - 2.0 * at;
        EXPECT_GT(curvature, 0.5) << what;
        EXPECT_LT(std::abs(slope), 1e-3 * curvature) << what << ", direction " << trial;
      }
    }
  }
}

// Two crossings (the second faster, with other noise, starting further along and ending further
// along) factorized both ways: each crossing's sweep, their triangles stacked, and the joint sweep
// over both: the same problem, so the same cost, profile and its stds (also under the spectrum
// prior), residuals and their null draws, gradient and covariance of the parameters, and the
// same calibration; on 2 spans with the recurrence on the samples and on 3 (spans entered and
// left mid-crossing, modes that enter through their free vibration) with two steps per sample
// interval and the robust loss's weights (a few samples lost). (Each one's residuals and cost
// against an independent evaluation, and its solution that cost's minimum:
// TheSolutionMinimizesTheIndependentlyEvaluatedCost.) The bars are the two paths' rounding of
// forming the rows (second differences of states over dt^2, about eps / (omega dt)^2, each from
// its own stages' starts).
TEST(OutputErrorProblem, TheTwoSweepsOfSeveralCrossingsAgree) {
  for (const int spans : {2, 3}) {
    // The tolerances below were measured with the tighter profile prior (the looser default,
    // 5e-4, leaves the long waves less determined and the rounding there larger).
    const FactorizationCase f(spans, 2, 5e-5);
    const std::string which = std::to_string(spans) + " spans";
    OutputErrorProblem joint(f.model, f.inputs, f.options);
    // The constructor's choice for two crossings on a short bridge: the joint sweep (its
    // estimated work a fraction of the stacked triangles').
    ASSERT_EQ(joint.factorization(), OutputErrorProblem::InnerFactorization::kJointSweep) << which;
    OutputErrorProblem own(f.model, f.inputs, f.options);
    own.set_factorization(OutputErrorProblem::InnerFactorization::kSweep);
    if (spans == 3) {  // the robust loss's weights, lost samples among them
      own.set_measurement_weights(SpreadWeights(own.measurement_weights()));
      joint.set_measurement_weights(own.measurement_weights());
    }
    const Eigen::VectorXd theta = OffTheta(own);
    const std::optional<double> expected = own.CostAt(theta), cost = joint.CostAt(theta);
    ASSERT_TRUE(expected && cost) << which;
    EXPECT_NEAR(*cost, *expected, 1e-9 * *expected) << which;
    // The joint sweep's stages are cut at the same track positions: its frontier holds the knots
    // between the axles once, and each crossing's states (each crossing's own: 84 columns on 2
    // spans, the joint's 95; with the second crossing's stages not aligned, about every knot it
    // reads).
    EXPECT_LE(joint.LargestSweepFrontier(), own.LargestSweepFrontier() + 2 * f.model.num_dofs())
        << which;
    const auto near = [&](const auto& a, const auto& b, double tolerance, const char* quantity) {
      ASSERT_EQ(a.size(), b.size()) << quantity;
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tolerance * b.cwiseAbs().maxCoeff())
          << quantity << ", " << which;
    };
    near(joint.ProfileAtKnots(), own.ProfileAtKnots(), 5e-7, "profile");
    near(joint.ProfileStdAtKnots(), own.ProfileStdAtKnots(), 1e-9, "profile std");
    near(joint.ReducedGradient(), own.ReducedGradient(), 1e-8, "gradient");
    near(*joint.ParameterCovariance(), *own.ParameterCovariance(), 1e-9, "covariance");
    for (int c = 0; c < 2; ++c) {
      near(joint.WhitenedMeasurementResiduals()[c], own.WhitenedMeasurementResiduals()[c], 2e-8,
           "residuals");
      near(joint.NullResiduals(2)[1][c], own.NullResiduals(2)[1][c], 1e-8, "null residuals");
    }
    const auto spectrum = joint.ProfileUnderSpectrumPrior(SpectrumShape(), 0.0, 1e9),
               spectrum_expected = own.ProfileUnderSpectrumPrior(SpectrumShape(), 0.0, 1e9);
    ASSERT_TRUE(spectrum && spectrum_expected) << which;
    EXPECT_NEAR(spectrum->Av, spectrum_expected->Av, 1e-6 * spectrum_expected->Av) << which;
    near(spectrum->values_m, spectrum_expected->values_m, 3e-7, "spectrum profile");
    near(spectrum->std_m, spectrum_expected->std_m, 1e-7, "spectrum std");
    const ceres::Solver::Summary a = SolveParameters(&joint), b = SolveParameters(&own);
    // The steps' gain ratios can round apart near the minimum; the minimum is the same.
    EXPECT_NEAR(a.iterations.size(), b.iterations.size(), 1) << which;
    near(joint.theta(), own.theta(), 1e-8, "calibrated theta");
  }
}

// The sweep's edges, against the independent evaluation (IndependentCost). One crossing whose
// last span is entered in the last stage's second half (6 spans at 400 km/h and 100 Hz: 2
// stages, the last of 124 samples), the bridge vibrating at the start (its modes' free vibration
// up to where they enter then matters): the same cost, and its gradient that of the cost's
// central differences. And a second crossing passing more than two knots per sample (400 km/h
// at 100 Hz on 0.25 m knots): its measurements alone cannot outnumber them at a stage of its own
// sweep, so the joint sweep (every crossing's rows together) is used, with the same cost.
TEST(OutputErrorProblem, TheSweepsEdges) {
  Config late = WrongStartSmallJob();
  late.bridge.spans = 6;
  late.run.speed_kmh = 400.0;
  late.measurement.rate_hz = 100.0;
  const SmallProblem s(late);
  std::vector<CrossingInput> inputs = s.inputs;
  Eigen::MatrixXd& q = inputs[0].start.q;
  for (Eigen::Index j = 2; j < q.cols(); ++j) {
    q(0, j) = 2e-4 * std::sin(1.0 + j);
    q(1, j) = 2e-4 * std::sin(1.3 + j);
  }
  const VbiModel model = MakeEstimatorModel(s.config, true);
  OutputErrorProblem sweep(model, inputs, s.options);
  ASSERT_EQ(sweep.factorization(), OutputErrorProblem::InnerFactorization::kSweep);
  const auto independent_cost = [](const OutputErrorProblem& problem, const VbiModel& m,
                                   const std::vector<CrossingInput>& in,
                                   const SmootherOptions& options, const Eigen::VectorXd& theta) {
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> starts;
    for (int c = 0; c < problem.num_crossings(); ++c) starts.push_back(problem.StartStates(c));
    return IndependentCost(m, in, options, problem, problem.measurement_weights())
        .Cost(theta, problem.ProfileCoefficients(), starts);
  };
  Eigen::VectorXd theta = sweep.theta();
  theta(kModulusE) = 0.04;
  const std::optional<double> cost = sweep.CostAt(theta);
  ASSERT_TRUE(cost);
  EXPECT_NEAR(*cost, independent_cost(sweep, model, inputs, s.options, theta), 1e-7 * *cost);
  const Eigen::VectorXd gradient = sweep.ReducedGradient();
  for (Eigen::Index j = 0; j < gradient.size(); ++j) {
    const double h = 1e-5;
    const int index = sweep.layout().Index(sweep.FreeParameters()[j]);
    Eigen::VectorXd plus = theta, minus = theta;
    plus(index) += h;
    minus(index) -= h;
    const double numeric = (*sweep.CostAt(plus) - *sweep.CostAt(minus)) / (2 * h);
    EXPECT_NEAR(gradient(j), numeric, 1e-4 * std::abs(numeric) + 1e-6) << "parameter " << j;
  }

  Config fast = SmallJob();
  fast.run.speed_kmh = 400.0;
  fast.measurement.rate_hz = 100.0;
  const SmallProblem first(SmallJob()), second(fast);
  const std::vector<SmoothingCrossing> crossings = {first.crossings[0], second.crossings[0]};
  const VbiModel both_model = MakeEstimatorModel(first.config, true);
  const std::vector<CrossingInput> both_inputs = CrossingInputs(first.config, crossings);
  OutputErrorProblem both(both_model, both_inputs, first.options);
  EXPECT_EQ(both.factorization(), OutputErrorProblem::InnerFactorization::kJointSweep);
  const std::optional<double> both_cost = both.CostAt(both.theta());
  ASSERT_TRUE(both_cost);
  EXPECT_NEAR(*both_cost,
              independent_cost(both, both_model, both_inputs, first.options, both.theta()),
              1e-7 * *both_cost);
}

// The recurrence's O(dt^2) error, seen through the fit: with the true parameters, the truth's
// own modes (no truncation), a loose profile prior (5e-3: the default's 5e-5 alone leaves a
// cost of 160 here) and noise-free measurements whitened by a 2% noise level, the cost left is
// mostly the discretization's: 4.2 on the 500 Hz samples, 1.46 with two steps per interval,
// 0.72 with four (the rest: the profile's 0.25 m spline and its prior; the truth's own step is
// ten times finer).
TEST(OutputErrorProblem, SubstepsShrinkTheDiscretizationError) {
  Config config = SmallJob();
  config.run.modes_per_span = config.estimator.modes_per_span;
  SmallProblem noisy(config);  // its noise level whitens the residuals
  config.measurement.noise_level = 0.0;
  const SimulatedCrossing clean = SimulateFromConfig(config);
  for (SmoothingCrossing& c : noisy.crossings) c.crossing = clean.measured;
  const std::vector<CrossingInput> inputs = CrossingInputs(config, noisy.crossings);
  double cost[3];
  const int substeps[3] = {1, 2, 4};
  for (int i = 0; i < 3; ++i) {
    SmootherOptions options = noisy.options;
    options.substeps = substeps[i];
    options.roughness_sigma_m = 5e-3;
    OutputErrorProblem problem(MakeEstimatorModel(config, true), inputs, options);
    const std::optional<double> at_truth = problem.CostAt(problem.theta());
    ASSERT_TRUE(at_truth.has_value());
    cost[i] = *at_truth;
    std::printf("substeps %d: cost %.4g at the true parameters, noise-free\n", substeps[i],
                cost[i]);
  }
  EXPECT_LT(cost[1], 0.4 * cost[0]);
  EXPECT_LT(cost[2], 0.6 * cost[1]);
}

// The reported profile's stds, pooled over the knots of the evaluated range of four crossings
// (their own profiles and noise, calibrated from wrong parameters under the default job's loose
// roughness prior): with the profile's line over the range removed from the error (the level
// and slope are not in the data), the spectrum prior's stds hold it about as often as they
// promise; the roughness prior's own stds, several times the error, hold it nearly always.
TEST(OutputErrorProblem, SpectrumPriorStdsHoldTheDetrendedError) {
  int held68 = 0, held95 = 0, roughness_held68 = 0, knots = 0;
  for (const int seed : {21, 22, 23, 24}) {
    Config config = WrongStartSmallJob();
    config.track.seed = seed;
    config.measurement.seed = seed;
    config.calibration.roughness_sigma_m = 5e-4;
    SmallProblem s(config);
    OutputErrorProblem problem(MakeEstimatorModel(config, true), s.inputs, s.options);
    ASSERT_TRUE(SolveParameters(&problem).IsSolutionUsable());
    const auto [x0, x1] = EvaluatedRange(config);
    const auto spectrum = problem.ProfileUnderSpectrumPrior(SpectrumShape{}, x0, x1);
    ASSERT_TRUE(spectrum.has_value());
    EXPECT_FALSE(spectrum->Av_at_bound);
    const Eigen::VectorXd roughness_std = problem.ProfileStdAtKnots();
    std::vector<int> inside;
    for (int i = 0; i < problem.grid().num_knots(); ++i)
      if (problem.grid().knot_x(i) >= x0 && problem.grid().knot_x(i) <= x1) inside.push_back(i);
    const Eigen::Index n = static_cast<Eigen::Index>(inside.size());
    Eigen::VectorXd error(n);
    Eigen::MatrixX2d line(n, 2);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double x = problem.grid().knot_x(inside[j]);
      const Eigen::VectorXd truth =
          InterpolateLinear(s.sim.profile_x_m, s.sim.profile_R_m, Eigen::VectorXd::Constant(1, x),
                            OutsideRange::kHoldEnds);
      error(j) = spectrum->values_m(inside[j]) - truth(0);
      line.row(j) << 1.0, x;
    }
    error -= line * line.colPivHouseholderQr().solve(error);
    for (Eigen::Index j = 0; j < n; ++j, ++knots) {
      const double z = std::abs(error(j)) / spectrum->std_m(inside[j]);
      held68 += z <= 1.0;
      held95 += z <= 1.96;
      roughness_held68 += std::abs(error(j)) <= roughness_std(inside[j]);
    }
    std::printf("seed %d: Av %.3g m^2 rad/m\n", seed, spectrum->Av);
  }
  const double c68 = static_cast<double>(held68) / knots, c95 = static_cast<double>(held95) / knots;
  std::printf("spectrum prior: 68%% held %.3f, 95%% held %.3f; roughness prior 68%% held %.3f\n",
              c68, c95, static_cast<double>(roughness_held68) / knots);
  EXPECT_GT(c68, 0.5);
  EXPECT_LT(c68, 0.85);
  EXPECT_GT(c95, 0.85);
  EXPECT_LT(c95, 0.995);
  EXPECT_GT(static_cast<double>(roughness_held68) / knots, 0.95);
}

TEST(OutputErrorProblem, CalibratesATruthSimulatorCrossingFromWrongParameters) {
  const Config config = WrongStartSmallJob();
  SmallProblem s(config);
  OutputErrorProblem problem(MakeEstimatorModel(config, true), s.inputs, s.options);
  const ceres::Solver::Summary summary = SolveParameters(&problem);
  // Ended by the std-relative stop (USER_SUCCESS), not by Ceres' own tolerances.
  ASSERT_EQ(summary.termination_type, ceres::USER_SUCCESS) << summary.FullReport();
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  const ParameterVector estimate = problem.CrossingTheta(0).array().exp();
  // The estimator's values were the truth times the factors: estimate x factor is the ratio
  // to the truth.
  EXPECT_NEAR(estimate(kSpringK) * 0.85, 1.0, 0.05);
  EXPECT_NEAR(estimate(kBodyMassMc) * 1.15, 1.0, 0.03);
  const auto covariance = problem.ParameterCovariance();
  ASSERT_TRUE(covariance.has_value());
  std::printf("estimate / truth: k %.4f, mc %.4f, E %.4f; std %.4f %.4f %.4f; %d steps\n",
              estimate(kSpringK) * 0.85, estimate(kBodyMassMc) * 1.15, estimate(kModulusE) * 0.9,
              std::sqrt((*covariance)(0, 0)), std::sqrt((*covariance)(1, 1)),
              std::sqrt((*covariance)(2, 2)), static_cast<int>(summary.iterations.size()) - 1);
  EXPECT_NEAR(estimate(kModulusE) * 0.9, 1.0, 0.05);
  EXPECT_TRUE((covariance->diagonal().array() > 0.0).all());
  const Eigen::VectorXd std_m = problem.ProfileStdAtKnots();
  EXPECT_TRUE((std_m.array() > 0.0).all());
  // Restarted at its minimum it stops at Ceres' iteration 0 (the Gauss-Newton step from there is
  // within the tolerance), having solved the inner problem once.
  problem.set_theta(problem.theta());
  const int before = problem.linearizations();
  const ceres::Solver::Summary again = SolveParameters(&problem);
  EXPECT_EQ(again.termination_type, ceres::USER_SUCCESS) << again.FullReport();
  EXPECT_EQ(again.iterations.size(), 1u) << again.FullReport();
  EXPECT_EQ(problem.linearizations() - before, 1);
}

// Ceres' evaluations share a point's linearization: the residuals' evaluation at a trial and
// the Jacobian's once it is accepted solve the inner problem once between them (the evaluation
// callback), and the std-relative stop leaves the minimum known to a thousandth of each std: a
// second solve from there moves no parameter by more than that.
TEST(OutputErrorProblem, CeresSharesEachPointsLinearization) {
  const Config config = WrongStartSmallJob();
  SmallProblem s(config);
  OutputErrorProblem problem(MakeEstimatorModel(config, true), s.inputs, s.options);
  const ceres::Solver::Summary summary = SolveParameters(&problem);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.FullReport();
  std::printf("%zu iterations, %d residual and %d Jacobian evaluations, %d linearizations\n",
              summary.iterations.size() - 1, summary.num_residual_evaluations,
              summary.num_jacobian_evaluations, problem.linearizations());
  // Ceres evaluates the start with its Jacobian, then each trial's residuals and, once
  // accepted, its Jacobian: without the sharing that is one solve per evaluation.
  EXPECT_GT(summary.num_jacobian_evaluations, 1);
  EXPECT_LE(problem.linearizations(), summary.num_residual_evaluations + 1);
  const Eigen::VectorXd theta = problem.theta();
  const Eigen::VectorXd std = problem.ParameterCovariance()->diagonal().cwiseSqrt();
  ParameterSolverOptions tighter;
  tighter.std_tolerance = 1e-6;
  ASSERT_TRUE(SolveParameters(&problem, tighter).IsSolutionUsable());
  for (int j = 0; j < 3; ++j) {
    const int i = problem.layout().Index(problem.FreeParameters()[j]);
    EXPECT_LE(std::abs(problem.theta()(i) - theta(i)), 1e-3 * std(j)) << j;
  }
}

// The parameters' covariance the calibrator reports, the inverse of the reduced information
// with the prior, is what ceres::Covariance computes on the same Ceres problem (the projected
// cost function, the fixed entries held by the block's manifold) at the solution.
TEST(OutputErrorProblem, ParameterCovarianceIsCeresCovariance) {
  const Config config = WrongStartSmallJob();
  SmallProblem s(config);
  OutputErrorProblem problem(MakeEstimatorModel(config, true), s.inputs, s.options);
  ASSERT_TRUE(SolveParameters(&problem).IsSolutionUsable());
  const Eigen::MatrixXd expected = *problem.ParameterCovariance();

  Eigen::VectorXd theta = problem.theta();
  LinearizationCallback prepare(&problem, theta.data());
  ceres::Problem::Options problem_options;
  problem_options.evaluation_callback = &prepare;
  ceres::Problem ceres_problem(problem_options);
  ceres_problem.AddResidualBlock(new ProjectedCostFunction(&problem), nullptr, theta.data());
  std::vector<int> held;
  for (int i = 3; i < problem.layout().size(); ++i) held.push_back(i);
  ceres_problem.SetManifold(theta.data(),
                            new ceres::SubsetManifold(problem.layout().size(), held));
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(options);
  const std::vector<const double*> blocks = {theta.data()};
  ASSERT_TRUE(covariance.Compute(blocks, &ceres_problem));
  Eigen::MatrixXd tangent(3, 3);
  ASSERT_TRUE(covariance.GetCovarianceMatrixInTangentSpace(blocks, tangent.data()));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(tangent(i, j), expected(i, j), 1e-6 * std::sqrt(expected(i, i) * expected(j, j)))
          << i << ", " << j;
}

// The smoother is the same problem with every parameter held: Ceres takes no step, the inner
// problem is solved once, and the profile is the one CostAt solves at that theta.
TEST(OutputErrorProblem, HeldParametersAreOneLinearSolve) {
  const Config config = WrongStartSmallJob();
  SmallProblem s(config);
  SmootherOptions held = s.options;
  held.calibrated.clear();
  OutputErrorProblem problem(MakeEstimatorModel(config, true), s.inputs, held);
  const ceres::Solver::Summary summary = SolveParameters(&problem);
  EXPECT_EQ(summary.termination_type, ceres::CONVERGENCE) << summary.FullReport();
  EXPECT_TRUE(summary.iterations.empty());
  EXPECT_EQ(problem.linearizations(), 1);
  ASSERT_TRUE(problem.has_solution());
  const Eigen::VectorXd profile = problem.ProfileAtKnots();
  OutputErrorProblem reference(MakeEstimatorModel(config, true), s.inputs, held);
  ASSERT_TRUE(reference.CostAt(reference.theta()));
  EXPECT_NEAR(summary.final_cost, reference.cost(), 1e-9 * reference.cost());
  EXPECT_LE((profile - reference.ProfileAtKnots()).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace railvbi
