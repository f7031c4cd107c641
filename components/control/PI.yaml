schema_version: 1
component: PI
doc: >
  Proportional-integral controller with output limits and anti-windup by
  conditional integration, the scheme of PUMP_MODEL.md section 10.1
  applied to the whole output. The input is the control error e; unlimited =
  proportional_gain e + integral_gain integral, output = clip(unlimited,
  lower_limit, upper_limit), d(integral)/dt = e, except that the integral is
  frozen (d(integral)/dt = 0) while the unlimited output is at or beyond a
  limit and the error pushes it further (integral_gain e > 0 at the upper
  limit, < 0 at the lower one). The integral therefore never winds up beyond
  the value that just reaches the limit, and the output leaves the limit as
  soon as the error changes sign. Within the limits the response to a ramp
  e = a t is output = proportional_gain a t + integral_gain a t^2 / 2.
  Gains are numbers in SI units (output per input, output per input-second).
  The switch of d(integral)/dt is a discontinuity of the right-hand side; the
  implicit solver locates it by step-size control. For the load-sensing
  controller, which clips only the integral term, use
  control/LoadSensingController.
ports:
  input: {domain: input, doc: 'the control error e (set-point minus measurement, or the reverse for a reverse-acting loop)'}
  output: {domain: output, doc: 'the limited controller output'}
parameters:
  proportional_gain: {unit: 1, default: 1, doc: 'proportional gain K_P, SI units of output per SI unit of error'}
  integral_gain: {unit: 1/s, default: 1, doc: 'integral gain K_I, SI units of output per SI unit of error and second'}
  lower_limit: {unit: 1, default: -1, doc: 'lower output limit (the normalised valve command: -1)'}
  upper_limit: {unit: 1, default: 1, doc: 'upper output limit (>= lower_limit; the normalised valve command: +1)'}
  initial_integral: {unit: s, default: 0, doc: 'integral of the error at the start of the simulation, in SI units of error times seconds'}
variables:
  integral: {unit: s, start: initial_integral, doc: 'time integral of the error, frozen while the output is limited and the error pushes further'}
  unlimited: {unit: 1, doc: 'controller output before the limits, K_P e + K_I integral'}
equations:
  - {name: unlimited_output, eq: "unlimited == proportional_gain * input + integral_gain * integral"}
  - name: conditional_integration
    eq: >-
      der(integral) == (0 if (unlimited >= upper_limit and integral_gain * input > 0)
      or (unlimited <= lower_limit and integral_gain * input < 0) else input)
  - {name: output_limits, eq: "output == clip(unlimited, lower_limit, upper_limit)"}
