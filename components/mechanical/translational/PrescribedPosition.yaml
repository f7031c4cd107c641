schema_version: 1
component: PrescribedPosition
doc: >
  Ideal position drive (Modelica.Mechanics.Translational.Sources.Position
  without the filter): its flange follows the input signal exactly,
  flange.s = position, with whatever force that takes (flange.f is the
  reaction, set by the node). Driving a mass with it makes a kinematic
  constraint: hydronet differentiates it (index reduction), which needs the
  time derivative of the signal, so the signal must be differentiable (a
  sine, a smoothed table), not a step. Used to impose the ideal-kinematic
  swash motion of PUMP_MODEL.md section 10.3 on the translational
  side (actuator rod).
ports:
  flange: {domain: translational, doc: "the driven flange (position = the input signal)"}
  position: {domain: input, unit: m, doc: "prescribed position of the flange [m]"}
equations:
  - {name: prescribed_position, eq: "flange.s == position"}
