measurement:
  allow_gaps: true
  max_gap_s: 0
  odometer_scale: 1.01
  columns: {t_s: clock_ms, x_front_m: odometer_m, yc_dd_mps2: body_vert_g, theta_dd_radps2: body_pitch_degps2, nope: x}
