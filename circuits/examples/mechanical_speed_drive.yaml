schema_version: 1
circuit: mechanical_speed_drive
doc: >
  A belt moving at a prescribed 0.5 m/s drags a 2 kg slider, initially at
  rest, through a viscous coupling d = 8 N s/m; the slider's other side is
  free. Its velocity approaches the belt speed as v(t) = 0.5 m/s (1 -
  exp(-d t / m)), time constant m / d = 0.25 s.
components:
  belt_speed: {type: control/Constant, value: 0.5}
  belt:       {type: mechanical/translational/PrescribedSpeed, s0: 0 m}
  coupling:   {type: mechanical/translational/Damper, d: 8 N*s/m}
  slider:     {type: mechanical/translational/Mass, m: 2 kg}
  free_side:  {type: mechanical/translational/Free}
nodes:
  speed:      [belt_speed.output, belt.speed]
  belt_side:  [belt.flange, coupling.flange_a]
  slider_side: [coupling.flange_b, slider.flange_a]
  free_end:   [slider.flange_b, free_side.flange]
simulation: {t_end: 1 s, method: BDF, rtol: 1e-9, atol: 1e-12, output_interval: 1 ms}
