schema_version: 1
component: Damper
doc: >
  Linear massless rotational damper between two flanges (Modelica.Mechanics.Rotational.Components.Damper). Its torque is proportional to the relative
  angular velocity: tau = d d(flange_b.phi - flange_a.phi)/dt, with
  flange_b.tau = tau and flange_a.tau = -tau (sign rule of
  hydronet/domains.py), so it resists any relative rotation of its ends. The
  velocity comes from der() of the flange angles (chain rule), so the damper
  adds no state of its own. It is the viscous term C d(alpha)/dt of the swash
  plate bearing (PUMP_MODEL.md section 7) when the bearing is
  modelled without stick-slip.
ports:
  flange_a: {domain: rotational, doc: "first end of the damper"}
  flange_b: {domain: rotational, doc: "second end of the damper"}
parameters:
  d: {unit: N*m*s/rad, min: 0, doc: "rotational damping coefficient (torque per relative angular velocity)"}
variables:
  tau: {unit: N*m, nominal: 10, doc: "damper torque, positive when flange_b turns faster than flange_a"}
equations:
  - {name: viscous_law, eq: "tau == d * der(flange_b.phi - flange_a.phi)"}
  - {name: torque_at_b, eq: "flange_b.tau == tau"}
  - {name: massless, eq: "flange_a.tau + flange_b.tau == 0"}
