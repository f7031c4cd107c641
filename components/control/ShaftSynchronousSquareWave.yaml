schema_version: 1
component: ShaftSynchronousSquareWave
doc: >
  The shaft-synchronous square-wave command of the active ripple control,
  PUMP_MODEL.md section 10.2: u_AC = offset + U_AC S(N theta + psi)
  with S(x) = tanh(sin x / epsilon) and the shaft angle theta = shaft_speed
  time + start_angle (constant speed). Locked to the shaft, it runs exactly at
  the fundamental ripple frequency f_r = N n / 60 (seed Eq. 18; N pistons,
  n in r/min), 225 Hz for 9 pistons at 1500 r/min. u_AC > 0 means destroke
  (section 9). The phase psi is the one scanned over 0-360 deg in section
  10.2; the output changes sign upwards where N theta + psi = 2 k pi.
  U_AC is the amplitude of the normalised valve command (default 0.5, keep it
  at or below 0.7 so the load-sensing term keeps authority, section 10.2).
ports:
  output: {domain: output, doc: 'the normalised valve command u_AC'}
parameters:
  amplitude: {unit: 1, default: 0.5, doc: 'amplitude U_AC of the command (section 10.2 and 11.6: 0.5)'}
  shaft_speed: {unit: rad/s, default: 1500 rpm, doc: 'constant shaft speed omega, theta = omega time + start_angle (give it in rpm)'}
  harmonic_order: {unit: 1, default: 9, min: 1, doc: 'N, the number of square-wave periods per shaft revolution (the number of pistons)'}
  phase: {unit: rad, default: 0, doc: 'phase psi added to N theta (give it in deg or rad), section 10.2'}
  start_angle: {unit: rad, default: 0, doc: 'shaft angle theta at time 0'}
  smoothing: {unit: 1, default: 0.05, min: 1e-6, max: 1, doc: 'smoothing epsilon of S(x) = tanh(sin x / epsilon), section 10.2 (0.05)'}
  offset: {unit: 1, default: 0, doc: 'constant added to the command (normally 0)'}
equations:
  - name: shaft_synchronous_square_wave
    eq: >-
      output == offset + amplitude
      * tanh(sin(harmonic_order * (shaft_speed * time + start_angle) + phase) / smoothing)
