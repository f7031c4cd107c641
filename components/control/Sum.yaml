schema_version: 1
component: Sum
doc: >
  Weighted sum of two signals: output = gain_1 input_1 + gain_2 input_2
  (Modelica.Blocks.Math.Add). With the default gains +1, +1 it adds the
  load-sensing and the active-control commands, u_LS + u_AC, of
  PUMP_MODEL.md section 10.1; a gain of -1 subtracts.
ports:
  input_1: {domain: input, doc: first signal}
  input_2: {domain: input, doc: second signal}
  output: {domain: output, doc: 'gain_1 input_1 + gain_2 input_2'}
parameters:
  gain_1: {unit: 1, default: 1, doc: 'weight (and sign) of input_1'}
  gain_2: {unit: 1, default: 1, doc: 'weight (and sign) of input_2'}
equations:
  - {name: weighted_sum, eq: "output == gain_1 * input_1 + gain_2 * input_2"}
