schema_version: 1
circuit: control_first_order
doc: >
  Step response of a first-order lag: a step of height 2 at t = 0.1 s drives
  control/FirstOrder (gain 1.5, time constant 0.2 s, starting at 0). The
  closed form is lag.output = 3 (1 - exp(-(t - 0.1)/0.2)) after the step and
  0 before it: 63.2 % of the final 3 at t = 0.3 s.
components:
  step: {type: control/Step, height: 2, start_time: 0.1 s}
  lag:  {type: control/FirstOrder, gain: 1.5, time_constant: 0.2 s}
  sink: {type: control/SignalSink}
nodes:
  command: [step.output, lag.input]
  response: [lag.output, sink.input]
simulation: {t_end: 1.5 s, method: BDF, rtol: 1e-8, atol: 1e-10, max_step: 10 ms, output_interval: 1 ms}
