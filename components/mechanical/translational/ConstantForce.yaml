schema_version: 1
component: ConstantForce
doc: >
  Constant force f applied to whatever is attached to its flange, in the +s
  direction (Modelica.Mechanics.Translational.Sources.ConstantForce): the
  parameter variant of ForceSource. With the sign rule of hydronet/domains.py
  the part feels the reaction, flange.f = -f, which the frame takes. A dead
  load or a fixed preload such as the block-spring force F_k of
  PUMP_MODEL.md section 6.
ports:
  flange: {domain: translational, doc: "the flange the force acts on (+s direction)"}
parameters:
  f: {unit: N, doc: "force applied to the attached part, in the +s direction"}
equations:
  - {name: applied_force, eq: "flange.f == -f"}
