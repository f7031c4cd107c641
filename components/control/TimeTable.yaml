schema_version: 1
component: TimeTable
doc: >
  Signal source read from a table of values against time (a test profile, a
  measured load cycle, a valve opening schedule): output = interp(profile,
  time - start_time) + offset, linear between the points and holding the
  first and last value outside them. With period > 0 the profile repeats with
  that period (a duty cycle). Values are numbers in the SI unit of the signal.
ports:
  output: {domain: output, doc: the tabulated signal}
parameters:
  start_time: {unit: s, default: 0, doc: 'time at which the profile starts (its first column is relative to this)'}
  period: {unit: s, default: 0, min: 0, doc: 'repeat period of the profile; 0 holds the last value for ever'}
  offset: {unit: 1, default: 0, doc: 'added to the tabulated value, in the SI unit of the signal'}
tables:
  profile:
    unit: [s, 1]
    doc: signal value against time since start_time; the default is a ramp from 0 to 1 over 1 s
    points:
      - [0 s, 0]
      - [1 s, 1]
equations:
  - name: tabulated_signal
    eq: >-
      output == (interp_periodic(profile, time - start_time, period) if period > 0
      else interp(profile, time - start_time)) + offset
