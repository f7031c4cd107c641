schema_version: 1
circuit: mechanical_karnopp_sine
doc: >
  A 2 kg block with Coulomb friction of 50 N (static = kinetic, no Stribeck
  decay), viscous friction 5 N s/m and a Karnopp velocity band of 0.1 mm/s,
  pushed by F = 62.5 N sin(2 pi 1 Hz t). It sticks while |F| <= 50 N and
  slips in between: break-away when F first reaches +50 N (t = asin(0.8) /
  (2 pi) = 0.1476 s), sticks again when the velocity returns to zero (about
  0.441 s, where |F| = 22.5 N < 50 N holds it), breaks away backwards at
  F = -50 N (0.6476 s), and so on every half period
  (../shared/PUMP_MODEL.md section 7 in translational form).
components:
  force_wave: {type: control/Sine, amplitude: 62.5, frequency: 1 Hz}
  pusher:     {type: mechanical/translational/ForceSource}
  block:
    type: mechanical/translational/MassWithKarnoppFriction
    m: 2 kg
    f_static: 50 N
    f_coulomb: 50 N
    stribeck_decay: 0 s/m
    viscous_friction: 5 N*s/m
    v_threshold: 0.1 mm/s
    stick_relaxation_time: 1 ms
  position_sensor: {type: mechanical/translational/PositionSensor}
  record:     {type: control/SignalSink}
nodes:
  force:      [force_wave.output, pusher.force]
  push_side:  [pusher.flange, block.flange_a]
  other_side: [block.flange_b, position_sensor.flange]
  position:   [position_sensor.position, record.input]
simulation: {t_end: 1.6 s, method: BDF, rtol: 1e-8, atol: 1e-9, max_step: 0.2 ms}
