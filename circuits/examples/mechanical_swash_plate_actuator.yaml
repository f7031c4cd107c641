schema_version: 1
circuit: mechanical_swash_plate_actuator
doc: >
  The swash-plate mechanics of ../shared/PUMP_MODEL.md section 6 without the
  pistons: the plate (J = 0.008 kg m^2, Karnopp bearing friction of sections 7
  and 11.5) between its end stops at 0 and alpha_max = 17.92 deg (k_st = 2e5
  N m/rad, c_st = 100 N m s/rad), the bias spring (F_s0 = 500 N, k_s = 25 N/mm)
  and the actuator rod, both on the lever x_act = r_act (tan alpha_max - tan
  alpha) with r_act = 70 mm. Released at 0.2 rad, the spring torque T_s =
  (F_s0 + k_s x_act) r_act / cos^2(alpha) (about 50 N m) beats the static
  friction and drives the plate onto the upper stop. The actuator force then
  rises to 3 kN over 0.5 s: the plate breaks away, destrokes across the
  whole range and comes to rest on the lower stop. The end-stop damping makes
  the applied torque depend on the plate speed, the case the Karnopp part's
  band relaxation is built for.
components:
  housing:     {type: mechanical/rotational/Fixed}
  stops:       {type: mechanical/rotational/EndStop, phi_min: 0 rad, phi_max: 17.92 deg, k: 2e5 N*m/rad, d: 100 N*m*s/rad}
  plate:       {type: mechanical/rotational/InertiaWithKarnoppFriction, J: 0.008 kg*m^2, phi0: 0.2 rad}
  lever:       {type: mechanical/rotational/TangentLever, r: 70 mm, alpha_max: 17.92 deg}
  bias_spring: {type: mechanical/translational/SpringWithPreload, k: 25 N/mm, preload: 500 N, s_rel0: 50 mm}
  spring_seat: {type: mechanical/translational/Fixed, s0: 50 mm}
  actuator_force: {type: control/Ramp, height: 3000, duration: 0.5 s, start_time: 0.2 s}
  actuator:    {type: mechanical/translational/ForceSource}
nodes:
  housing_side: [housing.flange, stops.flange_a]
  stop_side:   [stops.flange_b, plate.flange_a]
  lever_side:  [plate.flange_b, lever.flange_rotational]
  rod:         [lever.flange_translational, bias_spring.flange_a, actuator.flange]
  seat:        [bias_spring.flange_b, spring_seat.flange]
  force:       [actuator_force.output, actuator.force]
simulation: {t_end: 1 s, method: BDF, rtol: 1e-8, atol: 1e-10, max_step: 0.1 ms}
