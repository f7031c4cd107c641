schema_version: 1
component: LaminarOrifice
doc: >
  Laminar restriction: volume flow proportional to the pressure drop,
  Q = G (a.p - b.p), converted to mass flow with the density at the upstream
  pressure.
extends: hydraulic/PartialTwoPort
parameters:
  G: {unit: m^3/(s*Pa), min: 0, doc: laminar conductance (volume flow per pressure drop)}
equations:
  - {name: laminar_law, eq: "m_flow == fluid.rho(max(a.p, b.p)) * G * dp"}
