schema_version: 1
circuit: below_minimum
components:
  plug:    {type: hydraulic/Plug}
  chamber: {type: hydraulic/Volume, V: -1 L}
nodes:
  closed: [chamber.port, plug.port]
