schema_version: 1
circuit: injection
doc: A stranger's circuit trying to run code through a parameter value.
components:
  chamber: {type: hydraulic/Volume, V: 1 L}
  orifice:
    type: hydraulic/LaminarOrifice
    G: "__import__('os').system('echo pwned')"
  tank:    {type: hydraulic/PressureSource}
nodes:
  outlet: [chamber.port, orifice.a]
  drain:  [orifice.b, tank.port]
