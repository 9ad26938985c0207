# The paper's example 1 (Xiao, Sun and Shen 2020, section 4.1): two simply supported 25 m
# spans, the Table 1 vehicle at 100 km/h over a 4 mm / 10 m sinusoid, 5% noise, 5 modes.
# The paper does not state example 1's bridge damping: railvbi takes example 2's 0.02. (zeta = 0
# reproduces the paper's P = diag(3.29, 0.43) 1e-5 to the printed digits, 0.02 within 0.7%; but
# undamped high modes ring for the whole crossing and make the truth converge poorly in the
# time step: docs/simulation.md.)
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
  span_length_m: 25.0
  mass_per_length_kgpm: 2303.0
  youngs_modulus_Pa: 2.87e9
  second_moment_m4: 2.9
  damping_ratio: 0.02
  pier_rotational_spring_Nmprad: 0.0
track:
  profile: sinusoid
  amplitude_mm: 4.0
  wavelength_m: 10.0
run:
  speed_kmh: 100.0
  acceleration_mps2: 0.0
  start_x_m: 0.0
  fidelity: paper
  start_state: static
  time_step_s: 1.0e-4
  modes_per_span: 10
measurement:
  rate_hz: 1000.0
  noise_level: 0.05
  seed: 1
estimator:
  modes_per_span: 5
  fidelity: paper
