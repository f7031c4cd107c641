schema_version: 1
component: PressureSource
doc: Ideal pressure source (a tank or supply) that holds its port at the absolute pressure p, whatever the flow.
extends: hydraulic/PartialOnePort
parameters:
  p: {unit: Pa, default: 1 bar, min: 0, doc: absolute pressure held at the port}
equations:
  - {name: imposed_pressure, eq: "port.p == p"}
