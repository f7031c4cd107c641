schema_version: 1
component: SquareRootOrifice
doc: >
  Test part: a turbulent-like orifice, m_flow = K sign(dp) sqrt(|dp|). Two of
  them in series between fixed pressures form a NONLINEAR algebraic loop in the
  middle pressure, which the generated code solves by Newton's method.
extends: hydraulic/PartialTwoPort
parameters:
  K: {unit: kg/(s*Pa^0.5), min: 0, doc: flow coefficient (mass flow per square root of pressure drop)}
equations:
  - {name: turbulent_law, eq: "m_flow == K * sign(dp) * sqrt(abs(dp))"}
