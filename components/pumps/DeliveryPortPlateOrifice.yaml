schema_version: 1
component: DeliveryPortPlateOrifice
doc: >
  The passage between one cylinder (a) and the delivery kidney (b) of the
  port plate, pumps/PortPlateOrifice (area law of section 11.3, orifice law
  of section 2), with the force this cylinder's port exerts on the fluid
  column of the delivery cavity, PUMP_MODEL.md section 4 (seed Eq. 6-10):
  F = Omega_ci (p_ci - p_1M) + rho_ci Omega_ci c_ci |c_ci|, p_ci = a.p,
  p_1M = b.p, Omega_ci = open_area, rho_ci = rho(p_ci), and c_ci the signed
  mean velocity through the open area in the cylinder's density,
  c_ci = m_flow / (rho_ci Omega_ci) = (rho(p_lo) / rho_ci) c_Omega
  (c_Omega = velocity of the orifice law, so there is no division by the
  area), set to 0 while the port is closed (section 2). The first term is the
  port-pressure part of sum p_ci Omega_ci + Delta_Omega p_1M once
  Omega_1M (p_1M - p_2M) is taken out (section 4 identity, in
  hydraulic/DeliveryVolumeWithInertia); the second is the jet momentum flux
  Q_e of the seed, with c|c| (A5). Sign convention: F > 0 pushes the column
  along the flow axis xi, towards the pump outlet (+s of the flange). By the
  sign rule (flange.f = force acting ON this part) the column pushes back,
  column.f = -F, so in a node of the cylinders' column flanges with the
  column flange of hydraulic/DeliveryVolumeWithInertia that part receives
  the sum of the F. This part does not fix column.s (the volume part does).
extends: pumps/PartialPortPlateOrifice
ports:
  column: {domain: translational, doc: 'the delivery fluid column (its force collector); column.f = -F, the reaction of the force this port exerts on it along +xi'}
variables:
  jet_velocity: {unit: m/s, nominal: 10, doc: 'c_ci, signed mean velocity through the open area in the cylinder density, positive into the delivery cavity; 0 when closed'}
  jet_force: {unit: N, nominal: 100, doc: 'F = Omega_ci (p_ci - p_1M) + rho_ci Omega_ci c_ci |c_ci|, force on the column along +xi'}
equations:
  - name: jet_velocity
    eq: "jet_velocity == (fluid.rho(min(a.p, b.p)) / fluid.rho(a.p) * velocity if open_area > 0 else 0)"
  - name: column_force
    eq: "jet_force == open_area * (a.p - b.p) + fluid.rho(a.p) * open_area * jet_velocity * abs(jet_velocity)"
  - {name: column_reaction, eq: "column.f == -jet_force"}
