schema_version: 1
circuit: control_time_table
doc: >
  A load-orifice opening schedule from a table (23 % -> 48 % -> 23 %, the
  step test of PUMP_MODEL.md section 14 S1 written as 5 ms ramps), repeated
  every 0.5 s, lagged by a 2 ms first-order filter.
components:
  schedule:
    type: control/TimeTable
    start_time: 0.1 s
    period: 0.5 s
    profile: [[0 s, 0.23], [5 ms, 0.48], [250 ms, 0.48], [255 ms, 0.23], [500 ms, 0.23]]
  lag:  {type: control/FirstOrder, time_constant: 2 ms, initial_output: 0.23}
  sink: {type: control/SignalSink}
nodes:
  opening: [schedule.output, lag.input]
  filtered: [lag.output, sink.input]
simulation: {t_end: 1.2 s, rtol: 1e-9, atol: 1e-9, max_step: 1 ms, output_interval: 0.5 ms}
