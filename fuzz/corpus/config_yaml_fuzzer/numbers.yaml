vehicle:
  body_mass_kg: 1e309
  body_pitch_inertia_kgm2: -.inf
  wheel_mass_front_kg: .NaN
  wheel_mass_rear_kg: 0x10
  front_axle_to_cg_m: 0o17
  rear_axle_to_cg_m: 1_000
  spring_front_Npm: 4.9e-324
  spring_rear_Npm: +5
  damper_front_Nspm: 1.7976931348623157e308
bridge:
  spans: 99999999999999999999
track:
  seed: 18446744073709551616
  components: -2147483649
measurement:
  seed: -1
  rate_hz: "1000"
calibration:
  run_smoother: yes
  profile_std: On
  max_iterations: 2147483647
  substeps: 1.5
