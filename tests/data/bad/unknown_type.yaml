schema_version: 1
circuit: unknown_type
components:
  chamber: {type: hydraulic/Volumee, V: 1 L}
  plug:    {type: hydraulic/Plug}
nodes:
  closed: [chamber.port, plug.port]
