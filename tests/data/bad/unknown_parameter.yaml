schema_version: 1
circuit: unknown_parameter
components:
  chamber: {type: hydraulic/Volume, V: 1 L, p00: 3 bar}
  plug:    {type: hydraulic/Plug}
nodes:
  closed: [chamber.port, plug.port]
