schema_version: 1
component: PistonChamber
doc: >
  Displacement chamber of one piston of an axial piston pump at a fixed
  swash angle, as in the pump-fe-9 benchmark (shared/BENCHMARKS.md,
  "kinematics" and "volume k"). The cylinder angle is theta = shaft_speed *
  time + phase; the chamber volume is V = V_dead + K_V (1 - cos theta) with
  the volume amplitude K_V = A_p R tan(alpha), A_p = pi d^2 / 4, so V is
  smallest at theta = 0 and largest at theta = pi, and dV/dt = K_V omega
  sin theta. Mass balance of the oil in the chamber, d(rho V)/dt = m_flow
  (m_flow into the chamber through its port), with dp/drho from the fluid:
  dp/dt = (dp/drho) / V * (m_flow - rho dV/dt), which for the exponential
  oil (dp/drho = B / rho) is the benchmark's dp/dt = B / V (m_flow / rho -
  dV/dt).
extends: hydraulic/PartialOnePort
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: angular speed omega of the cylinder block}
  phase: {unit: rad, default: 0, doc: angle of this cylinder at time 0 (2 pi i / 9 for cylinder i)}
  piston_diameter: {unit: m, default: 20 mm, min: 0, doc: piston diameter d}
  pitch_radius: {unit: m, default: 42 mm, min: 0, doc: radius R of the circle of the cylinder bores}
  swash_angle: {unit: rad, default: 12.7 deg, min: 0, max: 1.5, doc: fixed swash plate angle alpha}
  dead_volume: {unit: m^3, default: 1.5e-5, min: 0, doc: chamber volume V_dead at theta = 0 (outer dead centre)}
  volume_amplitude: {unit: m^3, default: "pi * piston_diameter**2 / 4 * pitch_radius * tan(swash_angle)", min: 0, doc: "K_V = A_p R tan(alpha): half the displaced volume per revolution"}
  p0: {unit: Pa, default: 1 bar, min: 0, doc: initial chamber pressure}
variables:
  p: {unit: Pa, start: p0, nominal: 1e5, doc: absolute pressure in the chamber}
  volume: {unit: m^3, doc: chamber volume V}
  volume_rate: {unit: m^3/s, doc: rate of change dV/dt of the chamber volume}
equations:
  - {name: chamber_volume, eq: "volume == dead_volume + volume_amplitude * (1 - cos(shaft_speed * time + phase))"}
  - {name: chamber_volume_rate, eq: "volume_rate == volume_amplitude * shaft_speed * sin(shaft_speed * time + phase)"}
  - {name: mass_balance, eq: "der(p) == fluid.dp_drho(p) / volume * (port.m_flow - fluid.rho(p) * volume_rate)"}
  - {name: port_pressure, eq: "port.p == p"}
