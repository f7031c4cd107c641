schema_version: 1
circuit: control_pi
doc: >
  Two PI controllers within their limits. One sees the error ramp e = 0.5 t
  for 1 s (then held at 0.5): its output is 2 (0.5 t) + 5 (0.5 t^2 / 2)
  during the ramp. The other sees an error step of 0.3 at t = 0: its output
  jumps to 2 (0.3) and then rises as 5 (0.3) t. Limits of +-100 are never
  reached.
components:
  error_ramp: {type: control/Ramp, height: 0.5, duration: 1 s}
  error_step: {type: control/Step, height: 0.3, start_time: 0 s}
  pi_ramp: {type: control/PI, proportional_gain: 2, integral_gain: 5, lower_limit: -100, upper_limit: 100}
  pi_step: {type: control/PI, proportional_gain: 2, integral_gain: 5, lower_limit: -100, upper_limit: 100}
  ramp_sink: {type: control/SignalSink}
  step_sink: {type: control/SignalSink}
nodes:
  ramp_error: [error_ramp.output, pi_ramp.input]
  step_error: [error_step.output, pi_step.input]
  ramp_command: [pi_ramp.output, ramp_sink.input]
  step_command: [pi_step.output, step_sink.input]
simulation: {t_end: 1.5 s, method: BDF, rtol: 1e-9, atol: 1e-10, max_step: 10 ms}
