#ifndef RAILVBI_IO_CONFIG_H_
#define RAILVBI_IO_CONFIG_H_

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "railvbi/calibrate/smoother_options.h"
#include "railvbi/calibrate/model_parameters.h"
#include "railvbi/calibrate/spectrum_prior.h"
#include "railvbi/estimate/unknown_input_filter.h"
#include "railvbi/io/crossing_csv.h"
#include "railvbi/model/bridge_params.h"
#include "railvbi/model/fidelity.h"
#include "railvbi/model/vehicle_params.h"
#include "railvbi/simulate/truth_simulator.h"
#include "railvbi/track/track_options.h"

namespace railvbi {

// run.*: the truth simulation (docs/config.md).
struct RunOptions {
  double speed_kmh = 250.0;
  double acceleration_mps2 = 0.0;
  // Optional [t_s, speed_kmh] rows (linear in between, last speed held); replaces speed_kmh
  // and acceleration_mps2 when given.
  std::vector<std::array<double, 2>> speed_table;
  // `run` only: several crossings of the same track, one at each of these speeds (each with
  // acceleration_mps2 and its own noise seed, measurement.seed + its index), filtered one by
  // one and smoothed and calibrated jointly; replaces speed_kmh. Empty: one crossing.
  std::vector<double> speeds_kmh;
  double start_x_m = 0.0;  // front axle position at t = 0
  Fidelity fidelity = Fidelity::kFull;
  StartState start_state = StartState::kStatic;
  double time_step_s = 1e-4;
  int modes_per_span = 0;  // 0: twice estimator.modes_per_span
  double tail_s = 0.0;
  // What `run` does after simulating and before comparing: any of filter, smoother, calibrate
  // (the last two start from the paper's filter, so they need filter and filter.methods' vbi).
  std::vector<std::string> stages = {"filter", "smoother", "calibrate"};

  bool HasStage(const std::string& stage) const {
    for (const std::string& s : stages) {
      if (s == stage) return true;
    }
    return false;
  }

  // Ranges and consistency; each problem a line starting with its key (as Ceres' options).
  bool IsValid(std::string* why) const;
};

// measurement.*: sampling and noise of the simulated measurements, and where the bridge lies in
// a measured file's coordinates.
struct MeasurementOptions {
  double rate_hz = 1000.0;
  double noise_level = 0.05;  // RMS(noise)/RMS(signal), every channel
  std::uint64_t seed = 1;
  // A measurements file's x_front_m where the bridge starts: its positions are shifted by it on
  // reading, so that the bridge runs from 0 (LoadMeasuredCrossing).
  double bridge_start_x_m = 0.0;
  // A measured file's distances over the true ones (an odometer reading 1% long: 1.01): its
  // positions from the bridge's start, speeds and accelerations are divided by it on reading.
  double odometer_scale = 1.0;
  // [lo, hi]: estimate the scale within it from the data (`calibrate`; SearchOdometerScale),
  // odometer_scale the start. Empty: odometer_scale is taken as known.
  std::vector<double> odometer_scale_range;
  // Gaps in a measured file (NaN in its fields, or a time step over 1.5x the median step): bad
  // input unless allowed; then their samples are left out of the measurements (Crossing::missing)
  // as long as no gap is longer than max_gap_s.
  bool allow_gaps = false;
  double max_gap_s = 0.1;
  // A measured file with the position but no speed: the speed, the acceleration (unless given)
  // and the position from local quadratic fits of the position over this window (s), so that
  // an odometer's coarse steps do not become a rough speed; 0: central differences.
  double speed_window_s = 0.5;
  // Per contract column (t_s, x_front_m, ..., yc_dd_mps2, theta_dd_radps2) the name a measured
  // file uses for it, its unit from its suffix ("": the contract's stem with a unit suffix;
  // ReadCrossingCsv).
  std::map<std::string, std::string> columns = ContractColumnNames();

