schema_version: 1
circuit: control_load_sensing
doc: >
  The load-sensing controller of PUMP_MODEL.md section 10.1 with the gains of
  section 11.6 (K_P = 7.5e-9 1/Pa, K_I = 1.5e-7 1/(Pa s), margin 20 bar),
  open loop. p_LS = 130 bar; the delivery pressure is 170 bar until t = 5 s
  and 140 bar afterwards, so e_LS = +20 bar, then -10 bar. The integral term
  K_I I_LS = 0.3 t reaches its clip +1 at t = 3.33 s, where I_LS freezes at
  6.67e6 Pa s (anti-windup) and the command stays 0.015 + 1. After the
  pressure drops the integral term falls as 1 - 0.15 (t - 5) from the
  clip at once, and the command -0.0075 + 1 - 0.15 (t - 5) crosses zero
  6.617 s after the drop.
components:
  load_pressure: {type: control/Constant, value: 1.3e7}
  delivery_pressure: {type: control/Step, offset: 1.7e7, height: -3e6, start_time: 5 s}
  controller: {type: control/LoadSensingController}
  sink: {type: control/SignalSink}
nodes:
  p_LS: [load_pressure.output, controller.load_sensing_pressure]
  p_d: [delivery_pressure.output, controller.delivery_pressure]
  u_LS: [controller.command, sink.input]
simulation: {t_end: 14 s, method: BDF, rtol: 1e-9, atol: 1e-9, max_step: 20 ms}
