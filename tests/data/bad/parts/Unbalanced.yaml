schema_version: 1
component: Unbalanced
doc: A volume that forgot to relate its port pressure to its own (one equation short).
ports: {port: hydraulic}
parameters:
  V: {unit: m^3, default: 1e-3, doc: volume}
variables:
  p: {unit: Pa, start: 1e5, doc: pressure}
equations:
  - {name: mass_balance, eq: "der(p) == fluid.dp_drho(p) / V * port.m_flow"}
