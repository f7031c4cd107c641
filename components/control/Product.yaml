schema_version: 1
component: Product
doc: >
  Product of two signals: output = input_1 input_2 (Modelica.Blocks.Math.Product),
  for example a gain scheduled by a second signal or the amplitude
  modulation of a square wave.
ports:
  input_1: {domain: input, doc: first factor}
  input_2: {domain: input, doc: second factor}
  output: {domain: output, doc: 'input_1 times input_2'}
equations:
  - {name: product, eq: "output == input_1 * input_2"}
