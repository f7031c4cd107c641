schema_version: 1
component: ShaftSynchronousTriangleWave
doc: >
  Shaft-synchronous triangle wave, the prescribed swash angle of the
  ideal-kinematic case of PUMP_MODEL.md section 10.3: output = offset +
  amplitude (2/pi) asin(sin(N theta + psi)) with the shaft angle theta =
  shaft_speed time + start_angle (constant speed, theta_sh = omega t of
  section 5). It is the exact response of an ideal velocity-source actuator
  (swash rate proportional to the command) to a square-wave command
  sign(cos(N theta + psi)), which is the control/ShaftSynchronousSquareWave
  of section 10.2 with phase psi + 90 deg: it rises where cos(N theta + psi)
  > 0 and falls where it is negative, with
  the constant slopes d(output)/dt = +-(2/pi) amplitude N omega = +-4
  amplitude f_r (f_r = N n / 60, seed Eq. 18; 225 Hz for 9 pistons at 1500
  r/min). It crosses the offset upwards where N theta + psi = 2 k pi, peaks
  at offset + amplitude where N theta + psi = pi/2 + 2 k pi and has its
  troughs at offset - amplitude half a period later. The closed form with
  asin(sin x) has a 0/0 derivative at the corners (and loses its precision
  near them), so the block writes the same triangle as (2/pi) atan2(sin x,
  |cos x|), whose time derivative, (2/pi) sign(cos x) dx/dt / (sin^2 x +
  cos^2 x), is needed when it drives a rotational/PrescribedAngle (which is
  differentiated by index reduction) and is the exact +-4 amplitude f_r
  everywhere; the second derivative is 0 except at the corners, where the
  true one is a Dirac impulse that hydronet drops, so do not use it to drive
  an inertia whose reaction torque matters. For the ideal-kinematic swash:
  offset = the uncontrolled equilibrium angle alpha_bar (12.7 deg in case
  V1), amplitude = the swash oscillation Delta alpha, both in rad.
ports:
  output: {domain: output, doc: 'the triangle wave, in the SI unit of offset and amplitude (rad for a swash angle)'}
parameters:
  amplitude: {unit: 1, default: 0, doc: 'half the peak-to-peak height (Delta alpha of section 10.3, in rad for a swash angle), in the SI unit of the signal'}
  offset: {unit: 1, default: 0, doc: 'mean value (alpha_bar of section 10.3, in rad for a swash angle), in the SI unit of the signal'}
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'constant shaft speed omega, theta = omega time + start_angle (give it in rpm)'}
  harmonic_order: {unit: 1, default: 9, min: 1, doc: 'N, the number of triangle periods per shaft revolution (the number of pistons)'}
  phase: {unit: rad, default: 0, doc: 'phase psi added to N theta (give it in deg or rad), sections 10.2 and 10.3'}
  start_angle: {unit: rad, default: 0, doc: 'shaft angle theta at time 0'}
equations:
  - name: shaft_synchronous_triangle_wave
    eq: >-
      output == offset + amplitude * 2 / pi
      * atan2(sin(harmonic_order * (shaft_speed * time + start_angle) + phase),
              abs(cos(harmonic_order * (shaft_speed * time + start_angle) + phase)))
