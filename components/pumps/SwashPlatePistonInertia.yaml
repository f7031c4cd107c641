schema_version: 1
component: SwashPlatePistonInertia
doc: >
  The inertia of one piston (with its slipper) reflected onto a movable
  swash plate, PUMP_MODEL.md section 6, A10. The piston displacement
  z(theta, alpha) of section 5 gives the piston acceleration
  d2z/dt2 = z_ddot^(0) + g d2alpha/dt2, with the virtual-work lever
  g = dz/dalpha = (R sin(theta) - e + a sin(alpha)) / cos(alpha)^2 and the
  cylinder angle theta = shaft_speed time + timing_phase - pi/2 (the same
  kinematics and timing as pumps/PistonChamber). pumps/PistonChamber puts
  M_p z_ddot^(0) into its axial force; this part supplies the remaining
  M_p g d2alpha/dt2, whose torque on the plate is -M_p g^2 d2alpha/dt2. With
  the sign rule (flange.tau acts ON this part) that is
  flange.tau = M_p g^2 der(der(flange.phi)). The plate body's equation of
  motion then reads (J + M_p sum g_i^2) d2alpha/dt2 = T_tot - T_a, the J_eff
  of A10 (M_p sum g_i^2 = M_p N (R^2/2 + (e - a sin(alpha))^2) / cos(alpha)^4
  for N >= 3 equally spaced pistons, 1.06e-3 kg m^2 at 12.7 deg with the
  section 11.2 values), as a linear algebraic loop in the plate acceleration
  that hydronet solves exactly. The flange must sit on a body whose velocity
  is a state (mechanical/rotational/Inertia or InertiaWithKarnoppFriction).
  Why a separate part and not a term of pumps/PistonChamber: der(der(flange.phi))
  is refused when the flange is held by a rotational/Fixed or a PrescribedAngle
  (the locked-swash validation circuits), so PistonChamber keeps the locked-exact
  z_ddot^(0) and a movable plate adds one of these per piston
  (pumps/SwashPlate does). Defaults are the section 11.2 values.
ports:
  flange: {domain: rotational, doc: 'the swash plate, angle alpha; flange.tau is the reaction of the piston inertia torque'}
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'shaft speed omega (section 0)'}
  timing_phase: {unit: rad, default: 0, doc: 'timing angle phi of this piston at time 0 (2 pi i / N, section 5)'}
  pitch_radius: {unit: m, default: 42 mm, min: 0, doc: 'pitch radius R (section 11.2)'}
  eccentricity: {unit: m, default: 6 mm, doc: 'eccentricity e of the swash pivot axis (section 11.2)'}
  ball_plane_offset: {unit: m, default: 10 mm, doc: 'distance a from the pivot axis to the slipper-ball plane (section 11.2)'}
  piston_mass: {unit: kg, default: 0.12, min: 0, doc: 'M_p, piston with its slipper (section 11.2); 0 for the ideal-dynamic case of section 10.3'}
variables:
  lever: {unit: m, nominal: 0.01, doc: 'g = dz/dalpha of this piston (section 5)'}
  reflected_inertia: {unit: kg*m^2, nominal: 1e-4, doc: 'M_p g^2, the inertia this piston adds to the plate'}
equations:
  - name: virtual_work_lever
    eq: >-
      lever == (pitch_radius * sin(shaft_speed * time + timing_phase - pi / 2) - eccentricity
      + ball_plane_offset * sin(flange.phi)) / cos(flange.phi)**2
  - {name: reflected_inertia, eq: "reflected_inertia == piston_mass * lever**2"}
  - {name: inertial_torque, eq: "flange.tau == reflected_inertia * der(der(flange.phi))"}
