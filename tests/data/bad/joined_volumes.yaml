schema_version: 1
circuit: joined_volumes
components:
  first:  {type: hydraulic/Volume, V: 1 L, p0: 10 bar}
  second: {type: hydraulic/Volume, V: 1 L, p0: 20 bar}
nodes:
  joined: [first.port, second.port]
