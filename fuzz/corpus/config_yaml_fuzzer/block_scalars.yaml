track:
  spectrum: |
    german_low
  file: >-
    a
    b
