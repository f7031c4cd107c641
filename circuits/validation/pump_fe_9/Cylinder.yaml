schema_version: 1
component: Cylinder
doc: >
  One cylinder of the pump-fe-9 benchmark (shared/BENCHMARKS.md, "chamber
  i"): a PistonChamber between its suction and delivery PortPlateOrifices.
  The suction port (window from th = 0) lets oil in from the suction line,
  mdot_s = mdot(p_suction, p_i, A_s(th)); the delivery port (window from
  th = pi) lets it out into the delivery volume, mdot_d = mdot(p_i, p1,
  A_d(th)). All three share the cylinder angle theta = shaft_speed * time +
  phase; the geometry, port timing and orifice constants are the defaults of
  the three parts, which are the benchmark's values.
ports:
  suction: {domain: hydraulic, doc: suction line (oil in through the suction port)}
  delivery: {domain: hydraulic, doc: delivery line (oil out through the delivery port)}
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: angular speed omega of the cylinder block}
  phase: {unit: rad, default: 0, doc: angle of this cylinder at time 0 (2 pi i / 9 for cylinder i)}
  p0: {unit: Pa, default: 1 bar, min: 0, doc: initial chamber pressure}
components:
  suction_port: {type: pump_fe_9/PortPlateOrifice, shaft_speed: shaft_speed, phase: phase, port_offset: 0 deg}
  chamber: {type: pump_fe_9/PistonChamber, shaft_speed: shaft_speed, phase: phase, p0: p0}
  delivery_port: {type: pump_fe_9/PortPlateOrifice, shaft_speed: shaft_speed, phase: phase, port_offset: 180 deg}
nodes:
  inlet: [suction, suction_port.a]
  displacement: [suction_port.b, chamber.port, delivery_port.a]
  outlet: [delivery_port.b, delivery]
