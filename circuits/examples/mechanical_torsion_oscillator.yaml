schema_version: 1
circuit: mechanical_torsion_oscillator
doc: >
  A rotor (J = 0.01 kg m^2) on a torsion spring (c = 1000 N m/rad) and a
  viscous damper (d = 0.2 N m s/rad) to the housing, released at 0.01 rad
  from rest. It rings down as J phi'' + d phi' + c phi = 0: undamped natural
  frequency sqrt(c/J) = 316.23 rad/s, damping ratio d / (2 sqrt(c J)) =
  0.0316, damped frequency 316.07 rad/s (50.30 Hz), envelope decay rate
  d / (2 J) = 10 1/s. The angle sensor gives the rotor angle as a signal.
components:
  housing: {type: mechanical/rotational/Fixed, phi0: 0 rad}
  spring:  {type: mechanical/rotational/Spring, c: 1000 N*m/rad}
  damper:  {type: mechanical/rotational/Damper, d: 0.2 N*m*s/rad}
  rotor:   {type: mechanical/rotational/Inertia, J: 0.01 kg*m^2, phi0: 0.01 rad, w0: 0 rad/s}
  free_end: {type: mechanical/rotational/Free}
  sensor:  {type: mechanical/rotational/AngleSensor}
  record:  {type: control/SignalSink}
nodes:
  mount:      [housing.flange, spring.flange_a, damper.flange_a]
  rotor_side: [spring.flange_b, damper.flange_b, rotor.flange_a]
  rotor_end:  [rotor.flange_b, free_end.flange, sensor.flange]
  rotor_angle: [sensor.angle, record.input]
simulation: {t_end: 0.3 s, method: BDF, rtol: 1e-9, atol: 1e-10}
