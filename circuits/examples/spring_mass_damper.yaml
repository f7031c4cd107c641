schema_version: 1
circuit: spring_mass_damper
doc: >
  A 1 kg mass between two walls: a spring (k = 10 kN/m) ties it to the left
  wall, a damper (d = 20 N s/m) to the right one. Released 10 mm from the
  spring's rest position, it rings down as m s'' + d s' + k s = 0: undamped
  natural frequency sqrt(k/m) = 100 rad/s, damping ratio d / (2 sqrt(k m)) =
  0.1, damped frequency 100 sqrt(1 - 0.01) = 99.5 rad/s (15.8 Hz) and
  logarithmic decrement 2 pi 0.1 / sqrt(0.99) = 0.631 per period.
components:
  left_wall:  {type: mechanical/translational/Fixed, s0: 0 m}
  spring:     {type: mechanical/translational/Spring, k: 10 kN/m}
  body:       {type: mechanical/translational/Mass, m: 1 kg, s0: 10 mm, v0: 0 m/s}
  damper:     {type: mechanical/translational/Damper, d: 20 N*s/m}
  right_wall: {type: mechanical/translational/Fixed, s0: 0.2 m}
nodes:
  anchor:       [left_wall.flange, spring.flange_a]
  spring_end:   [spring.flange_b, body.flange_a]
  damper_end:   [body.flange_b, damper.flange_a]
  damper_mount: [damper.flange_b, right_wall.flange]
simulation: {t_end: 0.5 s, method: BDF, rtol: 1e-8, atol: 1e-8}
