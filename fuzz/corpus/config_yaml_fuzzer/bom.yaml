bridge:
  spans: 3
