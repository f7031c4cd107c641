schema_version: 1
component: Inertia
doc: >
  Rigid body turning about a fixed axis with moment of inertia J and two
  flanges (Modelica.Mechanics.Rotational.Components.Inertia). Both flanges are
  at the body angle phi; Newton's second law for rotation with the sign rule
  of hydronet/domains.py (flange.tau is the torque acting ON the body at that
  flange, in the +phi direction): J dw/dt = flange_a.tau + flange_b.tau,
  dphi/dt = w. This is the left-hand side J d2(alpha)/dt2 of the swash-plate
  equation of motion, PUMP_MODEL.md section 6 (seed Eq. 12), without
  the friction torque T_a; use InertiaWithFriction for the body with Karnopp
  friction (section 7).
ports:
  flange_a: {domain: rotational, doc: "first flange, at the body angle phi"}
  flange_b: {domain: rotational, doc: "second flange, at the body angle phi"}
parameters:
  J: {unit: kg*m^2, min: 0, doc: "moment of inertia about the axis of rotation"}
  phi0: {unit: rad, default: 0, doc: "start angle of the body"}
  w0: {unit: rad/s, default: 0, doc: "start angular velocity of the body (positive in the +phi direction)"}
variables:
  phi: {unit: rad, start: phi0, nominal: 0.1, doc: "angle of the body"}
  w: {unit: rad/s, start: w0, nominal: 1, doc: "angular velocity of the body, dphi/dt"}
equations:
  - {name: angle_a, eq: "flange_a.phi == phi"}
  - {name: angle_b, eq: "flange_b.phi == phi"}
  - {name: kinematics, eq: "der(phi) == w"}
  - {name: newton_second_law, eq: "J * der(w) == flange_a.tau + flange_b.tau"}
