schema_version: 1
component: PartialPortPlateOrifice
partial: true
doc: >
  Partial of pumps/PortPlateOrifice and pumps/DeliveryPortPlateOrifice: the
  passage between one cylinder and one kidney of the port (valve) plate,
  with its V-groove, PUMP_MODEL.md section 11.3, and the compressible orifice
  law of section 2 (seed Eq. 3-4, via hydraulic/PartialCompressibleOrifice:
  m_flow = sign(dp) C_d Omega rho(p_lo) c(p_hi, p_lo) phi(dp), from a to b).
  The cylinder's port is an arc of half angle theta_B and radial width w_B on
  the pitch circle, Omega_max = 2 theta_B w_B R. Its centre is at the timing
  angle phi = shaft_speed time + timing_phase, measured from BDC in the
  direction of rotation. Kidney [phi_1, phi_2]:
  Omega_k(phi) = w_B R max(0, min(phi + theta_B, phi_2) - max(phi - theta_B, phi_1)).
  V-groove of angular length L_g ahead of the leading edge phi_1: penetration
  u = clip(phi + theta_B - (phi_1 - L_g), 0, L_g), Omega_g = Omega_g,max (u/L_g)^2
  (a V-groove's section grows with the square of its depth), active while
  phi - theta_B < phi_1. Both are evaluated with phi wrapped to [0, 2 pi) and
  at phi - 2 pi and phi + 2 pi, and summed; the open area is
  Omega = min(Omega_max, Omega_k + Omega_g). Defaults: the delivery kidney
  20-165 deg with its 8-20 deg pre-compression groove; the suction kidney is
  203-340 deg with its 193-203 deg decompression groove.
extends: hydraulic/PartialCompressibleOrifice
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: 'shaft speed omega'}
  timing_phase: {unit: rad, default: 0, doc: 'timing angle phi of the cylinder at time 0 (2 pi i / N for cylinder i counted from 0)'}
  pitch_radius: {unit: m, default: 42 mm, min: 0, doc: 'pitch radius R (section 11.2)'}
  port_half_angle: {unit: rad, default: 13 deg, min: 0, max: 1, doc: 'theta_B, half angle of the cylinder-block port (section 11.3)'}
  port_width: {unit: m, default: 8.7 mm, min: 0, doc: 'w_B, radial width of the cylinder-block port and kidney (section 11.3)'}
  kidney_start: {unit: rad, default: 20 deg, doc: 'phi_1, leading edge of the kidney (delivery 20 deg, suction 203 deg)'}
  kidney_end: {unit: rad, default: 165 deg, doc: 'phi_2, trailing edge of the kidney (delivery 165 deg, suction 340 deg)'}
  groove_length: {unit: rad, default: 12 deg, min: 1e-6, doc: 'L_g, angular length of the V-groove ahead of phi_1 (delivery 12 deg, suction 10 deg)'}
  groove_max_area: {unit: m^2, default: 3 mm^2, min: 0, doc: 'Omega_g,max, groove area at the kidney edge (3 mm^2, section 11.3); 0 removes the groove'}
variables:
  timing_angle: {unit: rad, nominal: 1, doc: 'phi, port-centre angle from BDC, wrapped to [0, 2 pi)'}
  kidney_area: {unit: m^2, nominal: 1e-4, doc: 'Omega_k, overlap of the port with the kidney'}
  groove_area: {unit: m^2, nominal: 1e-6, doc: 'Omega_g, open section of the V-groove'}
equations:
  - {name: timing_angle, eq: "timing_angle == mod(shaft_speed * time + timing_phase, 2 * pi)"}
  - name: kidney_overlap
    eq: >-
      kidney_area == port_width * pitch_radius * (
      max(0, min(timing_angle + port_half_angle, kidney_end) - max(timing_angle - port_half_angle, kidney_start))
      + max(0, min(timing_angle - 2 * pi + port_half_angle, kidney_end) - max(timing_angle - 2 * pi - port_half_angle, kidney_start))
      + max(0, min(timing_angle + 2 * pi + port_half_angle, kidney_end) - max(timing_angle + 2 * pi - port_half_angle, kidney_start)))
  - name: v_groove
    eq: >-
      groove_area == groove_max_area * (
      ((clip(timing_angle + port_half_angle - (kidney_start - groove_length), 0, groove_length) / groove_length)**2
      if timing_angle - port_half_angle < kidney_start else 0)
      + ((clip(timing_angle - 2 * pi + port_half_angle - (kidney_start - groove_length), 0, groove_length) / groove_length)**2
      if timing_angle - 2 * pi - port_half_angle < kidney_start else 0)
      + ((clip(timing_angle + 2 * pi + port_half_angle - (kidney_start - groove_length), 0, groove_length) / groove_length)**2
      if timing_angle + 2 * pi - port_half_angle < kidney_start else 0))
  - {name: port_area, eq: "open_area == min(2 * port_half_angle * port_width * pitch_radius, kidney_area + groove_area)"}
