# The paper's example 2 (section 4.2): two simply supported 32 m box-girder spans of a Chinese
# high-speed line (Table 3 frequencies), the Table 1 vehicle at 250 km/h, 5% noise, 8 modes.
# The paper's profile was measured on a Chinese line and is not public: a seeded random
# profile from the German low-disturbance spectrum (2-100 m, about 1 mm standard deviation in
# the 3-25 m band) stands in for it.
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
  fidelity: paper
  # The paper's filter starts from xHat_0 = 0; a truth that starts from rest is the setup in
  # which that start is right. From the static start the vehicle stands compressed by the
  # irregularity under its wheels, which accelerations cannot see: the raw errors then carry
  # that offset (about 2.5 mm for this seed), the detrended ones do not (docs/filter.md).
  start_state: rest
  time_step_s: 1.0e-4
measurement:
  rate_hz: 1000.0
  noise_level: 0.05
  seed: 1
estimator:
  modes_per_span: 8
  fidelity: paper
