schema_version: 1
component: Gain
doc: >
  Proportional block: output = gain input. The gain is a plain number in SI
  units of output per unit of input (for example 1e-7 to turn a pressure in Pa
  into a command of 1 per 100 bar).
ports:
  input: {domain: input, doc: the signal multiplied by the gain}
  output: {domain: output, doc: gain times the input}
parameters:
  gain: {unit: 1, default: 1, doc: 'gain, SI units of output per SI unit of input'}
equations:
  - {name: proportional_law, eq: "output == gain * input"}
