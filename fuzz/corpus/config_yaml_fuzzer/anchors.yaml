vehicle: &v
  body_mass_kg: 4.18e4
  spring_front_Npm: &k 1.18e6
  spring_rear_Npm: *k
bridge:
  <<: {spans: 3}
  span_length_m: *k
estimator:
  parameter_factors: *v
