schema_version: 1
component: PID
doc: >
  Proportional-integral-derivative controller with a filtered derivative,
  output limits and anti-windup by conditional integration (as control/PI and
  PUMP_MODEL.md section 10.1). The input is the control error e.
  The derivative term is derivative_gain s / (derivative_time_constant s + 1)
  applied to e, realised with the low-passed error: T_f d(filtered_error)/dt =
  e - filtered_error and derivative = derivative_gain (e -
  filtered_error) / T_f. unlimited = K_P e + K_I integral + derivative,
  output = clip(unlimited, lower_limit, upper_limit); the integral is frozen
  while the unlimited output is at or beyond a limit and K_I e pushes it
  further. Within the limits the response to a ramp e = a t that starts from
  filtered_error = 0 is K_P a t + K_I a t^2 / 2 + K_D a (1 - exp(-t/T_f)).
  Gains are numbers in SI units.
ports:
  input: {domain: input, doc: 'the control error e'}
  output: {domain: output, doc: 'the limited controller output'}
parameters:
  proportional_gain: {unit: 1, default: 1, doc: 'proportional gain K_P, SI units of output per SI unit of error'}
  integral_gain: {unit: 1/s, default: 1, doc: 'integral gain K_I, SI units of output per SI unit of error and second'}
  derivative_gain: {unit: s, default: 0, doc: 'derivative gain K_D, SI units of output per SI unit of error rate'}
  derivative_time_constant: {unit: s, default: 1e-3, min: 1e-12, doc: 'time constant T_f of the derivative filter (positive; the derivative is ideal for frequencies well below 1/(2 pi T_f))'}
  lower_limit: {unit: 1, default: -1, doc: 'lower output limit'}
  upper_limit: {unit: 1, default: 1, doc: 'upper output limit (>= lower_limit)'}
  initial_integral: {unit: s, default: 0, doc: 'integral of the error at the start, in SI units of error times seconds'}
  initial_error: {unit: 1, default: 0, doc: 'start value of the filtered error (equal to the error at time 0 avoids a derivative kick)'}
variables:
  integral: {unit: s, start: initial_integral, doc: 'time integral of the error, frozen while the output is limited and the error pushes further'}
  filtered_error: {unit: 1, start: initial_error, doc: 'error passed through the first-order filter 1/(T_f s + 1)'}
  derivative: {unit: 1, doc: 'filtered derivative term K_D (e - filtered_error) / T_f'}
  unlimited: {unit: 1, doc: 'controller output before the limits'}
equations:
  - {name: derivative_filter, eq: "derivative_time_constant * der(filtered_error) == input - filtered_error"}
  - {name: derivative_term, eq: "derivative == derivative_gain * (input - filtered_error) / derivative_time_constant"}
  - {name: unlimited_output, eq: "unlimited == proportional_gain * input + integral_gain * integral + derivative"}
  - name: conditional_integration
    eq: >-
      der(integral) == (0 if (unlimited >= upper_limit and integral_gain * input > 0)
      or (unlimited <= lower_limit and integral_gain * input < 0) else input)
  - {name: output_limits, eq: "output == clip(unlimited, lower_limit, upper_limit)"}
