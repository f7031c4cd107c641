schema_version: 1
component: Spring
doc: >
  Linear massless torsion spring between two flanges (Modelica.Mechanics.Rotational.Components.Spring). Its torque is proportional to the relative
  twist beyond the unstressed value: tau = c (flange_b.phi - flange_a.phi -
  phi_rel0). With the sign rule of hydronet/domains.py (flange.tau is the
  torque acting ON the spring at that flange, +phi direction) flange_b.tau =
  tau and flange_a.tau = -tau, so a twisted spring turns whatever is attached
  at flange_b back towards flange_a. It is the restoring part of the end-stop
  and spring torques of PUMP_MODEL.md section 6 in their simplest,
  linear form.
ports:
  flange_a: {domain: rotational, doc: "first end of the spring"}
  flange_b: {domain: rotational, doc: "second end of the spring"}
parameters:
  c: {unit: N*m/rad, min: 0, doc: "torsional stiffness (torque per relative angle)"}
  phi_rel0: {unit: rad, default: 0, doc: "unstressed relative angle (flange_b.phi - flange_a.phi at zero torque)"}
variables:
  tau: {unit: N*m, nominal: 10, doc: "spring torque, positive when flange_b is turned ahead of flange_a beyond phi_rel0"}
equations:
  - {name: hooke_law, eq: "tau == c * (flange_b.phi - flange_a.phi - phi_rel0)"}
  - {name: torque_at_b, eq: "flange_b.tau == tau"}
  - {name: massless, eq: "flange_a.tau + flange_b.tau == 0"}
