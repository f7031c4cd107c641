schema_version: 1
circuit: misspelt_key
componets:
  chamber: {type: hydraulic/Volume, V: 1 L}
