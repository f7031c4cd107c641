schema_version: 1
circuit: unknown_port
components:
  chamber: {type: hydraulic/Volume, V: 1 L}
  plug:    {type: hydraulic/Plug}
nodes:
  closed: [chamber.prot, plug.port]
