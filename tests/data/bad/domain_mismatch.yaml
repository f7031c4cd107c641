schema_version: 1
circuit: domain_mismatch
components:
  chamber: {type: hydraulic/Volume, V: 1 L}
  wall:    {type: mechanical/translational/Fixed}
nodes:
  mixed: [chamber.port, wall.flange]
