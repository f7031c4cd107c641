schema_version: 1
component: VariableVolume
doc: >
  Chamber of compressible fluid closed by a moving wall (a piston) that a
  translational flange drives. It is the filling-and-emptying volume of
  PUMP_MODEL.md section 3 (seed Eq. 5) with dV/dt from the flange,
  as the displacement actuator chamber of section 8. Sign choice: the chamber grows when the flange moves in +s,
  V = dead_volume + area flange.s (flange.s = 0 is the position where only the
  dead volume is left; keep flange.s > -dead_volume/area, e.g. with an end
  stop). Continuity: der(p) = (dp/drho)/V (m_flow - rho area der(flange.s)),
  with m_flow the net mass flow in through the port. The fluid pushes the wall
  in +s with force = (p - ambient_pressure) area (only forces use pressure
  relative to the case, PUMP_MODEL.md units note); with the sign rule
  (flange.f is the force acting ON this part at the flange) that is
  flange.f = -force, so a mass connected to the flange is pushed in +s. The
  flange velocity comes from der(flange.s), so the part adds one state, p.
ports:
  port: {domain: hydraulic, doc: the fluid connection of the chamber}
  flange: {domain: translational, doc: 'the moving wall; the chamber grows when flange.s increases'}
parameters:
  area: {unit: m^2, min: 0, doc: 'wall (piston) area A on which the pressure acts'}
  dead_volume: {unit: m^3, min: 0, doc: 'fluid volume left at flange.s = 0 (chamber dead volume plus connecting line, V_act0 of section 8)'}
  ambient_pressure: {unit: Pa, default: 1 bar, min: 0, doc: 'absolute pressure on the other side of the wall (the case pressure p_case, section 11.4)'}
  p0: {unit: Pa, default: 1 bar, min: 0, doc: initial absolute pressure in the chamber}
variables:
  p: {unit: Pa, start: p0, nominal: 1e5, doc: absolute pressure in the chamber}
  V: {unit: m^3, nominal: 1e-5, doc: 'fluid volume of the chamber, dead_volume + area flange.s'}
  force: {unit: N, nominal: 1000, doc: 'pressure force of the fluid on the wall, (p - ambient_pressure) area, pushing in +s'}
equations:
  - {name: chamber_volume, eq: "V == dead_volume + area * flange.s"}
  - {name: mass_balance, eq: "der(p) == fluid.dp_drho(p) / V * (port.m_flow - fluid.rho(p) * area * der(flange.s))"}
  - {name: port_pressure, eq: "port.p == p"}
  - {name: pressure_force, eq: "force == (p - ambient_pressure) * area"}
  - {name: force_on_flange, eq: "flange.f == -force"}
