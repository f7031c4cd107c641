schema_version: 1
component: PositionSensor
doc: >
  Ideal position sensor (Modelica.Mechanics.Translational.Sensors.PositionSensor): its output signal is the absolute position of the flange
  it is attached to, and it exerts no force on it (flange.f = 0). It gives,
  for instance, the actuator stroke x_act of PUMP_MODEL.md section 6
  to a controller.
ports:
  flange: {domain: translational, doc: "the measured flange (no force acts on it)"}
  position: {domain: output, unit: m, doc: "absolute position of the flange [m]"}
equations:
  - {name: measured_position, eq: "position == flange.s"}
  - {name: no_force, eq: "flange.f == 0"}
