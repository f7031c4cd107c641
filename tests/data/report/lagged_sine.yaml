schema_version: 1
circuit: lagged_sine
doc: A 225 Hz sine around 5 bar through a first-order lag of 1 ms.
components:
  source: {type: control/Sine, amplitude: 2e5, frequency: 225 Hz, offset: 5e5}
  lag:    {type: control/FirstOrder, time_constant: 1 ms, initial_output: 5e5}
  sink:   {type: control/SignalSink}
nodes:
  command: [source.output, lag.input]
  lagged:  [lag.output, sink.input]
simulation: {t_end: 0.1 s, rtol: 1e-9, atol: 1e-6, max_step: 20 us}
