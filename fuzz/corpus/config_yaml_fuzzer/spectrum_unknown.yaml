track:
  profile: spectrum
  spectrum: german_hihg
