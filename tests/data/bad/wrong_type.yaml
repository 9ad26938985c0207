bridge:
  spans: two
