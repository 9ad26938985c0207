vehicle:
  body_mass_kg: -4.18e4
