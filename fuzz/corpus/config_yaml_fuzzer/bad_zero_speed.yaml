run:
  speed_kmh: 0
