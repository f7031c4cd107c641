schema_version: 1
circuit: unconnected_port
components:
  chamber: {type: hydraulic/Volume, V: 1 L}
  orifice: {type: hydraulic/LaminarOrifice, G: 1e-11}
nodes:
  outlet: [chamber.port, orifice.a]
