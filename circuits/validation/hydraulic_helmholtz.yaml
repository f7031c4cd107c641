schema_version: 1
circuit: hydraulic_helmholtz
doc: >
  Helmholtz resonator: two closed volumes (0.4 L and 0.1 L) joined by a 1 m
  pipe of 10 mm bore, started 1 bar apart around 100 bar. The oil column is
  the mass, the compressibility of the volumes the spring: linearised, with
  m_flow = rho A c, (L/A) dm_flow/dt = p1 - p2 and V_i dp_i/dt = (dp/drho) m_flow_i,
  the flow oscillates at omega^2 = (dp/drho) (A/L) (1/V1 + 1/V2), about 215 Hz
  here (the V1M - inertance - V2M resonance of ../shared/PUMP_MODEL.md
  section 4 is the same system). The laminar friction of the pipe
  (Hagen-Poiseuille, mu = 0.028 Pa s) damps it with the decay rate
  sigma = 16 mu / (rho d^2), about 5.2 1/s; set pipe.viscosity = 0 for an
  undamped oscillation.
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa, density: 860 kg/m^3}
components:
  left:  {type: hydraulic/Volume, V: 0.4 L, p0: 100.5 bar}
  pipe:  {type: hydraulic/InertiaPipe, length: 1 m, diameter: 10 mm, viscosity: 0.028 Pa*s, friction_factor: 0}
  right: {type: hydraulic/Volume, V: 0.1 L, p0: 99.5 bar}
nodes:
  left_end:  [left.port, pipe.a]
  right_end: [pipe.b, right.port]
simulation: {t_end: 0.06 s, method: BDF, rtol: 1e-9, atol: 1e-9, output_interval: 2e-5 s}
