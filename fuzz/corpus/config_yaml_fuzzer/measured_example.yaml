# Calibrating a measured crossing (docs/measured-data.md): the nominal vehicle and bridge are the
# paper's example 2 (two 32 m simply supported spans); `calibrate` estimates k, mc and E as
# multipliers of them, with the default job's calibrator. No truth: no track, no
# parameter_factors. The noise level is estimated from the data unless filter.measurement_sigma
# is given. Used as:
#   railvbi calibrate --config configs/measured_example.yaml --measurements FILE.csv --out DIR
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
estimator:
  modes_per_span: 8
  fidelity: full
calibration:
  formulation: strong
  modes_per_span: 4
  substeps: 2
  roughness_sigma_m: 5.0e-4
