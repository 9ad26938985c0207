bridge:
  spans: 2
bridge:
  spans: 3
