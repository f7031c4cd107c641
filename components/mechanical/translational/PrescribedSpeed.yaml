schema_version: 1
component: PrescribedSpeed
doc: >
  Ideal speed drive (Modelica.Mechanics.Translational.Sources.Speed): its
  flange moves with the velocity given by the input signal, ds/dt = speed,
  starting from the position s0, with whatever force that takes (flange.f is
  the reaction, set by the node). The position is a state of this part, so the
  signal may be discontinuous (a step in speed is a kink in position).
ports:
  flange: {domain: translational, doc: "the driven flange (velocity = the input signal)"}
  speed: {domain: input, unit: m/s, doc: "prescribed velocity of the flange, in the +s direction [m/s]"}
parameters:
  s0: {unit: m, default: 0, doc: "start position of the flange"}
variables:
  s: {unit: m, start: s0, nominal: 0.01, doc: "position of the driven flange"}
equations:
  - {name: prescribed_speed, eq: "der(s) == speed"}
  - {name: flange_position, eq: "flange.s == s"}
