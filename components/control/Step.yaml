schema_version: 1
component: Step
doc: >
  Step signal source: output = offset before start_time and offset + height
  from start_time on (Modelica.Blocks.Sources.Step). The jump is a true
  discontinuity in time; hydronet has no event handling, so give the
  simulation a max_step well below the time scales that should resolve the
  jump, or the solver steps over it with a local error that it then has to
  correct. Values are numbers in the SI unit of the signal.
ports:
  output: {domain: output, doc: the step signal}
parameters:
  height: {unit: 1, default: 1, doc: 'size of the step, in the SI unit of the signal'}
  offset: {unit: 1, default: 0, doc: 'value before the step, in the SI unit of the signal'}
  start_time: {unit: s, default: 0, doc: 'time of the step; from this instant on the output is offset + height'}
equations:
  - {name: step_law, eq: "output == offset + (height if time >= start_time else 0)"}
