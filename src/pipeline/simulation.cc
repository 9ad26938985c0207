#include "railvbi/pipeline/simulation.h"

#include <cmath>

#include "railvbi/core/constants.h"
#include "railvbi/model/make_modal_basis.h"
#include "railvbi/model/vbi_model.h"
#include "railvbi/simulate/speed_profile.h"
#include "railvbi/simulate/truth_simulator.h"
#include "railvbi/track/make_profile.h"

namespace railvbi {
namespace {

SpeedProfile MakeSpeedProfile(const RunOptions& run) {
  if (!run.speed_table.empty()) {
    std::vector<SpeedTablePoint> table;
    for (const auto& row : run.speed_table) table.push_back({row[0], row[1] * kKmhToMps});
    return SpeedProfile::Table(run.start_x_m, table);
  }
  return SpeedProfile::ConstantAcceleration(run.start_x_m, run.speed_kmh * kKmhToMps,
                                            run.acceleration_mps2);
}

}  // namespace

SimulatedCrossing SimulateFromConfig(const Config& config) {
  const auto basis = MakeModalBasis(config.bridge, config.truth_modes_per_span());
  const VbiModel model(config.vehicle, basis, config.run.fidelity);
  const auto profile = MakeProfile(config.track);
  const SpeedProfile speed = MakeSpeedProfile(config.run);

  SimulatedCrossing out;
  for (int span = 0; span < config.bridge.spans; ++span) {
    out.bridge_response_points_m.push_back((span + 0.5) * config.bridge.span_length_m);
  }
  TruthSimulatorOptions options;
  options.time_step_s = config.run.time_step_s;
  options.output_rate_hz = config.measurement.rate_hz;
  options.tail_s = config.run.tail_s;
  options.start_state = config.run.start_state;
  options.bridge_response_points_m = out.bridge_response_points_m;
  TruthRun run = SimulateCrossing(model, *profile, speed, options);

  MeasurementNoiseOptions noise;
  noise.noise_level = config.measurement.noise_level;
  noise.seed = config.measurement.seed;
  out.noise = AddMeasurementNoise(noise, &run.measured);
  out.measured = std::move(run.measured);
  out.truth = std::move(run.truth);
  out.truth_frequencies_hz = basis->omega_radps() / (2.0 * kPi);

  // Everything the axles touched: from the rear axle's first position to the front's last.
  const double x0 = out.measured.x_front_m(0) - config.vehicle.axle_spacing_m();
  const double x1 = out.measured.x_front_m(out.measured.num_samples() - 1);
  const double dx = config.output.profile_spacing_m;
  const int points = static_cast<int>(std::floor((x1 - x0) / dx)) + 1;
  out.profile_x_m.resize(points);
  out.profile_R_m.resize(points);
  for (int i = 0; i < points; ++i) {
    out.profile_x_m(i) = x0 + i * dx;
    out.profile_R_m(i) = profile->At(out.profile_x_m(i)).R_m;
  }
  return out;
}

std::vector<Config> CrossingConfigs(const Config& config) {
  if (config.run.speeds_kmh.empty()) return {config};
  std::vector<Config> configs;
  for (size_t i = 0; i < config.run.speeds_kmh.size(); ++i) {
    Config one = config;
    one.run.speed_kmh = config.run.speeds_kmh[i];
    one.run.speeds_kmh.clear();
    one.measurement.seed = config.measurement.seed + i;
    configs.push_back(one);
  }
  return configs;
}

}  // namespace railvbi
