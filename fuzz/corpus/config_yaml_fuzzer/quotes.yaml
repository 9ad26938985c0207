track:
  spectrum: 'german''s'
  file: "a\tb\u00e9\x41"
