schema_version: 1
component: PistonChamber
doc: >
  Displacement chamber of one piston of a swash-plate axial piston pump with
  a movable swash plate, PUMP_MODEL.md sections 3, 5 and 6. The swash angle
  alpha is the angle of the rotational flange (flange.phi = alpha; a
  rotational/Fixed holds it for a locked plate, a PrescribedAngle imposes
  alpha(t), an inertia lets it move). Kinematics (section 5): the cylinder
  angle is theta = shaft_speed time + timing_phase - pi/2 (theta = 0 at
  mid-stroke, +90 deg at TDC; the port-plate timing angle from BDC is
  phi = theta + pi/2), and the piston displacement into the bore is
  z = (R sin(theta) - e) tan(alpha) + a / cos(alpha), with the pivot
  eccentricity e and the ball-plane offset a. Its rate carries the swash-rate
  term, dz/dt = R omega cos(theta) tan(alpha) + g dalpha/dt with
  g = dz/dalpha = (R sin(theta) - e + a sin(alpha)) / cos(alpha)^2 (dropped
  when quasi_static_kinematics = 1). The chamber volume is
  V = V_0 + A (z_TDC(alpha_max) - z), A = pi d_p^2 / 4, so V = V_0 at TDC at
  full displacement. Continuity (seed Eq. 5, system 11):
  dp/dt = (dp/drho) / V (m_flow + rho A dz/dt), m_flow the net mass flow in
  through the port (the suction and delivery port-plate orifices and the
  leakage connect there). Piston force and swash torque (section 6, seed
  Eq. 13-15 corrected by virtual work, A9-A11): the axial force the piston
  needs is F_ax = M_p d2z/dt2 + f dz/dt + (p - p_case) A with the viscous
  coefficient f = mu pi d_p (L_p + s) / h_p (s = z - z_BDC(alpha) the extra
  engagement), and its torque on the swash plate is T_p = -F_ax g
  (= F_R b with b = g cos(alpha)). The sign rule makes the torque acting on
  this part at the flange flange.tau = -T_p = F_ax g. The piston inertia
  term uses d2z/dt2 without its g d2alpha/dt2 part,
  z_ddot^(0) = -R omega^2 sin(theta) tan(alpha) + 2 R omega cos(theta)
  dalpha/dt / cos(alpha)^2 + h dalpha/dt^2 with h = d2z/dalpha2 (section 5):
  by A10 the missing part -M_p g^2 d2alpha/dt2 belongs on the left-hand side
  of the plate equation, J_eff = J + M_p sum g^2 (about 1.07e-3 kg m^2 at
  12.7 deg). A movable plate gets it from pumps/SwashPlatePistonInertia, one
  per piston (pumps/SwashPlate includes them), which puts
  M_p g^2 der(der(alpha)) on the plate flange. It is not written here as
  g der(der(flange.phi)) because hydronet refuses der(der(x)) of a flange held
  by a rotational/Fixed or PrescribedAngle (no velocity state), and the
  locked-swash validation circuits hold the plate that way. For a locked plate
  alpha is constant and all swash-rate terms vanish, so the part is exact
  there.
ports:
  port: {domain: hydraulic, doc: 'the chamber (kidney passage of the cylinder block)'}
  flange: {domain: rotational, doc: 'the swash plate, at the swash angle alpha; flange.tau is the reaction of the piston torque'}
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'shaft speed omega (constant, section 0)'}
  timing_phase: {unit: rad, default: 0, doc: 'timing angle phi of this cylinder at time 0 (2 pi i / N for cylinder i counted from 0; cylinder 0 is at BDC at t = 0, section 5)'}
  piston_diameter: {unit: m, default: 21 mm, min: 0, doc: 'piston diameter d_p (section 11.2)'}
  pitch_radius: {unit: m, default: 42 mm, min: 0, doc: 'pitch radius R of the cylinder bores (section 11.2)'}
  eccentricity: {unit: m, default: 6 mm, doc: 'eccentricity e of the swash pivot axis (section 11.2)'}
  ball_plane_offset: {unit: m, default: 10 mm, doc: 'distance a from the pivot axis to the slipper-ball plane (section 11.2)'}
  max_swash_angle: {unit: rad, default: 17.92 deg, min: 0, max: 1.5, doc: 'alpha_max at which the TDC volume is V_0 (section 11.2)'}
  clearance_volume: {unit: m^3, default: 3 cm^3, min: 0, doc: 'V_0, chamber volume at TDC at full displacement, with the block kidney passage (section 11.2)'}
  top_dead_centre_position: {unit: m, default: (pitch_radius - eccentricity) * tan(max_swash_angle) + ball_plane_offset / cos(max_swash_angle), doc: 'z at TDC (theta = pi/2) at full displacement (alpha = alpha_max), where the volume is V_0 (section 5); computed from the geometry, once per parameter set rather than at every evaluation'}
  piston_mass: {unit: kg, default: 0.12, min: 0, doc: 'M_p, piston with its slipper (section 11.2)'}
  contact_length: {unit: m, default: 30 mm, min: 0, doc: 'L_p, minimum piston-bore engagement (section 11.2)'}
  radial_clearance: {unit: m, default: 15e-6, min: 1e-7, doc: 'h_p, radial piston clearance (section 11.2)'}
  viscosity: {unit: Pa*s, default: 0.028, min: 0, doc: 'dynamic viscosity mu of the oil (section 11.1); 0 removes the viscous piston friction'}
  case_pressure: {unit: Pa, default: 1 bar, min: 0, doc: 'p_case, against which the piston force is taken (section 6)'}
  quasi_static_kinematics: {unit: 1, default: 0, min: 0, max: 1, doc: '1 drops the swash-rate terms from dz/dt (section 5 option; default 0 = off)'}
  p0: {unit: Pa, default: 1 bar, min: 0, doc: 'initial absolute chamber pressure'}
