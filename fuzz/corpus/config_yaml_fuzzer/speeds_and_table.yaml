run:
  speeds_kmh: [100, -5, .nan]
  speed_table: [[0, 1], [2]]
