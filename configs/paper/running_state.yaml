# The paper's section 4.2.2: example 2 at a constant 220 km/h, accelerating from 190 km/h and
# decelerating from 250 km/h at 64e3 km/h^2 (4.938 m/s^2), 5% noise.
base: example2.yaml
methods: [filter, smoother, calibrate]
zip:
  - run.speed_kmh: [220, 190, 250]
    run.acceleration_mps2: [0.0, 4.938271604938271, -4.938271604938271]
