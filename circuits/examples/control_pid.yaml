schema_version: 1
circuit: control_pid
doc: >
  control/PID within its limits on the error ramp e = 3 t: with K_P = 1.5,
  K_I = 4, K_D = 0.2 s and a derivative filter of 10 ms the output is
  1.5 (3 t) + 4 (3 t^2 / 2) + 0.2 (3) (1 - exp(-t / 0.01)).
components:
  error: {type: control/Ramp, height: 3, duration: 1 s}
  controller: {type: control/PID, proportional_gain: 1.5, integral_gain: 4, derivative_gain: 0.2 s, derivative_time_constant: 10 ms, lower_limit: -100, upper_limit: 100}
  sink: {type: control/SignalSink}
nodes:
  control_error: [error.output, controller.input]
  command: [controller.output, sink.input]
simulation: {t_end: 1 s, method: BDF, rtol: 1e-9, atol: 1e-10, max_step: 2 ms}
