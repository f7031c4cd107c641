schema_version: 1
component: FlowSource
doc: >
  Ideal volumetric flow source: pushes the volume flow Q out of its port into
  the circuit (Q > 0 delivers), converted to mass flow with the fluid density
  at the port pressure.
extends: hydraulic/PartialOnePort
parameters:
  Q: {unit: m^3/s, doc: volume flow delivered out of the port}
equations:
  - {name: imposed_flow, eq: "port.m_flow == -fluid.rho(port.p) * Q"}
