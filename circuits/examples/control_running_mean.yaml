schema_version: 1
circuit: control_running_mean
doc: >
  control/RunningMean of known signals. A 10 Hz sine of amplitude 0.5 about
  1 averaged over one period (window 0.1 s) gives exactly 1 once a full
  window lies after the start (the input is taken as 1 before t = 0); the
  8th-order Pade realisation leaves 7.1e-7 of the sine amplitude. The same
  sine averaged over half a period (window 0.05 s) gives
  1 + 0.5 [cos(w (t - T)) - cos(w t)] / (w T). A ramp 2 t averaged over
  0.2 s gives 2 (t - 0.1) for t >= 0.2 s.
components:
  sine: {type: control/Sine, amplitude: 0.5, frequency: 10 Hz, offset: 1}
  ramp: {type: control/Ramp, height: 20, duration: 10 s}
  period_mean: {type: control/RunningMean, window: 0.1 s, initial_value: 1}
  half_period_mean: {type: control/RunningMean, window: 0.05 s, initial_value: 1}
  ramp_mean: {type: control/RunningMean, window: 0.2 s, initial_value: 0}
  period_sink: {type: control/SignalSink}
  half_period_sink: {type: control/SignalSink}
  ramp_sink: {type: control/SignalSink}
nodes:
  sine_signal: [sine.output, period_mean.input, half_period_mean.input]
  ramp_signal: [ramp.output, ramp_mean.input]
  period_average: [period_mean.output, period_sink.input]
  half_period_average: [half_period_mean.output, half_period_sink.input]
  ramp_average: [ramp_mean.output, ramp_sink.input]
simulation: {t_end: 1 s, method: BDF, rtol: 1e-10, atol: 1e-12, max_step: 2 ms}
