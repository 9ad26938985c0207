bridge:
  spans: 2
  span_lenght_m: 32.0
