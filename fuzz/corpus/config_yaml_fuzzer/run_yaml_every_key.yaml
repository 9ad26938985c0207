vehicle:
  body_mass_kg: 41800
  body_pitch_inertia_kgm2: 2080000
  wheel_mass_front_kg: 1780
  wheel_mass_rear_kg: 1780
  front_axle_to_cg_m: 8
  rear_axle_to_cg_m: 8
  spring_front_Npm: 1180000
  spring_rear_Npm: 1180000
  damper_front_Nspm: 39200
  damper_rear_Nspm: 39200
bridge:
  spans: 2
  span_length_m: 32
  mass_per_length_kgpm: 9400
  youngs_modulus_Pa: 34500000000
  second_moment_m4: 3.2
  damping_ratio: 0.02
  pier_rotational_spring_Nmprad: 0
track:
  profile: spectrum
  amplitude_mm: 4
  wavelength_m: 10
  spectrum: german_low
  min_wavelength_m: 2
  max_wavelength_m: 100
  seed: 11303268113202978331
  components: 980
  file: ""
run:
  speed_kmh: 250
  acceleration_mps2: 0
  speed_table:
    []
  speeds_kmh: []
  start_x_m: 0
  fidelity: full
  start_state: rest
  time_step_s: 0.0001
  modes_per_span: 16
  tail_s: 0
  stages: [filter, calibrate]
measurement:
  rate_hz: 1000
  noise_level: 0.05
  seed: 17070503553004109678
estimator:
  modes_per_span: 8
  fidelity: full
  parameter_factors:
    k: 0.9351076562
    mc: 1.033127612
    E: 0.8191941121
    c: 1
    zeta: 1
    mb: 1
    kbs: 1
filter:
  innovation: projected
  start: static
  methods: [vbi]
  process_noise: 1e-12
  initial_covariance: 1e-06
  measurement_sigma: [0, 0]
  baseline_highpass_wavelength_m: 60
calibration:
  run_smoother: true
  grid_spacing_m: 0.25
  dynamics_sigma: 0.001
  roughness_sigma_m: 0.0005
  initial_bridge_sigma_m: 1e-07
  max_iterations: 50
  huber_scale: 0
  formulation: strong
  modes_per_span: 4
  substeps: 2
  profile_intervals: true
  coarse_modes_per_span: 2
  profile_std: true
  parameters: [k, mc, E]
  per_crossing: []
  prior_sigma:
    E: 0.25
    Jc: 0.25
    c: 0.25
    k: 0.25
    mb: 0.25
    mc: 0.25
    zeta: 0.25
evaluate:
  range_m: []
  shortest_wavelength_m: 2
  grid_spacing_m: 0.05
output:
  profile_spacing_m: 0.05
provenance:
  command: simulate
  samples: 1153
  duration_s: 1.1520000000000001
  truth_frequencies_hz:
    - 5.2570309066159968
    - 21.028123626463987
    - 47.313278159543977
    - 84.112494505855949
    - 131.42577266539993
    - 189.25311263817591
    - 257.59451442418384
    - 336.4499780234238
    - 425.81950343589574
    - 525.70309066159973
    - 636.10073970053554
    - 757.01245055270363
    - 888.43822321810364
    - 1030.3780576967354
    - 1182.831953988599
    - 1345.7999120936952
    - 5.2570309066159968
    - 21.028123626463987
    - 47.313278159543977
    - 84.112494505855949
    - 131.42577266539993
    - 189.25311263817591
    - 257.59451442418384
    - 336.4499780234238
    - 425.81950343589574
    - 525.70309066159973
    - 636.10073970053554
    - 757.01245055270363
    - 888.43822321810364
    - 1030.3780576967354
    - 1182.831953988599
    - 1345.7999120936952
  bridge_response_points_m:
    - 16
    - 48
  noise_sigma:
    yc_dd_mps2: 0.0078247544722236714
    theta_dd_radps2: 0.0010176931304131792
    wheel_f_dd_mps2: 0.20095742276476397
    wheel_r_dd_mps2: 0.20391203786502288
    stroke_f_m: 0.00014429493146976089
    stroke_r_m: 0.00016557981739009583
  measurement_covariance:
    - [6.122678255058435e-05, 0]
    - [0, 1.0356993076901762e-06]
