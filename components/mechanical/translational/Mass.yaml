schema_version: 1
component: Mass
doc: >
  Rigid sliding mass m with two flanges (Modelica.Mechanics.Translational.
  Components.Mass). Both flanges are at the mass position s; Newton's second
  law with the sign rule of hydronet/domains.py (flange.f is the force acting
  ON the mass at that flange, in the +s direction): m dv/dt = flange_a.f +
  flange_b.f, ds/dt = v. This is the spool equation of motion of
  PUMP_MODEL.md section 9 (and the piston / swash-plate inertia of
  section 6) without the spring and damper, which are separate parts.
ports:
  flange_a: {domain: translational, doc: 'left flange, at the mass position s'}
  flange_b: {domain: translational, doc: 'right flange, at the mass position s'}
parameters:
  m: {unit: kg, min: 0, doc: mass of the sliding body}
  s0: {unit: m, default: 0, doc: start position of the mass}
  v0: {unit: m/s, default: 0, doc: start velocity of the mass (positive in the +s direction)}
variables:
  s: {unit: m, start: s0, nominal: 0.01, doc: position of the mass}
  v: {unit: m/s, start: v0, nominal: 0.1, doc: 'velocity of the mass, ds/dt'}
equations:
  - {name: position_a, eq: "flange_a.s == s"}
  - {name: position_b, eq: "flange_b.s == s"}
  - {name: kinematics, eq: "der(s) == v"}
  - {name: newton_second_law, eq: "m * der(v) == flange_a.f + flange_b.f"}
