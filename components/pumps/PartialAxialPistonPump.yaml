schema_version: 1
component: PartialAxialPistonPump
partial: true
doc: >
  Everything of the swash-plate axial piston pump of PUMP_MODEL.md except
  its delivery cavity V_1M: the filling-and-emptying model of sections 0 and
  3 with the kinematics of section 5, the port plate of section 11.3 and the
  leakage of section 10.4. Flow path: inlet --Omega_1A--> suction cavity
  V_1A --Omega_CA,i(phi_i)--> cylinder i (pumps/Cylinder, an array of
  `pistons` with timing phases 2 pi i / N, cylinder 0 at BDC at t = 0)
  --Omega_CM,i(phi_i)--> node cylinder[*].delivery; every cylinder leaks
  laminarly to the case port and every piston's torque acts on the
  swash-plate flange (rotational, angle alpha; a rotational/Fixed locks
  it). The suction port Omega_1A is a hydraulic/CompressibleOrifice (seed
  Eq. 4). The extending pump adds the delivery cavity V_1M, joins the
  cylinders' delivery ports and their column flanges (section 4 jet and
  port-pressure forces) to it, and connects it to the outlet:
  pumps/AxialPistonPump (plain V_1M, outlet orifice Omega_1M) or
  pumps/AxialPistonPumpWithInertia (the momentum state c_1M of section 4).
  Start values (section 10.5): cylinders whose timing angle at t = 0 is in
  the delivery half (0 < phi < pi) at delivery_start_pressure, the others at
  suction_start_pressure; V_1A at 0.98 bar.
ports:
  inlet: {domain: hydraulic, doc: 'suction port of the pump (from the tank line)'}
  outlet: {domain: hydraulic, doc: 'delivery port of the pump (to the delivery hose V_2M)'}
  case: {domain: hydraulic, doc: 'case drain (leakage)'}
  swash: {domain: rotational, doc: 'swash plate, angle alpha; all piston torques act on it'}
parameters:
  pistons: {unit: 1, default: 9, min: 1, max: 64, doc: 'number of pistons N (section 11.2)'}
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'shaft speed omega'}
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
  V_1A: {unit: m^3, default: 150 cm^3, min: 0, doc: 'suction cavity volume (section 11.4)'}
  V_1M: {unit: m^3, default: 40 cm^3, min: 0, doc: 'delivery cavity volume (section 11.4)'}
  Omega_1A: {unit: m^2, default: 500 mm^2, min: 0, doc: 'suction port area (section 11.4)'}
  Omega_1M: {unit: m^2, default: 1000 mm^2, min: 0, doc: 'inlet-face area of the delivery control volume, here the outlet passage area (section 11.4)'}
  suction_start_pressure: {unit: Pa, default: 0.98 bar, min: 0, doc: 'start pressure of V_1A and of the cylinders on the suction side (section 10.5)'}
  delivery_start_pressure: {unit: Pa, default: 150 bar, min: 0, doc: 'start pressure p_ref of V_1M and of the cylinders on the delivery side (section 10.5)'}
components:
  suction_passage: {type: hydraulic/CompressibleOrifice, area: Omega_1A, C_d: C_d, dp_transition: dp_transition}
  suction_cavity: {type: hydraulic/Volume, V: V_1A, p0: suction_start_pressure}
  cylinder:
    type: pumps/Cylinder
    count: pistons
    timing_phase: "2 * pi * index / count"
    p0: "delivery_start_pressure if index > 0 and 2 * pi * index / count < pi else suction_start_pressure"
    shaft_speed: shaft_speed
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
    leakage_conductance: leakage_conductance
    C_d: C_d
    dp_transition: dp_transition
    port_half_angle: port_half_angle
    port_width: port_width
    delivery_kidney_start: delivery_kidney_start
    delivery_kidney_end: delivery_kidney_end
    delivery_groove_length: delivery_groove_length
    delivery_groove_area: delivery_groove_area
    suction_kidney_start: suction_kidney_start
    suction_kidney_end: suction_kidney_end
    suction_groove_length: suction_groove_length
    suction_groove_area: suction_groove_area
nodes:
  suction_line: [inlet, suction_passage.a]
  suction_gallery: [suction_passage.b, suction_cavity.port, "cylinder[*].suction"]
  drain: ["cylinder[*].case", case]
  plate: ["cylinder[*].swash", swash]
