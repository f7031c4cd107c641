schema_version: 1
component: SquareRootDecay
doc: >
  Test part: dx/dt = -(sqrt(x) + 1) from x = 1 reaches x = 0 at
  t* = integral from 0 to 1 of dx/(sqrt(x) + 1) = 2 (1 - ln 2) = 0.6137 s; past
  it sqrt takes a negative argument and the model fails.
variables:
  x: {unit: 1, start: 1, doc: draining quantity}
equations:
  - {name: decay, eq: "der(x) == -(sqrt(x) + 1)"}
