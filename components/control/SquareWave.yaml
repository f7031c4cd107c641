schema_version: 1
component: SquareWave
doc: >
  Smoothed square wave of a given frequency: output = offset + amplitude
  tanh(sin(2 pi frequency time + phase) / smoothing). It is +amplitude (about
  the offset) while sin(2 pi f t + phase) > 0 and -amplitude while it is
  negative, so it changes sign at 2 pi f t + phase = k pi: rising at
  t = (2 k pi - phase)/(2 pi f), falling half a period later. This is the
  square wave S(x) = tanh(sin x / epsilon) of PUMP_MODEL.md section
  10.2 with x = 2 pi f t + phase; smoothing -> 0 gives sign(sin x). The
  smoothing keeps the output differentiable for the implicit solver: a
  transition takes about 4 smoothing / (2 pi f) (from -0.96 to +0.96 of the
  amplitude), and the plateau is amplitude tanh(1/smoothing) (the full
  amplitude to 1e-17 for the default 0.05, 0.96 of it for smoothing 0.5). For the shaft-locked command of the active ripple
  control use control/ShaftSynchronousSquareWave.
ports:
  output: {domain: output, doc: the square-wave signal}
parameters:
  amplitude: {unit: 1, default: 1, doc: 'half the peak-to-peak height, in the SI unit of the signal'}
  frequency: {unit: Hz, default: 1, min: 0, doc: 'frequency of the square wave (1/period)'}
  phase: {unit: rad, default: 0, doc: 'phase of the underlying sine at time 0 (give it in deg or rad)'}
  offset: {unit: 1, default: 0, doc: 'mean value, in the SI unit of the signal'}
  smoothing: {unit: 1, default: 0.05, min: 1e-6, max: 1, doc: 'smoothing epsilon of tanh(sin x / epsilon), section 10.2 (0.05); smaller is sharper and stiffer'}
equations:
  - name: square_wave_law
    eq: "output == offset + amplitude * tanh(sin(2 * pi * frequency * time + phase) / smoothing)"
