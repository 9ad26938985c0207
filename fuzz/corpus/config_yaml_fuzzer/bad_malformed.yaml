bridge:
  spans: [2, 3
  span_length_m: 32
