bridge:
  spans: !!int "2"
  span_length_m: !!str 32
  damping_ratio: !custom 0.02
  second_moment_m4: !!float 3.2
