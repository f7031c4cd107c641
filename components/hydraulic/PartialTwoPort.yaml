schema_version: 1
component: PartialTwoPort
partial: true
doc: >
  Two hydraulic ports a and b with no storage between them: the mass flow
  m_flow from a to b enters at a and leaves at b, and dp = a.p - b.p.
ports:
  a: {domain: hydraulic, doc: inlet side (m_flow > 0 flows from a to b)}
  b: {domain: hydraulic, doc: outlet side}
variables:
  m_flow: {unit: kg/s, doc: mass flow from a to b}
  dp: {unit: Pa, nominal: 1e5, doc: pressure drop a.p - b.p}
equations:
  - {name: flow_in_at_a, eq: "a.m_flow == m_flow"}
  - {name: no_storage, eq: "a.m_flow + b.m_flow == 0"}
  - {name: pressure_drop, eq: "dp == a.p - b.p"}
