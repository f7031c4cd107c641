schema_version: 1
circuit: delivery_inertia_jet
doc: >
  One cylinder's jet on the delivery fluid column, PUMP_MODEL.md section 4:
  a pressure source at 152 bar (the cylinder, p_ci) feeds the delivery
  cavity (hydraulic/DeliveryVolumeWithInertia, V_1M = 40 cm^3,
  Omega_1M = 1000 mm^2) through a pumps/DeliveryPortPlateOrifice held fully
  open (shaft_speed 0, timing angle 90 deg: Omega_ci = 2 theta_B w_B R =
  165.8 mm^2); the cavity opens onto a pressure source at 150 bar (p_2M). The
  port's force Omega_ci (p_ci - p_1M) + rho_ci Omega_ci c_ci |c_ci| acts on
  the column through the node `jet`. At steady state
  Omega_1M (p_1M - p_2M) = rho_1M Omega_1M c_1M^2 - F: the jet pushes the
  column towards the outlet, so p_1M settles about 0.5 bar below p_2M.
  Fluid: fluids/MixtureOil without free gas (y = 0), so the hand solution
  needs only the linear liquid density.
fluid: {type: fluids/MixtureOil, gas_mass_fraction: 0}
components:
  cylinder: {type: hydraulic/PressureSource, p: 152 bar}
  port: {type: pumps/DeliveryPortPlateOrifice, shaft_speed: 0, timing_phase: 90 deg}
  cavity: {type: hydraulic/DeliveryVolumeWithInertia, V: 40 cm^3, area: 1000 mm^2, p0: 150 bar}
  load: {type: hydraulic/PressureSource, p: 150 bar}
nodes:
  bore: [cylinder.port, port.a]
  kidney: [port.b, cavity.inlet]
  delivery: [cavity.outlet, load.port]
  jet: [port.column, cavity.column]
simulation: {t_end: 0.05 s, method: BDF, rtol: 1e-9, atol: 1e-9, output_interval: 1e-4 s}
