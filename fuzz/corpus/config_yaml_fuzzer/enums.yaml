track:
  profile: file
  file: profile.csv
run:
  fidelity: paper
  start_state: static
filter:
  innovation: literal
  start: paper
  measurement_sigma_source: estimated
calibration:
  reported_profile_prior: roughness
  formulation: weak
