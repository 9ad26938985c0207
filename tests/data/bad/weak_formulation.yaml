calibration:
  formulation: weak
