schema_version: 1
circuit: yaml_alias
components:
  chamber: &big {type: hydraulic/Volume, V: 1 L}
  other: *big
