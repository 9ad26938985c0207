# The paper's section 4.2.5: example 2 at 250 km/h, 5% noise, every method (paper: peak errors
# VBI 4.1%, no VBI 357%, inertial and axle-box 136%).
base: example2.yaml
methods: [filter, filter_no_vbi, inertial, axlebox, smoother, calibrate]
