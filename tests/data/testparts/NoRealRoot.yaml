schema_version: 1
component: NoRealRoot
doc: >
  Test part (a bad one): a decaying state x beside a helper y fixed by
  y**2 + c = 0, which has no real solution for c > 0, so Newton's method in
  the generated code cannot converge.
parameters:
  c: {unit: 1, default: 1, doc: constant of the helper equation}
variables:
  x: {unit: 1, start: 1, doc: decaying state}
  y: {unit: 1, start: 0.5, doc: helper with no real value (Newton's first guess 0.5)}
equations:
  - {name: helper, eq: "y * y + c == 0"}
  - {name: decay, eq: "der(x) == -x"}
