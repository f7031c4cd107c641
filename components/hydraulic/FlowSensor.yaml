schema_version: 1
component: FlowSensor
doc: >
  Ideal in-line flow meter: a two-port with no pressure drop and no storage
  whose signal output Q [m^3/s] is the volume flow from a to b. a.p = b.p,
  the same mass flow enters at a and leaves at b, and Q = m_flow / rho(a.p)
  at the line pressure (the delivered flow of PUMP_MODEL.md
  section 3, measured in volume as on a test bench). Put it between two
  parts that are not both volumes: with no resistance it joins their pressures.
extends: hydraulic/PartialTwoPort
ports:
  Q: {domain: output, unit: m^3/s, doc: 'volume flow from a to b [m^3/s]'}
equations:
  - {name: no_pressure_drop, eq: "dp == 0"}
  - {name: measured_flow, eq: "Q == m_flow / fluid.rho(a.p)"}
