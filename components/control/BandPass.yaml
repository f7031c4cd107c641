schema_version: 1
component: BandPass
doc: >
  Second-order band-pass filter with centre frequency f_c and quality factor
  Q (the band-pass around f_r, Q about 2, of the closed-loop active-control
  variant of PUMP_MODEL.md section 10.2). Transfer function
  H(s) = gain (w_c/Q) s / (s^2 + (w_c/Q) s + w_c^2), w_c = 2 pi f_c: gain and
  zero phase at f_c, |H| = gain / sqrt(1 + Q^2 (f/f_c - f_c/f)^2) elsewhere,
  -3 dB bandwidth f_c / Q. Realised without differentiating the input, with
  the state integral = the time integral of the output:
  d(filtered)/dt = (w_c/Q)(gain input - filtered) - w_c^2 integral,
  d(integral)/dt = filtered (dividing s^2 Y + (w_c/Q) s Y + w_c^2 Y =
  gain (w_c/Q) s U by s).
ports:
  input: {domain: input, doc: the signal to filter}
  output: {domain: output, doc: the band-pass filtered signal}
parameters:
  centre_frequency: {unit: Hz, default: 225 Hz, min: 1e-9, doc: 'centre frequency f_c (section 10.2: the ripple fundamental f_r)'}
  quality_factor: {unit: 1, default: 2, min: 1e-6, doc: 'quality factor Q = f_c / (-3 dB bandwidth), section 10.2: about 2'}
  gain: {unit: 1, default: 1, doc: 'gain at the centre frequency, SI units of output per SI unit of input'}
variables:
  filtered: {unit: 1, start: 0, doc: 'the filtered signal, equal to the output'}
  integral: {unit: s, start: 0, doc: 'time integral of the filtered signal (second state of the filter)'}
equations:
  - name: band_pass_dynamics
    eq: >-
      der(filtered) == 2 * pi * centre_frequency / quality_factor * (gain * input - filtered)
      - (2 * pi * centre_frequency)**2 * integral
  - {name: integral_of_output, eq: "der(integral) == filtered"}
  - {name: output_value, eq: "output == filtered"}
