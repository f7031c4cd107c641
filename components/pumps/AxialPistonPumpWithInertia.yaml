schema_version: 1
component: AxialPistonPumpWithInertia
doc: >
  Swash-plate axial piston pump with the delivery-side fluid inertia of
  PUMP_MODEL.md section 4 (seed Eq. 6-10, last line of system 11):
  pumps/PartialAxialPistonPump (sections 0, 3, 5, 10.4 and 11.3: suction
  port, V_1A, the cylinder array, leakage, swash-plate torques) with V_1M a
  hydraulic/DeliveryVolumeWithInertia, whose states are p_1M and the mean
  velocity c_1M of the fluid column through the outlet face Omega_1M. The
  cylinders' delivery ports join its inlet (the kidney side, p_1M); each
  cylinder's column flange pushes the column with
  Omega_ci (p_ci - p_1M) + rho_ci Omega_ci c_ci |c_ci| along the flow axis
  (pumps/DeliveryPortPlateOrifice), summed in the node `jet`; its outlet is
  the pump outlet (p_2M, the delivery hose). There is no outlet orifice: the
  flow m_1M = rho_1M Omega_1M c_1M is set by the momentum balance, and with
  the section 11 set V_1M, the inertance L = V_1M / Omega_1M = 4 cm and the
  hose V_2M resonate at about 5.7 kHz. The plain variant without inertia is
  pumps/AxialPistonPump. V_1M starts at delivery_start_pressure with the
  column at rest (section 10.5).
extends: pumps/PartialAxialPistonPump
components:
  delivery_cavity: {type: hydraulic/DeliveryVolumeWithInertia, V: V_1M, area: Omega_1M, p0: delivery_start_pressure}
nodes:
  delivery_gallery: ["cylinder[*].delivery", delivery_cavity.inlet]
  delivery_line: [delivery_cavity.outlet, outlet]
  jet: ["cylinder[*].column", delivery_cavity.column]
