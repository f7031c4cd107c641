schema_version: 1
component: SwashPlate
doc: >
  The movable swash plate of the axial piston pump, PUMP_MODEL.md sections 6
  and 7 (seed Eq. 12, 16, 17): a mechanical/rotational/InertiaWithKarnoppFriction
  (moment of inertia J of the plate, retainer and hold-down, with the
  Karnopp stick-slip friction T_a of the cradle bearing, section 7), the
  inertia of the `pistons` pistons reflected onto it (one
  pumps/SwashPlatePistonInertia per piston, M_p g_i^2 d2alpha/dt2, so that
  the body moves with J_eff = J + M_p sum g_i^2 of A10), the constant
  cylinder-block spring torque T_k = F_k e (mechanical/rotational/ConstantTorque,
  A12; positive, towards larger alpha) and the elastic end stops at
  alpha = 0 and alpha = alpha_max (mechanical/rotational/EndStop against a
  rotational/Fixed housing). Its flange, at the swash angle alpha
  (plate.phi), takes the piston torques (the pump's swash port) and the
  actuator and bias-spring torques (through a rotational/TangentLever).
  Defaults are the section 11.2 and 11.5 values.
ports:
  flange: {domain: rotational, doc: 'the swash plate, at the swash angle alpha'}
parameters:
  pistons: {unit: 1, default: 9, min: 1, max: 64, doc: 'number of pistons N (section 11.2)'}
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'shaft speed omega (section 0)'}
  pitch_radius: {unit: m, default: 42 mm, min: 0, doc: 'R (section 11.2)'}
  eccentricity: {unit: m, default: 6 mm, doc: 'e, pivot eccentricity (section 11.2)'}
  ball_plane_offset: {unit: m, default: 10 mm, doc: 'a, pivot-to-ball-plane distance (section 11.2)'}
  piston_mass: {unit: kg, default: 0.12, min: 0, doc: 'M_p (section 11.2); 0 for the ideal-dynamic case (section 10.3)'}
  max_swash_angle: {unit: rad, default: 17.92 deg, min: 0, max: 1.5, doc: 'alpha_max, the upper end stop (section 11.2)'}
  J: {unit: kg*m^2, default: 0.008, min: 1e-12, doc: 'moment of inertia of the plate without the pistons (section 11.5; 1e-4 for the ideal-dynamic case)'}
  block_spring_force: {unit: N, default: 2000, min: 0, doc: 'F_k, cylinder-block spring preload (section 11.5); T_k = F_k e'}
  tau_static: {unit: N*m, default: 30, min: 0, doc: 'T_s,max, static friction torque (section 11.5)'}
  tau_coulomb: {unit: N*m, default: 20, min: 0, doc: 'T_c, Coulomb friction torque (section 11.5)'}
  stribeck_decay: {unit: s/rad, default: 10, min: 0, doc: 'c_v, Stribeck decay (section 11.5)'}
  viscous_friction: {unit: N*m*s/rad, default: 2, min: 0, doc: 'C, viscous friction (section 11.5)'}
  w_threshold: {unit: rad/s, default: 5e-3, min: 0, doc: 'alpha_dot_th, Karnopp velocity band (section 11.5)'}
  stick_relaxation_time: {unit: s, default: 2e-4, min: 1e-12, doc: 'tau_st, stick-band relaxation (section 7, 11.5)'}
  stop_stiffness: {unit: N*m/rad, default: 2e5, min: 0, doc: 'k_st, end-stop stiffness (section 11.5)'}
  stop_damping: {unit: N*m*s/rad, default: 100, min: 0, doc: 'c_st, end-stop damping (section 11.5)'}
  alpha0: {unit: rad, default: 12.7 deg, doc: 'start swash angle (section 10.5: the expected angle)'}
  w0: {unit: rad/s, default: 0, doc: 'start swash rate (section 10.5: 0)'}
components:
  plate:
    type: mechanical/rotational/InertiaWithKarnoppFriction
    J: J
    tau_static: tau_static
    tau_coulomb: tau_coulomb
    stribeck_decay: stribeck_decay
    viscous_friction: viscous_friction
    w_threshold: w_threshold
    stick_relaxation_time: stick_relaxation_time
    phi0: alpha0
    w0: w0
  piston_inertia:
    type: pumps/SwashPlatePistonInertia
    count: pistons
    timing_phase: "2 * pi * index / count"
    shaft_speed: shaft_speed
    pitch_radius: pitch_radius
    eccentricity: eccentricity
    ball_plane_offset: ball_plane_offset
    piston_mass: piston_mass
  block_spring: {type: mechanical/rotational/ConstantTorque, tau: "block_spring_force * eccentricity"}
  housing: {type: mechanical/rotational/Fixed}
  end_stops: {type: mechanical/rotational/EndStop, phi_min: 0, phi_max: max_swash_angle, k: stop_stiffness, d: stop_damping}
nodes:
  body: [plate.flange_a, "piston_inertia[*].flange", block_spring.flange, end_stops.flange_b]
  frame: [housing.flange, end_stops.flange_a]
  outside: [plate.flange_b, flange]
