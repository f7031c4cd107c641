schema_version: 1
circuit: mechanical_swash_plate_friction
doc: >
  The swash plate on its cradle bearing with the Karnopp friction and the
  parameters of ../shared/PUMP_MODEL.md sections 7 and 11.5 (J = 0.008 kg m^2,
  T_s,max = 30 N m, T_c = 20 N m, c_v = 10 s/rad, C = 2 N m s/rad,
  alpha_dot_th = 5e-3 rad/s, tau_st = 0.2 ms), between its end stops at 0 and
  alpha_max = 17.92 deg, under a net torque rising at 60 N m/s from zero. It
  holds still at 0.1 rad until the torque reaches 30 N m at t = 0.5 s, then
  slips towards alpha_max.
components:
  torque_ramp: {type: control/Ramp, height: 60, duration: 1 s}
  actuator:    {type: mechanical/rotational/TorqueSource}
  plate:       {type: mechanical/rotational/InertiaWithKarnoppFriction, J: 0.008 kg*m^2, phi0: 0.1 rad}
  stops:       {type: mechanical/rotational/EndStop, phi_min: 0 rad, phi_max: 17.92 deg}
  housing:     {type: mechanical/rotational/Fixed}
nodes:
  torque:      [torque_ramp.output, actuator.torque]
  plate_side:  [actuator.flange, plate.flange_a]
  stop_side:   [plate.flange_b, stops.flange_b]
  housing_side: [stops.flange_a, housing.flange]
simulation: {t_end: 0.8 s, method: BDF, rtol: 1e-8, atol: 1e-9, max_step: 0.1 ms}