  // As RunOptions::IsValid.
  bool IsValid(std::string* why) const;
};

// estimator.parameter_factors: multipliers of the truth that the estimators' model uses.
struct ParameterFactors {
  double k = 1.0;     // both suspension springs
  double mc = 1.0;    // car-body mass
  double E = 1.0;     // bridge modulus
  double c = 1.0;     // both dampers
  double zeta = 1.0;  // bridge damping ratio
  double mb = 1.0;    // bridge mass per length
  double kbs = 1.0;   // pier rotational spring (0: the estimators assume simply supported spans)
};

// estimator.*: the model that filter, smoother and calibrator use.
struct EstimatorOptions {
  int modes_per_span = 5;
  Fidelity fidelity = Fidelity::kPaper;
  ParameterFactors parameter_factors;

  // As RunOptions::IsValid.
  bool IsValid(std::string* why) const;
};

// filter.measurement_sigma_source.
enum class MeasurementSigmaSource { kAuto, kEstimated };

// filter.*: the paper's filter and the baselines that `filter` runs.
struct FilterConfig {
  Innovation innovation = Innovation::kProjected;
  FilterStart start = FilterStart::kStatic;
  // Any of vbi (the paper's filter), no_vbi (the same on the vehicle alone), inertial,
  // axlebox (the conventional baselines; they need the axle-box channels and strokes).
  std::vector<std::string> methods = {"vbi", "no_vbi", "inertial", "axlebox"};
  double process_noise = 1e-12;      // Q = process_noise * I
  double initial_covariance = 1e-6;  // PHat_0 for the static start
  // Standard deviations of the noise on [yc'', theta'']; 0 = take the measurement covariance
  // from the run.yaml beside the measurements (a simulated crossing).
  std::array<double, 2> measurement_sigma = {0.0, 0.0};
  // Without measurement_sigma: auto = the covariance recorded beside simulated measurements,
  // else estimated from the data; estimated = from the data even when one is recorded
  // (ResolveMeasurementNoise, docs/measured-data.md).
  MeasurementSigmaSource measurement_sigma_source = MeasurementSigmaSource::kAuto;
  double baseline_highpass_wavelength_m = 60.0;  // the baselines' drift remedy

