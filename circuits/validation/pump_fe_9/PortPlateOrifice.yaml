schema_version: 1
component: PortPlateOrifice
doc: >
  One kidney port of the valve plate of the pump-fe-9 benchmark, as seen by
  one cylinder (shared/BENCHMARKS.md, "port plate" and "orifice"): an
  orifice whose area follows the shaft angle. The cylinder's angle is
  theta = shaft_speed * time + phase; the port sees th = (theta -
  port_offset) mod 2 pi, so port_offset = 0 is the suction port, which is
  open while the piston moves out (th in (dth, pi - dth)), and port_offset =
  pi is the delivery port (A_d(th) = A_s(th - pi)). The area ramps linearly
  over ramp_angle after a dead angle dth at each end of the window:
  area = max_area * clip(min(th - dth, pi - dth - th) / ramp, 0, 1). Outside
  the window the port is shut (area 0, no flow, an all-zero Jacobian
  column while the other port is shut too). The flow is the TurbulentOrifice
  law with this area: m_flow = Cd * area * sqrt(2 rho((a.p + b.p) / 2)) *
  dp / (dp^2 + dp_tr^2)^(1/4), m_flow > 0 from a to b.
extends: hydraulic/PartialTwoPort
parameters:
  shaft_speed: {unit: rad/s, default: 1500 rpm, min: 0, doc: angular speed omega of the cylinder block}
  phase: {unit: rad, default: 0, doc: angle of this cylinder at time 0 (2 pi i / 9 for cylinder i)}
  port_offset: {unit: rad, default: 0, doc: "angle at which this port's window starts: 0 for suction, pi for delivery"}
  max_area: {unit: m^2, default: 2.0e-4, min: 0, doc: fully open port area A_max}
  dead_angle: {unit: rad, default: 8 deg, min: 0, doc: "angle dth after each dead centre before the port starts to open"}
  ramp_angle: {unit: rad, default: 10 deg, min: 0, doc: angle over which the area grows from 0 to A_max}
  discharge_coefficient: {unit: "1", default: 0.7, min: 0, max: 1, doc: discharge coefficient Cd}
  transition_pressure: {unit: Pa, default: 10 kPa, min: 0, doc: "pressure drop dp_tr below which rr(dp) turns linear"}
variables:
  angle: {unit: rad, doc: "angle th of the cylinder relative to this port's window, in [0, 2 pi)"}
  area: {unit: m^2, doc: open flow area of the port}
equations:
  - {name: port_angle, eq: "angle == mod(shaft_speed * time + phase - port_offset, 2 * pi)"}
  - {name: port_area, eq: "area == max_area * clip(min(angle - dead_angle, pi - dead_angle - angle) / ramp_angle, 0, 1)"}
  - name: orifice_law
    eq: "m_flow == discharge_coefficient * area * sqrt(2 * fluid.rho((a.p + b.p) / 2)) * dp / (dp**2 + transition_pressure**2)**(1/4)"
