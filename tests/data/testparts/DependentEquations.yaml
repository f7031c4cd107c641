schema_version: 1
component: DependentEquations
doc: >
  Test part (a bad one): two linear equations in x and y that are linearly
  dependent, x + y = 1 and 2 x + 2 y = 3, so they are balanced by count but
  do not determine x and y (a singular linear algebraic loop).
variables:
  x: {unit: 1, doc: first unknown}
  y: {unit: 1, doc: second unknown}
equations:
  - {name: first_sum, eq: "x + y == 1"}
  - {name: second_sum, eq: "2 * x + 2 * y == 3"}
