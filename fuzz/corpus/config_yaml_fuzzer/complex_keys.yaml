? [vehicle]
: 1
? {a: b}
: 2
~: 3
"": 4
bridge:
  ? spans
  : 2
  [x]: 1
