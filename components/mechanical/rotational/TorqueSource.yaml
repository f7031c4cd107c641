schema_version: 1
component: TorqueSource
doc: >
  Ideal torque source driven by a signal (Modelica.Mechanics.Rotational.Sources.Torque): it turns whatever is attached to its flange with the torque
  given by the input signal, in the +phi direction, whatever the flange does.
  With the sign rule of hydronet/domains.py (flange.tau is the torque acting
  ON this part) the source feels the reaction, flange.tau = -torque, which the
  housing takes. It applies the external torques of the swash-plate balance of
  PUMP_MODEL.md section 6 (piston torque sum, actuator and spring
  torques) when they are computed elsewhere; use ConstantTorque for a fixed
  value.
ports:
  flange: {domain: rotational, doc: "the flange the torque acts on (+phi direction)"}
  torque: {domain: input, unit: N*m, doc: "torque applied to the attached part, in the +phi direction [N*m]"}
equations:
  - {name: applied_torque, eq: "flange.tau == -torque"}
