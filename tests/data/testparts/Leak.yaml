schema_version: 1
component: Leak
doc: Test composite, one level down inside Pump, that drains its port to a tank through an orifice.
ports:
  inlet: {domain: hydraulic, doc: where the leak starts}
parameters:
  G: {unit: m^3/(s*Pa), default: 1e-12, doc: leakage conductance}
components:
  gap:  {type: hydraulic/LaminarOrifice, G: G}
  sink: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  entry: [inlet, gap.a]
  drain: [gap.b, sink.port]
