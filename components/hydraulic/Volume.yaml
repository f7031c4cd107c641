schema_version: 1
component: Volume
doc: >
  Fixed volume V of compressible fluid, filling and emptying (seed Eq. 5 with
  dV/dt = 0): dp/dt = (dp/drho) m_flow / V, with m_flow the net mass flow in
  through the port (the mass in the volume is rho V, so V drho/dt = m_flow).
extends: hydraulic/PartialOnePort
parameters:
  V: {unit: m^3, min: 0, doc: fluid volume}
  p0: {unit: Pa, default: 1 bar, min: 0, doc: initial absolute pressure}
variables:
  p: {unit: Pa, start: p0, nominal: 1e5, doc: absolute pressure in the volume}
equations:
  - {name: mass_balance, eq: "der(p) == fluid.dp_drho(p) / V * port.m_flow"}
  - {name: port_pressure, eq: "port.p == p"}