variables:
  p: {unit: Pa, start: p0, nominal: 1e5, doc: 'absolute chamber pressure p_c'}
  cylinder_angle: {unit: rad, nominal: 1, doc: 'theta, paper angle of the cylinder (0 at mid-stroke, +pi/2 at TDC)'}
  swash_angle: {unit: rad, nominal: 0.1, doc: 'alpha, the flange angle'}
  swash_rate: {unit: rad/s, nominal: 1, doc: 'dalpha/dt'}
  lever: {unit: m, nominal: 0.01, doc: 'g = dz/dalpha, the virtual-work lever of the axial piston force (section 5)'}
  z: {unit: m, nominal: 0.01, doc: 'piston displacement into the bore (section 5)'}
  z_rate: {unit: m/s, nominal: 1, doc: 'dz/dt, piston velocity into the bore'}
  z_acceleration: {unit: m/s^2, nominal: 100, doc: 'z_ddot^(0), piston acceleration without the g d2alpha/dt2 part (exact for a locked plate)'}
  volume: {unit: m^3, nominal: 1e-5, doc: 'chamber volume V_c'}
  engagement: {unit: m, nominal: 0.01, doc: 's = z - z_BDC(alpha), extra piston engagement over L_p'}
  friction_coefficient: {unit: N*s/m, nominal: 5, doc: 'f, viscous piston friction coefficient (seed Eq. 15)'}
  axial_force: {unit: N, nominal: 1000, doc: 'F_ax = M_p d2z/dt2 + f dz/dt + (p - p_case) A, axial force of the swash plate on the piston'}
  kinematic_flow: {unit: m^3/s, nominal: 1e-4, doc: 'A dz/dt, volume displaced by the piston per second (positive while it delivers)'}
  torque: {unit: N*m, nominal: 100, doc: 'T_p = -F_ax g, torque of this piston on the swash plate (positive increases alpha)'}
equations:
  - {name: cylinder_angle, eq: "cylinder_angle == shaft_speed * time + timing_phase - pi / 2"}
  - {name: swash_angle, eq: "swash_angle == flange.phi"}
  - {name: swash_rate, eq: "swash_rate == der(flange.phi)"}
  - name: virtual_work_lever
    eq: "lever == (pitch_radius * sin(cylinder_angle) - eccentricity + ball_plane_offset * sin(swash_angle)) / cos(swash_angle)**2"
  - name: piston_position
    eq: "z == (pitch_radius * sin(cylinder_angle) - eccentricity) * tan(swash_angle) + ball_plane_offset / cos(swash_angle)"
  - name: piston_velocity
    eq: "z_rate == pitch_radius * shaft_speed * cos(cylinder_angle) * tan(swash_angle) + (1 - quasi_static_kinematics) * lever * swash_rate"
  - name: piston_acceleration
    doc: "d2z/dt2 without its g d2alpha/dt2 part (section 5, z_ddot^(0)); see the part doc"
    eq: >-
      z_acceleration == -pitch_radius * shaft_speed**2 * sin(cylinder_angle) * tan(swash_angle)
      + (1 - quasi_static_kinematics) * (2 * pitch_radius * shaft_speed * cos(cylinder_angle) / cos(swash_angle)**2 * swash_rate
      + (2 * (pitch_radius * sin(cylinder_angle) - eccentricity) * sin(swash_angle) + ball_plane_offset * (1 + sin(swash_angle)**2))
      / cos(swash_angle)**3 * swash_rate**2)
  - name: chamber_volume
    eq: >-
      volume == clearance_volume + pi * piston_diameter**2 / 4 * (top_dead_centre_position - z)
  - {name: displaced_flow, eq: "kinematic_flow == pi * piston_diameter**2 / 4 * z_rate"}
  - name: mass_balance
    eq: "der(p) == fluid.dp_drho(p) / volume * (port.m_flow + fluid.rho(p) * kinematic_flow)"
  - {name: port_pressure, eq: "port.p == p"}
  - name: piston_engagement
    eq: "engagement == z - ((-pitch_radius - eccentricity) * tan(swash_angle) + ball_plane_offset / cos(swash_angle))"
  - name: viscous_friction_coefficient
    eq: "friction_coefficient == viscosity * pi * piston_diameter * (contact_length + engagement) / radial_clearance"
  - name: axial_piston_force
    eq: "axial_force == piston_mass * z_acceleration + friction_coefficient * z_rate + (p - case_pressure) * pi * piston_diameter**2 / 4"
  - {name: piston_torque, eq: "torque == -axial_force * lever"}
  - {name: torque_reaction, eq: "flange.tau == -torque"}
