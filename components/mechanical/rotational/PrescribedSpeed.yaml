schema_version: 1
component: PrescribedSpeed
doc: >
  Ideal speed drive (Modelica.Mechanics.Rotational.Sources.Speed): its flange
  turns with the angular velocity given by the input signal, dphi/dt = speed,
  starting from the angle phi0, with whatever torque that takes (flange.tau
  is the reaction, set by the node). The angle is a state of this part, so the
  signal may be discontinuous. A shaft driven at constant speed (the pump
  shaft of PUMP_MODEL.md section 5, theta = omega t) is this part
  with a constant signal.
ports:
  flange: {domain: rotational, doc: "the driven flange (angular velocity = the input signal)"}
  speed: {domain: input, unit: rad/s, doc: "prescribed angular velocity of the flange, in the +phi direction [rad/s]"}
parameters:
  phi0: {unit: rad, default: 0, doc: "start angle of the flange"}
variables:
  phi: {unit: rad, start: phi0, nominal: 0.1, doc: "angle of the driven flange"}
equations:
  - {name: prescribed_speed, eq: "der(phi) == speed"}
  - {name: flange_angle, eq: "flange.phi == phi"}
