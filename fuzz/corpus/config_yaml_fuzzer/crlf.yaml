# railvbi's default job: the paper's example 2 bridge and vehicle (two 32 m spans, 250 km/h,
# 5% noise), with the truth simulated at full fidelity (the moving contact's kinematics in full:
# the dampers feel the rate of the irregularity) and the estimators on a full-fidelity model
# with 8 modes per span (the truth has 16). The profile is a seeded random profile from the
# German low-disturbance spectrum (2-100 m). The truth starts from rest, where the filter's
# start is right (docs/filter.md, Start). The estimators' model starts from wrong parameters, as
# the paper's sensitivity study has them (k 20% low, mc 15% high, E 20% high): the filter and the
# smoother carry the error into the profile; the calibrator (run.stages) recovers k, mc and E
# and the profile with them. The calibrator is the output-error (strong-constraint) one on 4
# modes per span (docs/calibration.md, Formulation), with a model-fit test of its residuals, and
# a profile prior ten times looser than the spectrum's (5e-4: the default 5e-5 biased mc low by
# 0.9 std at 5% noise; docs/validation.md), and two recurrence steps per sample (on the samples
# alone its O(dt^2) error biased E by +0.05%, 0.4 std at 1% noise; docs/calibration.md).
vehicle:
  body_mass_kg: 4.18e4
  body_pitch_inertia_kgm2: 2.08e6
  wheel_mass_front_kg: 1.78e3
  wheel_mass_rear_kg: 1.78e3
  front_axle_to_cg_m: 8.0
  rear_axle_to_cg_m: 8.0
  spring_front_Npm: 1.18e6
  spring_rear_Npm: 1.18e6
  damper_front_Nspm: 3.92e4
  damper_rear_Nspm: 3.92e4
bridge:
  spans: 2
  span_length_m: 32.0
  mass_per_length_kgpm: 9.4e3
  youngs_modulus_Pa: 3.45e10
  second_moment_m4: 3.2
  damping_ratio: 0.02
  pier_rotational_spring_Nmprad: 0.0
track:
  profile: spectrum
  spectrum: german_low
  min_wavelength_m: 2.0
  max_wavelength_m: 100.0
  seed: 1
run:
  speed_kmh: 250.0
  acceleration_mps2: 0.0
  start_x_m: 0.0
  fidelity: full
  start_state: rest
  time_step_s: 1.0e-4
measurement:
  rate_hz: 1000.0
  noise_level: 0.05
  seed: 1
estimator:
  modes_per_span: 8
  fidelity: full
  parameter_factors: {k: 0.8, mc: 1.15, E: 1.2}
calibration:
  formulation: strong
  modes_per_span: 4
  substeps: 2
  roughness_sigma_m: 5.0e-4
