schema_version: 1
circuit: delivery_inertia_resonance
doc: >
  The V_1M - inertance - V_2M resonance of PUMP_MODEL.md section 4 without a
  pump: hydraulic/DeliveryVolumeWithInertia with the section 11.4 values
  (V_1M = 40 cm^3, Omega_1M = 1000 mm^2, so L = V_1M / Omega_1M = 4 cm)
  opening onto the closed delivery hose V_2M = 400 cm^3, no force on the
  column (mechanical/translational/Free), started 0.2 bar apart around
  150 bar with the column at rest. Linearised,
  rho L dc/dt = p_1M - p_2M and V_i dp_i/dt = -+(dp/drho) rho Omega c, so
  f = (1/2 pi) sqrt(Omega_1M (B/V_1M + B/V_2M) / (rho L)), about 5.7 kHz
  with B = 1.6 GPa and rho = 860 kg/m^3 (fluids/Liquid). The quadratic
  momentum flux rho Omega c|c| is the only damping and is negligible at
  this amplitude (c about 0.03 m/s).
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa, density: 860 kg/m^3}
components:
  cavity: {type: hydraulic/DeliveryVolumeWithInertia, V: 40 cm^3, area: 1000 mm^2, p0: 150.2 bar}
  hose: {type: hydraulic/Volume, V: 400 cm^3, p0: 150 bar}
  column_free: {type: mechanical/translational/Free}
  inlet_plug: {type: hydraulic/Plug}
nodes:
  kidney: [inlet_plug.port, cavity.inlet]
  delivery: [cavity.outlet, hose.port]
  column: [cavity.column, column_free.flange]
simulation: {t_end: 3 ms, method: BDF, rtol: 1e-9, atol: 1e-9, max_step: 5e-6 s, output_interval: 1e-6 s}
