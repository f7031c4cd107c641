schema_version: 1
circuit: A1_ideal_kinematic
extends: V1.yaml
doc: >
  Test-bench case A1 (b), "ideal-kinematic" variant, of PUMP_MODEL.md
  sections 10.3 and 14 (diagnostic for the ripple-reduction map): the V1
  pump and delivery line (1500 r/min, delivery hose V_2M 400 cm^3, load
  valve Omega_2M fixed at 10.9 mm^2) with the swash angle prescribed as the
  triangle alpha(t) = alpha_bar + Delta alpha (2/pi) asin(sin(N theta_sh +
  psi)), N = 9, theta_sh = omega t, the exact response of an ideal
  velocity-source actuator to a square-wave command, so that d alpha/dt =
  +-4 Delta alpha f_r (f_r = 225 Hz). The swash-plate dynamics (SwashPlate,
  actuator lever, actuator, bias spring), the servo valve and the
  load-sensing controller are removed; a control/ShaftSynchronousTriangleWave
  drives the pump's swash flange through a mechanical/rotational/PrescribedAngle.
  Run-time parameters: mean_swash_angle alpha_bar (the uncontrolled
  equilibrium, 12.7 deg in case V1), swash_oscillation_amplitude Delta alpha
  (scan 0.2, 0.35, 0.5, 1.1, 5 deg, section 14) and active_control_phase
  psi (scan 0-345 deg). The triangle runs from t = 0 (a switch would jump
  the prescribed angle); the reference run is Delta alpha = 0, the locked
  swash plate of section 13.5 step 4 (9.25 bar ptp and 1.71 bar fundamental
  in the prototype). Without the LS loop the mean p_d settles with the
  hose time constant V_2M / (B dQ/dp) of about 5 ms; evaluate the last 2
  revolutions of the 0.12 s run. Expected (section 13.4 prototype): best
  p_d ptp 5.48 bar (-41 %) with fundamental 0.82 bar (-52 %) at
  Delta alpha = 0.35 deg; Delta alpha = 5 deg multiplies the ptp by 7-15.
parameters:
  mean_swash_angle: {unit: rad, default: 12.7 deg, min: 0, max: 0.3128, doc: 'alpha_bar, mean of the prescribed swash angle: the uncontrolled equilibrium of case V1 (section 10.3: 12.7 deg); at most alpha_max = 17.92 deg = 0.3128 rad'}
  swash_oscillation_amplitude: {unit: rad, default: 0.35 deg, min: 0, max: 0.2217, doc: 'Delta alpha, half peak-to-peak of the triangle (section 10.3; 0.35 deg is the best of the section 13.4 prototype; 0 is the locked-swash reference); at most 12.7 deg = 0.2217 rad'}
  active_control_phase: {unit: rad, default: 0, doc: 'psi, phase of the triangle added to N theta_sh (sections 10.2, 10.3: scan 0-345 deg)'}
components:
  # removed with the swash and LS parts (section 10.3: swash and LS equations switched off)
  swash: null
  actuator_lever: null
  actuator: null
  bias_spring_seat: null
  bias_spring: null
  servo_valve: null
  delivery_pressure_sensor: null
  load_sensing_set_point: null
  load_sensing_controller: null
  command_saturation: null
  prescribed_swash_angle:
    type: control/ShaftSynchronousTriangleWave   # section 10.3 triangle
    offset: mean_swash_angle                     # alpha_bar (10.3)
    amplitude: swash_oscillation_amplitude       # Delta alpha (10.3)
    phase: active_control_phase                  # psi (10.2, 10.3)
    shaft_speed: 1500 rpm                        # n of case A1 (section 14), theta_sh = omega t (section 5)
    harmonic_order: 9                            # N pistons (11.2): f_r = 225 Hz (Eq. 18)
  swash_drive: {type: mechanical/rotational/PrescribedAngle}   # alpha = the triangle, any torque (10.3)
nodes:
  case: [case_drain.port, pump.case]                               # no servo-valve drain
  delivery: [pump.outlet, delivery_hose.port, load_valve.a]        # no servo-valve supply, no sensor
  swash_plate: [pump.swash, swash_drive.flange]
  prescribed_angle: [prescribed_swash_angle.output, swash_drive.angle]
  actuator_rod: null
  spring_seat: null
  actuator_line: null
  measured_delivery_pressure: null
  set_point: null
  load_sensing_command: null
  valve_command: null
simulation: {t_end: 0.12 s}   # hydraulic settling (~5 ms time constant) + the last 2 revolutions (0.08 s)