  // The names and the noise here; the numbers by FilterOptionsOf(*this).IsValid.
  bool IsValid(std::string* why) const;
};

// calibration.*: the batch smoother (docs/calibration.md).
struct CalibrationConfig {
  // false: `run` neither smooths nor calibrates, whatever run.stages says (the older key).
  bool run_smoother = true;
  double grid_spacing_m = 0.25;     // the profile's knot spacing
  // The expected second difference of the profile's coefficients: the calibrator's prior, ten
  // times looser than German low-disturbance track (5e-5 biased mc low by 0.9 std at 5% noise;
  // docs/calibration.md). The reported profile is under the spectrum's prior instead.
  double roughness_sigma_m = 5e-4;
  // How far the bridge's modal coordinates may be from the start (the filter's: at rest) at
  // the first two samples, as the train enters. Loose (1e-4 m, the old value), every mode keeps
  // a free vibration that fits the noise and ripples the cost in E (docs/calibration.md).
  double initial_bridge_sigma_m = 1e-7;
  // Ceres' minimization of the calibrator's reduced cost: its iterations, its own stops, and the
  // stop when the Gauss-Newton step is within std_tolerance of every free parameter's std (the
  // one that decides); the keys calibration.max_iterations, function_tolerance, ...
  ParameterSolverOptions solver;
  // Threads of the calibrator's passes over the crossings, of its stages' set-up beside the
  // coarse stage and of the profile-likelihood scans (0: the hardware's).
  int threads = 0;
  // > 0: Huber loss on the whitened measurement residuals, quadratic within this many sigma.
  double huber_scale = 0.0;
  // Under a Huber loss, the solves again after reweighting the samples by their residuals, at
  // most; the weights have settled when none moves by more than 1e-3 (else: not converged).
  int max_reweightings = 10;
  // The Huber scale for measured crossings (none with a recorded covariance) when huber_scale
  // is 0: measured data have spikes and dropouts that simulations lack. 0: plain least squares.
  double measured_huber_scale = 3.0;
  // How the smoother and the calibrator tie the states to the model: "strong" (output error: the
  // states are the model's exact response from each crossing's first two samples;
  // docs/calibration.md), the only one since the weak formulation was retired (issue 24).
  std::string formulation = "strong";
  // > 0: the calibrator's (and the smoother's) model has at most this many modes per span, fewer
  // than estimator.modes_per_span where that has more (the filters keep theirs): the car body
  // hardly feels the higher ones, whose phases ripple the cost in E (docs/calibration.md). 0: the
  // estimator's.
  int modes_per_span = 4;
  // The recurrence's steps per measurement interval: the Newmark recurrence errs by O(dt^2); at
  // 1 kHz that biased E by +0.05% (3 std at 0.1% noise, 0.4 std at 1%), and 2 halved it
  // (docs/calibration.md).
  int substeps = 2;
  // The calibrator's profile-likelihood intervals of each parameter (lower68 ..
  // upper95 in parameters.json; two one-sided scans per parameter, each point re-minimizing the
  // others: about 1 s on the default job).
  bool profile_intervals = true;
  // `calibrate` first solves with this many modes per span (0: skip), then with the
  // estimator's: the reduced cost is multimodal in E at the 1% scale with 8 modes per span
  // (the high modes' phases), smooth with 2 (docs/calibration.md).
  int coarse_modes_per_span = 2;
  // The reported profile: the posterior at the calibrated parameters under
  // the German spectrum's shape with its level estimated from the data (spectrum), or under
  // roughness_sigma_m, the parameters' own (roughness) (docs/calibration.md, The reported profile).
  ReportedProfilePrior reported_profile_prior = ReportedProfilePrior::kSpectrum;
  // The reported profile and its standard deviations (R_std_m). false: the profile is the
  // roughness prior's posterior mean and R_std_m is NaN (a search that only reads the cost).
  bool profile_std = true;
  // `calibrate`: which parameters are free (any of k, mc, E, c, zeta, mb, Jc) and the prior's
  // standard deviation of each one's log-multiplier (0.25: about 25%).
  std::vector<std::string> parameters = {"k", "mc", "E"};
  // Of those, the vehicle parameters (k, mc, c, Jc) that each crossing has its own value of
  // (another vehicle, or the same one loaded differently); the others are shared.
  std::vector<std::string> per_crossing;
  std::map<std::string, double> prior_sigma = [] {
    std::map<std::string, double> sigma;
    for (const std::string& name : ModelParameterNames()) sigma[name] = 0.25;
    return sigma;
  }();

  // The names and the config's own keys here; the numbers by SmootherOptionsOf(*this).IsValid.
  bool IsValid(std::string* why) const;
};

// evaluate.*: how `compare` scores estimates against the truth.
struct EvaluateOptions {
  // [x0, x1] of the front axle; empty = where both axles are on the bridge.
  std::vector<double> range_m;
  double shortest_wavelength_m = 2.0;  // the band-limited metrics' low-pass
  double grid_spacing_m = 0.05;        // common grid of estimate and truth

  // As RunOptions::IsValid.
  bool IsValid(std::string* why) const;
};

// output.*: what the commands write besides the fixed files.
struct OutputOptions {
  double profile_spacing_m = 0.05;  // x step of profile_truth.csv

  // As RunOptions::IsValid.
  bool IsValid(std::string* why) const;
};

// One resolved config: every value set, defaults filled in.
struct Config {
  VehicleParams vehicle;
  BridgeParams bridge;
  TrackOptions track;
  RunOptions run;
  MeasurementOptions measurement;
  EstimatorOptions estimator;
  FilterConfig filter;
  CalibrationConfig calibration;
  EvaluateOptions evaluate;
  OutputOptions output;

  // The truth's modes per span (run.modes_per_span, or twice the estimator's).
  int truth_modes_per_span() const {
    return run.modes_per_span > 0 ? run.modes_per_span : 2 * estimator.modes_per_span;
  }
};

}  // namespace railvbi

#endif  // RAILVBI_IO_CONFIG_H_
