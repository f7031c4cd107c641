schema_version: 1
component: Feedback
doc: >
  Comparison point of a feedback loop: output = input - feedback
  (Modelica.Blocks.Math.Feedback), the control error of a set-point input and
  a measured feedback signal.
ports:
  input: {domain: input, doc: 'the reference (set-point) signal'}
  feedback: {domain: input, doc: 'the measured signal that is subtracted'}
  output: {domain: output, doc: 'the error input - feedback'}
equations:
  - {name: control_error, eq: "output == input - feedback"}
