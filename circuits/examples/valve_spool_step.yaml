schema_version: 1
circuit: valve_spool_step
doc: >
  Step response of the servo-valve spool of PUMP_MODEL.md section 9 with the
  values of section 11.6 (f_n = 150 Hz, zeta = 0.7, x_max = 1.3 mm): a command
  step to u = 0.5 at t = 0 from rest. The second-order closed form peaks at
  t_p = pi / (w_n sqrt(1 - zeta^2)) = 4.67 ms with the overshoot
  M_p = exp(-zeta pi / sqrt(1 - zeta^2)) = 4.6 %, i.e. at 0.68 mm. The ideal
  spool (valves/SpoolIdeal, section 10.3) follows at once: 0.65 mm.
components:
  command: {type: control/Step, height: 0.5, start_time: 0 s}
  spool: {type: valves/Spool, natural_frequency: 150 Hz, damping_ratio: 0.7, max_stroke: 1.3 mm}
  ideal_spool: {type: valves/SpoolIdeal, max_stroke: 1.3 mm}
  spool_sink: {type: control/SignalSink}
  ideal_sink: {type: control/SignalSink}
nodes:
  u: [command.output, spool.command, ideal_spool.command]
  position: [spool.position, spool_sink.input]
  ideal_position: [ideal_spool.position, ideal_sink.input]
simulation: {t_end: 20 ms, method: BDF, rtol: 1e-10, atol: 1e-8, output_interval: 2 us}
