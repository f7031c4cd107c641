schema_version: 1
component: ConstantTorque
doc: >
  Constant torque tau applied to whatever is attached to its flange, in the
  +phi direction (Modelica.Mechanics.Rotational.Sources.ConstantTorque): the
  parameter variant of TorqueSource. The part feels the reaction,
  flange.tau = -tau (sign rule of hydronet/domains.py). For example the
  cylinder-block spring torque T_k = F_k e of PUMP_MODEL.md
  section 6 (seed Eq. 16), which the spec keeps constant.
ports:
  flange: {domain: rotational, doc: "the flange the torque acts on (+phi direction)"}
parameters:
  tau: {unit: N*m, doc: "torque applied to the attached part, in the +phi direction"}
equations:
  - {name: applied_torque, eq: "flange.tau == -tau"}
