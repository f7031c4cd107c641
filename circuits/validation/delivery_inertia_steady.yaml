schema_version: 1
circuit: delivery_inertia_steady
doc: >
  Steady flow through hydraulic/DeliveryVolumeWithInertia (PUMP_MODEL.md
  section 4): a flow source pushes Q = 1.4 L/s into the inlet of a 10 cm^3
  cavity whose outlet face Omega_1M = 100 mm^2 opens onto a pressure source
  at 10 bar; a constant force of 20 N acts on the fluid column along the
  flow (+s, towards the outlet). At steady state m_1M = m_in,
  c_1M = m_in / (rho_1M Omega_1M) (about 14 m/s) and the momentum balance
  reduces to Omega_1M (p_1M - p_2M) = rho_1M Omega_1M c_1M^2 - F: a pressure
  drop of rho c^2 - F / Omega = 1.7 bar - 2 bar = -0.3 bar. Fluid:
  fluids/Liquid (1.6 GPa, 860 kg/m^3).
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa, density: 860 kg/m^3}
components:
  supply: {type: hydraulic/FlowSource, Q: 1.4 L/s}
  cavity: {type: hydraulic/DeliveryVolumeWithInertia, V: 10 cm^3, area: 100 mm^2, p0: 10 bar, velocity_start: 14 m/s}
  load: {type: hydraulic/PressureSource, p: 10 bar}
  push: {type: mechanical/translational/ConstantForce, f: 20 N}
nodes:
  inflow: [supply.port, cavity.inlet]
  outflow: [cavity.outlet, load.port]
  column: [cavity.column, push.flange]
simulation: {t_end: 0.15 s, method: BDF, rtol: 1e-8, atol: 1e-8, output_interval: 1e-4 s}
