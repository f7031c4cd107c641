schema_version: 1
circuit: mechanical_karnopp_ramp
doc: >
  A 2 kg block with Karnopp friction (static 50 N, Coulomb 30 N, Stribeck
  decay 20 s/m, viscous 10 N s/m, velocity band 0.1 mm/s) under a force that
  rises at 100 N/s from zero (../shared/PUMP_MODEL.md section 7 in
  translational form). It stays stuck, with zero velocity, until the force
  reaches the static maximum at t = 50 N / (100 N/s) = 0.5 s, breaks away,
  and then slides with m dv/dt = F - [30 N + 20 N exp(-20 s/m |v|)] - 10 N s/m v.
  Inside the velocity band the stick relaxation (1 ms) adds at most
  m v_threshold / tau_st = 0.2 N. The RHS is discontinuous, hence the small
  max_step.
components:
  force_ramp: {type: control/Ramp, height: 200, duration: 2 s}
  pusher:     {type: mechanical/translational/ForceSource}
  block:
    type: mechanical/translational/MassWithKarnoppFriction
    m: 2 kg
    f_static: 50 N
    f_coulomb: 30 N
    stribeck_decay: 20 s/m
    viscous_friction: 10 N*s/m
    v_threshold: 0.1 mm/s
    stick_relaxation_time: 1 ms
  free_side:  {type: mechanical/translational/Free}
nodes:
  force:      [force_ramp.output, pusher.force]
  push_side:  [pusher.flange, block.flange_a]
  other_side: [block.flange_b, free_side.flange]
simulation: {t_end: 1 s, method: BDF, rtol: 1e-8, atol: 1e-9, max_step: 0.2 ms}
