vehcle:
  body_mas_kg: 1
bridge:
  spanz: 2
estimator:
  parameter_factors: {K: 1, mcc: 2}
