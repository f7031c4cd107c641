schema_version: 1
component: MassBalanceVolume
doc: >
  Test part: the fixed Volume written in conservative form, d(rho(p) V)/dt =
  port.m_flow, so that der() of an expression is expanded by the chain rule
  (rho'(p) V der(p) = m_flow).
extends: hydraulic/PartialOnePort
parameters:
  V: {unit: m^3, min: 0, doc: fluid volume}
  p0: {unit: Pa, default: 1 bar, doc: initial absolute pressure}
variables:
  p: {unit: Pa, start: p0, nominal: 1e5, doc: absolute pressure}
equations:
  - {name: conservative_mass_balance, eq: "der(fluid.rho(p) * V) == port.m_flow"}
  - {name: port_pressure, eq: "port.p == p"}
