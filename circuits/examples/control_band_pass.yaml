schema_version: 1
circuit: control_band_pass
doc: >
  control/BandPass tuned to the ripple fundamental f_r = 225 Hz with Q = 2
  (PUMP_MODEL.md section 10.2), fed with unit sines at f_r and at f_r / 2.
  In steady state the first passes with gain 1 and zero phase, the second
  with |H| = 1 / sqrt(1 + Q^2 (1/2 - 2)^2) = 0.316 and phase +71.6 deg
  (atan(Q (f_c/f - f/f_c))). Transients decay as exp(-pi f_c t / Q), by
  e^-10 in 28 ms.
components:
  at_centre: {type: control/Sine, amplitude: 1, frequency: 225 Hz}
  below_centre: {type: control/Sine, amplitude: 1, frequency: 112.5 Hz}
  filter_centre: {type: control/BandPass, centre_frequency: 225 Hz, quality_factor: 2}
  filter_below: {type: control/BandPass, centre_frequency: 225 Hz, quality_factor: 2}
  centre_sink: {type: control/SignalSink}
  below_sink: {type: control/SignalSink}
nodes:
  centre_input: [at_centre.output, filter_centre.input]
  below_input: [below_centre.output, filter_below.input]
  centre_output: [filter_centre.output, centre_sink.input]
  below_output: [filter_below.output, below_sink.input]
simulation: {t_end: 80 ms, method: BDF, rtol: 1e-9, atol: 1e-11, max_step: 0.1 ms}
