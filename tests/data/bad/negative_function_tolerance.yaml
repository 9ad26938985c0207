calibration:
  function_tolerance: -1
