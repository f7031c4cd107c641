schema_version: 1
circuit: control_blocks
doc: >
  The algebraic signal blocks on two known signals, a = 0.2 + 1.5 sin(2 pi 3 t)
  (control/Sine) and b = 0.7 (control/Constant): gain 2.5 a; the sum
  a - 3 b (control/Sum with gains +1, -3); the error a - b (control/Feedback);
  the product a b (control/Product); and a clip to [-0.5, 1] of the
  product (control/Saturation, active on both sides: a b swings between
  -0.91 and 1.19).
components:
  signal_a: {type: control/Sine, amplitude: 1.5, frequency: 3 Hz, offset: 0.2}
  signal_b: {type: control/Constant, value: 0.7}
  gain: {type: control/Gain, gain: 2.5}
  weighted_sum: {type: control/Sum, gain_1: 1, gain_2: -3}
  error: {type: control/Feedback}
  product: {type: control/Product}
  limiter: {type: control/Saturation, lower_limit: -0.5, upper_limit: 1}
  gain_sink: {type: control/SignalSink}
  sum_sink: {type: control/SignalSink}
  error_sink: {type: control/SignalSink}
  limiter_sink: {type: control/SignalSink}
nodes:
  a: [signal_a.output, gain.input, weighted_sum.input_1, error.input, product.input_1]
  b: [signal_b.output, weighted_sum.input_2, error.feedback, product.input_2]
  gained: [gain.output, gain_sink.input]
  summed: [weighted_sum.output, sum_sink.input]
  compared: [error.output, error_sink.input]
  multiplied: [product.output, limiter.input]
  limited: [limiter.output, limiter_sink.input]
simulation: {t_end: 1 s, method: BDF, output_interval: 1 ms}
