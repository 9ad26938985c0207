track:
  profile: spectrum
  spectrum: fra_class_4
  min_wavelength_m: 1e-300
  max_wavelength_m: 1e300
  components: 0
