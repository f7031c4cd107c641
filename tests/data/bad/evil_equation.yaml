schema_version: 1
circuit: evil_equation
components:
  part: {type: parts/Evil}
  plug: {type: hydraulic/Plug}
nodes:
  closed: [part.port, plug.port]
