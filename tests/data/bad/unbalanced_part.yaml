schema_version: 1
circuit: unbalanced_part
components:
  part: {type: parts/Unbalanced}
  plug: {type: hydraulic/Plug}
nodes:
  closed: [part.port, plug.port]
