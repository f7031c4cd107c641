schema_version: 1
component: Spring
doc: >
  Linear massless spring between two flanges (Modelica.Mechanics.
  Translational.Components.Spring). Its force is proportional to its
  elongation beyond the unstretched length: F = k (flange_b.s - flange_a.s -
  s_rel0). With the sign rule of hydronet/domains.py (flange.f is the force
  acting ON the spring at that flange, +s direction) the world pulls flange_b
  with +F and flange_a with -F, so a stretched spring pulls whatever is
  attached at flange_b back towards flange_a. This is the spring term of the
  servo-valve spool (PUMP_MODEL.md section 9) and of the bias spring
  of section 6.
ports:
  flange_a: {domain: translational, doc: left end of the spring}
  flange_b: {domain: translational, doc: right end of the spring}
parameters:
  k: {unit: N/m, min: 0, doc: spring stiffness}
  s_rel0: {unit: m, default: 0, doc: unstretched length (flange_b.s - flange_a.s at zero force)}
variables:
  f: {unit: N, nominal: 100, doc: 'spring force F, positive when the spring is stretched'}
equations:
  - {name: hooke_law, eq: "f == k * (flange_b.s - flange_a.s - s_rel0)"}
  - {name: force_at_b, eq: "flange_b.f == f"}
  - {name: massless, eq: "flange_a.f + flange_b.f == 0"}
