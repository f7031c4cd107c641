schema_version: 1
component: Sine
doc: >
  Sinusoidal signal source: output = offset + amplitude sin(2 pi frequency
  time + phase), for all time (there is no start time: the phase fixes where
  the wave is at time 0). Values are numbers in the SI unit of the signal.
ports:
  output: {domain: output, doc: the sine signal}
parameters:
  amplitude: {unit: 1, default: 1, doc: 'amplitude of the sine, in the SI unit of the signal'}
  frequency: {unit: Hz, default: 1, min: 0, doc: 'frequency of the sine'}
  phase: {unit: rad, default: 0, doc: 'phase at time 0 (give it in deg or rad)'}
  offset: {unit: 1, default: 0, doc: 'mean value, in the SI unit of the signal'}
equations:
  - {name: sine_law, eq: "output == offset + amplitude * sin(2 * pi * frequency * time + phase)"}
