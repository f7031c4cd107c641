schema_version: 1
component: LinearResistor
doc: >
  Test part: a resistance with a constant mass conductance, m_flow =
  conductance * (a.p - b.p). Two of them in series between fixed pressures form
  a LINEAR algebraic loop in the middle pressure.
extends: hydraulic/PartialTwoPort
parameters:
  conductance: {unit: kg/(s*Pa), min: 0, doc: mass flow per pressure drop}
equations:
  - {name: linear_law, eq: "m_flow == conductance * dp"}
