schema_version: 1
circuit: wrong_unit
components:
  chamber: {type: hydraulic/Volume, V: 100 bar}
  plug:    {type: hydraulic/Plug}
nodes:
  closed: [chamber.port, plug.port]
