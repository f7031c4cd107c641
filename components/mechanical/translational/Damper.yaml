schema_version: 1
component: Damper
doc: >
  Linear massless viscous damper between two flanges (Modelica.Mechanics.
  Translational.Components.Damper). Its force is proportional to the rate of
  elongation: F = d d(flange_b.s - flange_a.s)/dt. With the sign rule of
  hydronet/domains.py (flange.f is the force acting ON the damper at that
  flange, +s direction) flange_b.f = F and flange_a.f = -F, so the damper
  resists any relative motion of its ends. The velocity comes from der() of the
  flange positions (chain rule), so the damper adds no state of its own. This
  is the viscous term 2 zeta omega_n dx_s/dt of the servo-valve spool
  (PUMP_MODEL.md section 9).
ports:
  flange_a: {domain: translational, doc: left end of the damper}
  flange_b: {domain: translational, doc: right end of the damper}
parameters:
  d: {unit: N*s/m, min: 0, doc: damping coefficient (force per relative velocity)}
variables:
  f: {unit: N, nominal: 100, doc: 'damper force F, positive when the damper is being lengthened'}
equations:
  - {name: viscous_law, eq: "f == d * der(flange_b.s - flange_a.s)"}
  - {name: force_at_b, eq: "flange_b.f == f"}
  - {name: massless, eq: "flange_a.f + flange_b.f == 0"}
