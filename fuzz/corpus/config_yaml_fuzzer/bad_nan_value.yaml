bridge:
  youngs_modulus_Pa: .nan
