schema_version: 1
circuit: control_square_wave
doc: >
  The two square-wave sources side by side. control/SquareWave at 50 Hz,
  amplitude 2 about an offset of 0.5, phase 30 deg: it rises through the
  offset at t = (k - 30/360) / 50 s, period 20 ms. control/ShaftSynchronousSquareWave,
  the active-control command of PUMP_MODEL.md section 10.2, for 9 pistons at
  1500 r/min with psi = 45 deg and U_AC = 0.5: f_r = 9 x 1500 / 60 = 225 Hz
  (seed Eq. 18), rising through zero where 9 theta + 45 deg = k 360 deg.
components:
  wave: {type: control/SquareWave, frequency: 50 Hz, amplitude: 2, offset: 0.5, phase: 30 deg}
  active_command: {type: control/ShaftSynchronousSquareWave, shaft_speed: 1500 rpm, harmonic_order: 9, phase: 45 deg, amplitude: 0.5}
  wave_sink: {type: control/SignalSink}
  command_sink: {type: control/SignalSink}
nodes:
  wave_signal: [wave.output, wave_sink.input]
  command_signal: [active_command.output, command_sink.input]
simulation: {t_end: 60 ms, method: BDF, output_interval: 5 us}
