schema_version: 1
circuit: control_anti_windup
doc: >
  Anti-windup of control/PI (conditional integration, PUMP_MODEL.md section
  10.1). The error is +1 until t = 1 s and -0.5 afterwards (a step of -1.5
  on an offset of 1). With K_P = 0.5, K_I = 2 and limits +-1 the output
  reaches +1 at t = 0.25 s (0.5 + 2 t = 1), where the integral freezes at
  0.25. After the error reverses the output is 0.5 (-0.5) + 2 (0.25 - 0.5
  (t - 1)) = 0.25 - (t - 1): it leaves the limit at once and crosses zero
  0.25 s after the reversal. Without anti-windup the integral would have
  wound up to 1 and the zero crossing would come 1.75 s after it.
components:
  error: {type: control/Step, offset: 1, height: -1.5, start_time: 1 s}
  controller: {type: control/PI, proportional_gain: 0.5, integral_gain: 2, lower_limit: -1, upper_limit: 1}
  sink: {type: control/SignalSink}
nodes:
  control_error: [error.output, controller.input]
  command: [controller.output, sink.input]
simulation: {t_end: 2 s, method: BDF, rtol: 1e-9, atol: 1e-10, max_step: 5 ms}
