schema_version: 1
component: PressureSensor
doc: >
  Ideal pressure transducer: draws no flow from the node it is connected to and
  puts the absolute pressure there on its signal output p [Pa]. Use it for
  the delivery pressure p_d = p_2M that the load-sensing controller reads
  (PUMP_MODEL.md sections 3 and 10.1). No dynamics, no offset.
extends: hydraulic/PartialOnePort
ports:
  p: {domain: output, unit: Pa, doc: 'absolute pressure at the port [Pa]'}
equations:
  - {name: no_flow, eq: "port.m_flow == 0"}
  - {name: measured_pressure, eq: "p == port.p"}
