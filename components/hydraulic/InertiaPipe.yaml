schema_version: 1
component: InertiaPipe
doc: >
  Lumped pipe (or channel) with fluid inertia and friction but no storage: the
  mass flow from a to b is a state. Momentum balance of the fluid column of
  length L and cross-section A (the lumped inertance of PUMP_MODEL.md
  section 4, rho L dc/dt = dp, with m_flow = rho A c and drho/dt neglected):
  (L/A) der(m_flow) = (a.p - b.p) - dp_friction. The friction drop is the sum
  of a laminar term (Hagen-Poiseuille, dp = 128 mu L Q / (pi d^4)) and a
  turbulent term (Darcy-Weisbach, dp = f (L/d) rho c|c| / 2), with
  Q = m_flow/rho and c = Q/A; set viscosity or friction_factor to 0 to remove
  one. The sum is the usual lumped approximation: the laminar term dominates at
  low Reynolds number, the quadratic one at high. rho is the fluid density at
  the mean pressure (a.p + b.p)/2. Compressibility belongs to the volumes at
  its ends: two volumes joined by this pipe form a Helmholtz resonator with
  omega^2 = (dp/drho) A (1/V1 + 1/V2) / L. Any fluid works.
extends: hydraulic/PartialTwoPort
parameters:
  length: {unit: m, min: 0, doc: length L of the fluid column}
  diameter: {unit: m, min: 0, doc: 'inner (hydraulic) diameter d, used by both friction terms'}
  area: {unit: m^2, default: "pi * diameter**2 / 4", min: 0, doc: 'cross-section A of the column (default: a circle of the diameter)'}
  viscosity: {unit: Pa*s, default: 0.028, min: 0, doc: 'dynamic viscosity mu of the fluid (ISO VG 46 at 47-50 C, section 11.1); 0 removes the laminar term'}
  friction_factor: {unit: 1, default: 0, min: 0, max: 1, doc: 'Darcy friction factor f of the turbulent term (about 0.02-0.04 for hydraulic hoses at Re = 1e4-1e5); 0 removes it'}
  m_flow_start: {unit: kg/s, default: 0, doc: initial mass flow from a to b}
variables:
  m_flow: {unit: kg/s, start: m_flow_start, nominal: 0.1, doc: 'mass flow from a to b (a state)'}
  density: {unit: kg/m^3, nominal: 860, doc: 'fluid density at the mean pressure (a.p + b.p)/2'}
  dp_friction: {unit: Pa, nominal: 1e5, doc: 'pressure drop by friction, in the direction of the flow'}
equations:
  - {name: mean_density, eq: "density == fluid.rho((a.p + b.p) / 2)"}
  - name: friction_drop
    eq: >-
      dp_friction == 128 * viscosity * length * m_flow / (pi * diameter**4 * density)
      + friction_factor * length / diameter * m_flow * abs(m_flow) / (2 * density * area**2)
  - {name: momentum_balance, eq: "length / area * der(m_flow) == dp - dp_friction"}
