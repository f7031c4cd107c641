schema_version: 1
component: ForceSource
doc: >
  Ideal force source driven by a signal (Modelica.Mechanics.Translational.Sources.Force): it pushes whatever is attached to its flange with the force
  given by the input signal, in the +s direction, whatever the flange does.
  With the sign rule of hydronet/domains.py (flange.f is the force acting ON
  this part) the source itself feels the reaction: flange.f = -force. The
  reaction is taken by the frame, so the source needs no support flange. It
  applies the external loads of PUMP_MODEL.md section 6 (actuator
  force p A, spring preload) when they are computed elsewhere; use
  ConstantForce for a fixed value.
ports:
  flange: {domain: translational, doc: "the flange the force acts on (+s direction)"}
  force: {domain: input, unit: N, doc: "force applied to the attached part, in the +s direction [N]"}
equations:
  - {name: applied_force, eq: "flange.f == -force"}
