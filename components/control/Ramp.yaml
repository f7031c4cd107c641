schema_version: 1
component: Ramp
doc: >
  Ramp signal source (Modelica.Blocks.Sources.Ramp): output = offset before
  start_time, rises linearly by height over duration, and stays at
  offset + height afterwards, output = offset + height clip((time -
  start_time)/duration, 0, 1). Continuous, with kinks at both ends of the
  ramp. Values are numbers in the SI unit of the signal.
ports:
  output: {domain: output, doc: the ramp signal}
parameters:
  height: {unit: 1, default: 1, doc: 'total rise of the ramp, in the SI unit of the signal'}
  duration: {unit: s, default: 1, min: 1e-12, doc: 'time the ramp takes to rise by height (positive)'}
  offset: {unit: 1, default: 0, doc: 'value before the ramp starts, in the SI unit of the signal'}
  start_time: {unit: s, default: 0, doc: 'time at which the ramp starts to rise'}
equations:
  - {name: ramp_law, eq: "output == offset + height * clip((time - start_time) / duration, 0, 1)"}
