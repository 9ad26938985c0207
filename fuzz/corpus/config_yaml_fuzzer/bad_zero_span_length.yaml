bridge:
  span_length_m: 0
