schema_version: 1
component: Cylinder
doc: >
  One cylinder of the axial piston pump, PUMP_MODEL.md sections 0, 3, 5, 6,
  10.4 and 11.3: a pumps/PistonChamber (kinematics, variable volume,
  continuity, piston force and its torque on the swash plate) connected to
  the suction cavity through the suction-kidney PortPlateOrifice
  (Omega_CA(phi), m_flow_CA from V_1A into the cylinder), to the delivery
  cavity through the delivery-kidney PortPlateOrifice (Omega_CM(phi),
  m_flow_CM from the cylinder into V_1M), and to the case through a
  hydraulic/LaminarLeakage (m_flow_L = rho_c G_L (p_c - p_case), A21). All
  share the timing angle phi = shaft_speed time + timing_phase. The
  continuity equation of section 3, dp_c/dt = (dp/drho)/V_c (m_CA - m_CM -
  m_L + rho_c A dz/dt), is the chamber's balance of these three flows.
  The delivery passage is a pumps/DeliveryPortPlateOrifice: its force on the
  delivery fluid column of section 4, Omega_ci (p_ci - p_1M) +
  rho_ci Omega_ci c_ci |c_ci| along the flow axis, acts at the translational
  flange `column` (join it with the column flange of
  hydraulic/DeliveryVolumeWithInertia; a pump without delivery-side inertia
  grounds it on a mechanical/translational/Fixed).
ports:
  suction: {domain: hydraulic, doc: 'suction cavity V_1A'}
  delivery: {domain: hydraulic, doc: 'delivery cavity V_1M'}
  case: {domain: hydraulic, doc: 'pump case (leakage drain)'}
  swash: {domain: rotational, doc: 'swash plate (angle alpha); receives the piston torque'}
  column: {domain: translational, doc: 'delivery fluid column (section 4); receives the jet and port-pressure force of the delivery port along the flow axis'}
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'shaft speed omega'}
  timing_phase: {unit: rad, default: 0, doc: 'timing angle phi of this cylinder at time 0 (2 pi i / N)'}
  piston_diameter: {unit: m, default: 21 mm, min: 0, doc: 'd_p (section 11.2)'}
  pitch_radius: {unit: m, default: 42 mm, min: 0, doc: 'R (section 11.2)'}
  eccentricity: {unit: m, default: 6 mm, doc: 'e, pivot eccentricity (section 11.2)'}
  ball_plane_offset: {unit: m, default: 10 mm, doc: 'a, pivot-to-ball-plane distance (section 11.2)'}
  max_swash_angle: {unit: rad, default: 17.92 deg, min: 0, max: 1.5, doc: 'alpha_max (section 11.2)'}
  clearance_volume: {unit: m^3, default: 3 cm^3, min: 0, doc: 'V_0, TDC volume at alpha_max (section 11.2)'}
  piston_mass: {unit: kg, default: 0.12, min: 0, doc: 'M_p (section 11.2)'}
  contact_length: {unit: m, default: 30 mm, min: 0, doc: 'L_p (section 11.2)'}
  radial_clearance: {unit: m, default: 15e-6, min: 1e-7, doc: 'h_p (section 11.2)'}
  viscosity: {unit: Pa*s, default: 0.028, min: 0, doc: 'mu (section 11.1)'}
  case_pressure: {unit: Pa, default: 1 bar, min: 0, doc: 'p_case for the piston force (section 11.4)'}
  quasi_static_kinematics: {unit: 1, default: 0, min: 0, max: 1, doc: '1 drops the swash-rate term of dz/dt (section 5)'}
  leakage_conductance: {unit: m^3/(s*Pa), default: 4.0e-13, min: 0, doc: 'G_L, laminar leakage to the case (section 10.4); 0 switches it off'}
  C_d: {unit: 1, default: 0.7, min: 0, max: 1, doc: 'discharge coefficient of the port-plate passages (section 11.1)'}
  dp_transition: {unit: Pa, default: 2 kPa, min: 1, doc: 'orifice regularisation dp_cr (section 2)'}
  port_half_angle: {unit: rad, default: 13 deg, min: 0, max: 1, doc: 'theta_B (section 11.3)'}
  port_width: {unit: m, default: 8.7 mm, min: 0, doc: 'w_B (section 11.3)'}
  delivery_kidney_start: {unit: rad, default: 20 deg, doc: 'phi_D1 (section 11.3)'}
  delivery_kidney_end: {unit: rad, default: 165 deg, doc: 'phi_D2 (section 11.3)'}
  delivery_groove_length: {unit: rad, default: 12 deg, min: 1e-6, doc: 'L_g of the pre-compression groove (section 11.3)'}
  delivery_groove_area: {unit: m^2, default: 3 mm^2, min: 0, doc: 'Omega_g,max of the pre-compression groove (section 11.3)'}
  suction_kidney_start: {unit: rad, default: 203 deg, doc: 'phi_S1 (section 11.3)'}
  suction_kidney_end: {unit: rad, default: 340 deg, doc: 'phi_S2 (section 11.3)'}
  suction_groove_length: {unit: rad, default: 10 deg, min: 1e-6, doc: 'L_g of the decompression groove (section 11.3)'}
  suction_groove_area: {unit: m^2, default: 3 mm^2, min: 0, doc: 'Omega_g,max of the decompression groove (section 11.3)'}
  p0: {unit: Pa, default: 1 bar, min: 0, doc: 'initial chamber pressure'}
components:
  suction_port:
    type: pumps/PortPlateOrifice
    shaft_speed: shaft_speed
    timing_phase: timing_phase
    pitch_radius: pitch_radius
    port_half_angle: port_half_angle
    port_width: port_width
    kidney_start: suction_kidney_start
    kidney_end: suction_kidney_end
    groove_length: suction_groove_length
    groove_max_area: suction_groove_area
    C_d: C_d
    dp_transition: dp_transition
  chamber:
    type: pumps/PistonChamber
    shaft_speed: shaft_speed
    timing_phase: timing_phase
    piston_diameter: piston_diameter
    pitch_radius: pitch_radius
    eccentricity: eccentricity
    ball_plane_offset: ball_plane_offset
    max_swash_angle: max_swash_angle
    clearance_volume: clearance_volume
    piston_mass: piston_mass
    contact_length: contact_length
    radial_clearance: radial_clearance
    viscosity: viscosity
    case_pressure: case_pressure
    quasi_static_kinematics: quasi_static_kinematics
    p0: p0
  delivery_port:
    type: pumps/DeliveryPortPlateOrifice
    shaft_speed: shaft_speed
    timing_phase: timing_phase
    pitch_radius: pitch_radius
    port_half_angle: port_half_angle
    port_width: port_width
    kidney_start: delivery_kidney_start
    kidney_end: delivery_kidney_end
    groove_length: delivery_groove_length
    groove_max_area: delivery_groove_area
    C_d: C_d
    dp_transition: dp_transition
  leakage: {type: hydraulic/LaminarLeakage, G: leakage_conductance}
nodes:
  inlet: [suction, suction_port.a]
  bore: [suction_port.b, chamber.port, delivery_port.a, leakage.a]
  outlet: [delivery_port.b, delivery]
  drain: [leakage.b, case]
  plate: [chamber.flange, swash]
  jet: [delivery_port.column, column]
