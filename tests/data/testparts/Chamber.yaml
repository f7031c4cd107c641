schema_version: 1
component: Chamber
doc: >
  Test composite: a volume behind its own laminar orifice; the composite's
  own variable p is the pressure of the volume, so a flat name like
  pump.piston[3].p exists.
ports:
  port: {domain: hydraulic, doc: the outlet of the orifice}
parameters:
  V: {unit: m^3, min: 0, doc: chamber volume}
  p_start: {unit: Pa, default: 1 bar, doc: initial pressure}
  G: {unit: m^3/(s*Pa), default: 1e-11, doc: conductance of the outlet orifice}
variables:
  p: {unit: Pa, nominal: 1e5, doc: pressure in the chamber}
components:
  volume:  {type: hydraulic/Volume, V: V, p0: p_start}
  orifice: {type: hydraulic/LaminarOrifice, G: G}
nodes:
  inside: [volume.port, orifice.a]
  exit:   [orifice.b, port]
equations:
  - {name: chamber_pressure, eq: "p == volume.p"}
