schema_version: 1
component: DeliveryVolumeWithInertia
doc: >
  The delivery cavity V_1M of an axial piston pump with the fluid inertia of
  its outflow, PUMP_MODEL.md sections 3 and 4 (seed Eq. 5-10 and the last
  line of system 11). The fluid in V_1M is one body moving along the mean
  flow axis xi (from the port plate, the `inlet` side, towards the delivery
  port, the `outlet` side) with the mean velocity c_1M through the outlet
  face of area Omega_1M. Two states, the pressure p_1M and c_1M.
  Continuity (section 3): V_1M dp_1M/dt = (dp/drho) (m_in - m_1M) with
  m_in = inlet.m_flow (the sum of the cylinders' delivery flows m_CM,i when
  they join the inlet node) and m_1M = rho_1M Omega_1M c_1M out through the
  outlet. Momentum along xi (section 4, seed Eq. 6-10, with
  Delta_Omega' = 0, a constant-area control volume): using
  sum p_ci Omega_ci + Delta_Omega p_1M - p_2M Omega_1M
  = Omega_1M (p_1M - p_2M) + sum Omega_ci (p_ci - p_1M),
  rho_1M V_1M dc_1M/dt = F_column - rho_1M Omega_1M c_1M |c_1M|
  + Omega_1M (p_1M - p_2M) - V_1M c_1M drho_1M/dt, with p_2M = outlet.p and
  V_1M drho_1M/dt = m_in - m_1M (exact for a fixed volume, so no second
  derivative of p is needed). F_column = sum over the cylinders of
  Omega_ci (p_ci - p_1M) + rho_ci Omega_ci c_ci |c_ci| (their jet momentum
  and port-pressure forces, pumps/DeliveryPortPlateOrifice) arrives through
  the translational flange `column` as column.f: by the sign rule
  (column.f = force acting ON this part in +s) a force along +s is a force
  along +xi, towards the outlet. The flange is a force collector, not a
  moving body: its position is held at column.s = 0 (the displacement of
  the column is not needed by any equation, and integrating it would add an
  unbounded state); connect mechanical/translational/Free to it when no
  force acts. Without F_column and the drho/dt and momentum-flux terms this
  is the lumped inertance rho L dc/dt = dp, L = V_1M / Omega_1M (4 cm for the
  section 11.4 set), and with a downstream volume V_2M it resonates at
  f = (1/2 pi) sqrt(Omega_1M (dp/drho) (1/V_1M + 1/V_2M) / L), about 5.7 kHz
  for section 11. The momentum flux is rho Omega c|c| (seed, A5), so
  back-flow is damped like a quadratic loss. Any fluid works.
ports:
  inlet: {domain: hydraulic, doc: 'delivery-kidney side of V_1M (pressure p_1M), where the cylinders deliver'}
  outlet: {domain: hydraulic, doc: 'delivery port of the pump, towards V_2M (pressure p_2M)'}
  column: {domain: translational, doc: 'force collector of the fluid column: column.f is the sum of the forces the cylinders exert on it along the flow axis xi (+s = towards the outlet); column.s = 0'}
parameters:
  V: {unit: m^3, default: 40 cm^3, min: 0, doc: 'V_1M, volume of the delivery cavity (section 11.4)'}
  area: {unit: m^2, default: 1000 mm^2, min: 0, doc: 'Omega_1M, outlet-face area of the control volume; must be at least the largest sum of open delivery-port areas (section 4)'}
  p0: {unit: Pa, default: 150 bar, min: 0, doc: 'initial absolute pressure p_1M (section 10.5: p_ref)'}
  velocity_start: {unit: m/s, default: 0, doc: 'initial mean velocity c_1M towards the outlet'}
variables:
  p: {unit: Pa, start: p0, nominal: 1e5, doc: 'absolute pressure p_1M in the delivery cavity'}
  velocity: {unit: m/s, start: velocity_start, nominal: 1, doc: 'c_1M, mean velocity of the column through Omega_1M, positive towards the outlet'}
  density: {unit: kg/m^3, nominal: 860, doc: 'rho_1M = rho(p_1M)'}
  m_flow: {unit: kg/s, nominal: 1, doc: 'm_1M = rho_1M Omega_1M c_1M, mass flow out through the outlet'}
equations:
  - {name: cavity_density, eq: "density == fluid.rho(p)"}
  - {name: outlet_mass_flow, eq: "m_flow == density * area * velocity"}
  - {name: outlet_flow, eq: "outlet.m_flow == -m_flow"}
  - {name: inlet_pressure, eq: "inlet.p == p"}
  - name: mass_balance
    doc: "section 3, delivery cavity: V_1M dp_1M/dt = (dp/drho) (m_in - m_1M)"
    eq: "der(p) == fluid.dp_drho(p) / V * (inlet.m_flow - m_flow)"
  - name: momentum_balance
    doc: "section 4 with the identity of the port-pressure terms and V_1M drho/dt = m_in - m_1M"
    eq: >-
      density * V * der(velocity) == column.f - density * area * velocity * abs(velocity)
      + area * (p - outlet.p) - velocity * (inlet.m_flow - m_flow)
  - {name: force_collector, eq: "column.s == 0"}
