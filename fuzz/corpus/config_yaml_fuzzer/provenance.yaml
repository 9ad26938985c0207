provenance:
  command: simulate
  anything: [1, {a: b}]
bridge:
  spans: 2
