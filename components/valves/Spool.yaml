schema_version: 1
component: Spool
doc: >
  Servo-valve spool actuated by an ideal solenoid, the second-order system of
  PUMP_MODEL.md section 9: the solenoid force k_sv x_max u drives a
  mass-spring-damper spool, d^2 s/dt^2 = w_n^2 (x_max u - s) - 2 zeta w_n ds/dt,
  w_n = 2 pi f_n, with the normalised command u in [-1, 1] (u > 0 opens P->A
  and destrokes the pump). The spool position s is a state and is not
  limited; the position output, which the metering edges use, is s clipped
  to +-x_max (the mechanical stops act where the areas are evaluated,
  section 9). A step of the command from rest gives the classical response
  with overshoot exp(-zeta pi / sqrt(1 - zeta^2)) at the peak time
  pi / (w_n sqrt(1 - zeta^2)) (4.6 % at 4.67 ms for the defaults 150 Hz,
  zeta = 0.7). With ideal = 1 the spool is the ideal servo valve of sections
  9 and 10.3: the output is clip(x_max u, -x_max, x_max) algebraically and
  the spool states are frozen at their start values (for a valve that is
  always ideal, valves/SpoolIdeal has no states at all). Defaults from
  section 11.6.
ports:
  command: {domain: input, unit: 1, doc: 'normalised command u (+1 full P->A opening, -1 full A->T opening)'}
  position: {domain: output, unit: m, doc: 'spool position seen by the metering edges, clipped to +-max_stroke'}
parameters:
  natural_frequency: {unit: Hz, default: 150 Hz, min: 1e-6, doc: 'undamped natural frequency f_n of the spool (section 11.6: 150 Hz)'}
  damping_ratio: {unit: 1, default: 0.7, min: 0, doc: 'damping ratio zeta of the spool (section 11.6: 0.7)'}
  max_stroke: {unit: m, default: 1.3 mm, min: 1e-12, doc: 'stroke x_max at full command, and the mechanical stop (section 11.6: 1.3 mm)'}
  ideal: {unit: 1, default: 0, min: 0, max: 1, doc: '1 for the ideal servo valve of section 10.3 (position = x_max u, states frozen), 0 for the second-order spool'}
  start_position: {unit: m, default: 0, doc: 'spool position at the start (section 10.5: 0)'}
variables:
  s: {unit: m, start: start_position, nominal: 1e-3, doc: 'spool position from centre, not limited (positive opens P->A)'}
  v: {unit: m/s, start: 0, nominal: 1, doc: 'spool velocity ds/dt'}
equations:
  - {name: spool_kinematics, eq: "der(s) == (0 if ideal > 0.5 else v)"}
  - name: spool_second_order
    eq: >-
      der(v) == (0 if ideal > 0.5 else (2 * pi * natural_frequency)**2 * (max_stroke * command - s)
      - 2 * damping_ratio * 2 * pi * natural_frequency * v)
  - name: clipped_position
    eq: "position == clip(max_stroke * command if ideal > 0.5 else s, -max_stroke, max_stroke)"
