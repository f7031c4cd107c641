schema_version: 1
circuit: broken_yaml
components:
  chamber: {type: hydraulic/Volume, V: 1 L
  plug: {type: hydraulic/Plug}
