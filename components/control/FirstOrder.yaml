schema_version: 1
component: FirstOrder
doc: >
  First-order lag (Modelica.Blocks.Continuous.FirstOrder), transfer function
  gain / (time_constant s + 1): time_constant d(lagged)/dt = gain input -
  lagged, output = lagged. Its response to a step of height h applied at t0
  from the rest value initial_output is lagged = gain h + (initial_output -
  gain h) exp(-(t - t0)/time_constant).
ports:
  input: {domain: input, doc: the signal to lag}
  output: {domain: output, doc: the lagged signal}
parameters:
  gain: {unit: 1, default: 1, doc: 'static gain, SI units of output per SI unit of input'}
  time_constant: {unit: s, default: 1, min: 1e-12, doc: 'time constant T of the lag (positive)'}
  initial_output: {unit: 1, default: 0, doc: 'output at the start of the simulation'}
variables:
  lagged: {unit: 1, start: initial_output, doc: 'the state of the lag, equal to the output'}
equations:
  - {name: first_order_lag, eq: "time_constant * der(lagged) == gain * input - lagged"}
  - {name: output_value, eq: "output == lagged"}
