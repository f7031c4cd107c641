schema_version: 1
component: PrescribedAngle
doc: >
  Ideal angle drive (Modelica.Mechanics.Rotational.Sources.Position without
  the filter): its flange follows the input signal exactly, flange.phi =
  angle, with whatever torque that takes (flange.tau is the reaction, set by
  the node). Driving an inertia with it makes a kinematic constraint:
  hydronet differentiates it (index reduction), which needs the time
  derivative of the signal, so the signal must be differentiable (a sine, a
  smoothed table), not a step. This imposes the ideal-kinematic swash angle
  of PUMP_MODEL.md section 10.3 (a prescribed alpha(t)).
ports:
  flange: {domain: rotational, doc: "the driven flange (angle = the input signal)"}
  angle: {domain: input, unit: rad, doc: "prescribed angle of the flange [rad]"}
equations:
  - {name: prescribed_angle, eq: "flange.phi == angle"}
