schema_version: 1
component: AngleSensor
doc: >
  Ideal angle sensor (Modelica.Mechanics.Rotational.Sensors.AngleSensor): its
  output signal is the absolute angle of the flange it is attached to, and it
  exerts no torque on it (flange.tau = 0). It gives the swash angle alpha of
  PUMP_MODEL.md section 6 to the displacement controller and to the
  piston kinematics of section 5.
ports:
  flange: {domain: rotational, doc: "the measured flange (no torque acts on it)"}
  angle: {domain: output, unit: rad, doc: "absolute angle of the flange [rad]"}
equations:
  - {name: measured_angle, eq: "angle == flange.phi"}
  - {name: no_torque, eq: "flange.tau == 0"}
