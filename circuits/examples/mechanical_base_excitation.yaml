schema_version: 1
circuit: mechanical_base_excitation
doc: >
  Base excitation through prescribed motion, translational and rotational. A
  1 kg mass hangs on a spring (k = 1e4 N/m) whose other end follows a
  prescribed position y(t) = 1 mm sin(2 pi 5 Hz t), with a damper (d = 40
  N s/m, damping ratio 0.2) to the frame; in steady state it moves with the
  amplitude |X/Y| = k / sqrt((k - m w^2)^2 + (d w)^2) = 1.0989 at w = 2 pi 5
  Hz. A rotor (J = 0.01 kg m^2) on a torsion spring (c = 100 N m/rad) whose
  other end follows a prescribed angle 0.02 rad sin(2 pi 10 Hz t), with a
  damper (0.4 N m s/rad, damping ratio 0.2) to the housing, likewise:
  |Phi/Theta| = c / sqrt((c - J w^2)^2 + (d w)^2), 1.5260 at 10 Hz. The
  transients decay as exp(-20 t), so the response is periodic after about
  1 s.
components:
  base_motion:  {type: control/Sine, amplitude: 1e-3, frequency: 5 Hz}
  base:         {type: mechanical/translational/PrescribedPosition}
  spring:       {type: mechanical/translational/Spring, k: 1e4 N/m}
  body:         {type: mechanical/translational/Mass, m: 1 kg}
  damper:       {type: mechanical/translational/Damper, d: 40 N*s/m}
  frame:        {type: mechanical/translational/Fixed}
  shaft_motion: {type: control/Sine, amplitude: 0.02, frequency: 10 Hz}
  shaft_end:    {type: mechanical/rotational/PrescribedAngle}
  shaft:        {type: mechanical/rotational/Spring, c: 100 N*m/rad}
  rotor:        {type: mechanical/rotational/Inertia, J: 0.01 kg*m^2}
  rotor_damper: {type: mechanical/rotational/Damper, d: 0.4 N*m*s/rad}
  housing:      {type: mechanical/rotational/Fixed}
nodes:
  base_signal:  [base_motion.output, base.position]
  base_side:    [base.flange, spring.flange_a]
  body_side:    [spring.flange_b, body.flange_a]
  damper_side:  [body.flange_b, damper.flange_b]
  frame_side:   [damper.flange_a, frame.flange]
  shaft_signal: [shaft_motion.output, shaft_end.angle]
  shaft_side:   [shaft_end.flange, shaft.flange_a]
  rotor_side:   [shaft.flange_b, rotor.flange_a]
  rotor_damper_side: [rotor.flange_b, rotor_damper.flange_b]
  housing_side: [rotor_damper.flange_a, housing.flange]
simulation: {t_end: 1.3 s, method: BDF, rtol: 1e-9, atol: 1e-12, output_interval: 0.1 ms}
