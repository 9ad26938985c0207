#include "railvbi/pipeline/calibration_setup.h"

#include <algorithm>

#include "railvbi/io/solver_options.h"
#include "railvbi/pipeline/compare_stage.h"
#include "railvbi/pipeline/estimator_model.h"
#include "railvbi/pipeline/smoother_stage.h"
#include "railvbi/pipeline/smoother_start.h"

namespace railvbi {
namespace {

ParameterVector Values(const VehicleParams& v, const BridgeParams& b) {
  ParameterVector p;
  p(kSpringK) = v.spring_front_Npm;
  p(kBodyMassMc) = v.body_mass_kg;
  p(kModulusE) = b.youngs_modulus_Pa;
  p(kDamperC) = v.damper_front_Nspm;
  p(kDampingZeta) = b.damping_ratio;
  p(kBridgeMassMb) = b.mass_per_length_kgpm;
  p(kPitchInertiaJc) = v.body_pitch_inertia_kgm2;
  return p;
}

// `config`'s estimator model with `modes` modes per span.
VbiModel ModelWithModes(const Config& config, int modes) {
  Config with = config;
  with.estimator.modes_per_span = modes;
  return MakeEstimatorModel(with, true);
}

// The crossings' inputs on another model's basis: their starts projected onto it.
std::vector<CrossingInput> OnBasis(const std::vector<CrossingInput>& inputs, const VbiModel& from,
                                   const VbiModel& to) {
  std::vector<CrossingInput> projected = inputs;
  for (CrossingInput& in : projected)
    in.start = ProjectStart(in.start, *from.bridge_basis(), *to.bridge_basis());
  return projected;
}

}  // namespace

ParameterVector EstimatorParameterValues(const Config& config) {
  return Values(EstimatorVehicle(config), EstimatorBridge(config));
}

ParameterVector TrueParameterValues(const Config& config) {
  return Values(config.vehicle, config.bridge);
}

CalibrationSetup ResolveCalibration(const Config& config,
                                    const std::vector<SmoothingCrossing>& crossings) {
  const CalibrationConfig& c = config.calibration;
  const int filters_modes = config.estimator.modes_per_span;
  const int modes = c.modes_per_span > 0 ? std::min(c.modes_per_span, filters_modes) : filters_modes;
  const VbiModel filters_model = MakeEstimatorModel(config, true);
  const std::vector<CrossingInput> filters_inputs = CrossingInputs(filters_model, crossings);
  CalibrationSetup setup(modes == filters_modes ? filters_model : ModelWithModes(config, modes));
  setup.inputs =
      modes == filters_modes ? filters_inputs : OnBasis(filters_inputs, filters_model, setup.model);
  setup.options = SmootherOptionsOf(c);
  setup.options.huber_scale = EffectiveHuberScale(config, crossings);
  // The coarse stage only seeds the parameters: none without free ones.
  if (!setup.options.calibrated.empty() && c.coarse_modes_per_span > 0 &&
      c.coarse_modes_per_span < modes) {
    setup.coarse_modes_per_span = c.coarse_modes_per_span;
    setup.coarse_model = ModelWithModes(config, c.coarse_modes_per_span);
    setup.coarse_inputs = OnBasis(setup.inputs, setup.model, *setup.coarse_model);
  }
  setup.solver = c.solver;
  setup.max_reweightings = c.max_reweightings;
  setup.profile_std = c.profile_std;
  setup.profile_intervals = c.profile_intervals;
  setup.reported_profile_prior = c.reported_profile_prior;
  setup.evaluated_range = EvaluatedRange(config);
  setup.nominal = EstimatorParameterValues(config);
  return setup;
}

}  // namespace railvbi
