schema_version: 1
circuit: V1
doc: >
  Test-bench case V1 of PUMP_MODEL.md section 14 (ripple validation, seed
  Fig. 8a): the MVP60-84 pump (pumps/AxialPistonPump, section 11 parameter
  set, 9 pistons, 1500 r/min, f_r = 225 Hz) with its movable swash plate
  under load-sensing control, no active control, "real" variant. Flow path
  (section 0): tank -> pump -> delivery hose V_2M (400 cm^3) -> load valve
  Omega_2M (48 % of 22.7 mm^2 = 10.9 mm^2, a hydraulic/VariableOrifice whose
  area is an input, so that the step cases S1/S2 only swap the source) ->
  tank. The swash plate (pumps/SwashPlate: J with Karnopp friction, the
  piston inertia M_p sum g^2, the block-spring torque F_k e and the end stops
  at 0 and alpha_max, sections 6, 7, 11.5) takes the piston torques of the
  pump, and through a rotational/TangentLever (x_act = r_act (tan alpha_max -
  tan alpha), A14) the bias spring (F_s0 + k_s x_act, A13) and the single-acting
  displacement actuator (hydraulic/VariableVolume, section 8). The 3-way servo
  valve (section 9, 150 Hz, zeta 0.7) meters the actuator from the hose (P)
  to the case (T); its command is u = sat(u_LS) from the load-sensing PI
  controller of section 10.1 (p_ref = p_LS + dp_m = 130 + 20 bar, on the hose
  pressure p_d = p_2M). Start values of section 10.5. Expected (section
  13.2, V1): mean swash angle 12.68 deg, mean p_d 150.0 bar, p_d 6.2 bar
  peak-to-peak and 2.24 bar at f_r, actuator pressure 21.5 bar mean (5-65);
  LS settling needs 0.15-0.2 s; evaluate over the last 2 revolutions.
fluid: {type: fluids/MixtureOil}   # section 11.1: rho 860, B 1.6 GPa, y = 1e-5 (defaults of MixtureOil)
components:
  # rotating group, port plate, casing volumes: section 11.2-11.4 defaults of the pump parts
  pump: {type: pumps/AxialPistonPump, shaft_speed: 1500 rpm, pistons: 9, delivery_start_pressure: 150 bar}
  supply_tank: {type: hydraulic/Tank, p: 1 bar}           # p_tank, section 11.4
  case_drain: {type: hydraulic/Tank, p: 1 bar}            # p_case, section 11.4
  delivery_hose: {type: hydraulic/Volume, V: 400 cm^3, p0: 150 bar}   # V_2M, section 11.4; p_2M(0) = p_ref (10.5)
  load_valve_opening: {type: control/Constant, value: 10.9e-6}        # Omega_2M = 48 % of 22.7 mm^2 [m^2] (11.4, C)
  load_valve: {type: hydraulic/VariableOrifice}           # orifice law of section 2, C_d 0.7
  return_tank: {type: hydraulic/Tank, p: 1 bar}
  swash:
    type: pumps/SwashPlate        # sections 6, 7; section 11.5 values (E) unless noted
    J: 0.008                      # kg m^2, plate + retainer + hold-down (11.5, E)
    piston_mass: 0.12             # M_p, kg (11.2, E): adds M_p sum g^2 = 1.07e-3 kg m^2
    block_spring_force: 2000      # F_k, N (11.5, E): T_k = F_k e = 12 N m
    tau_static: 30                # T_s,max, N m (11.5, E)
    tau_coulomb: 20               # T_c, N m (11.5, E)
    stribeck_decay: 10            # c_v, s/rad (11.5, E)
    viscous_friction: 2.0         # C, N m s/rad (11.5, E)
    w_threshold: 5e-3             # alpha_dot_th, rad/s (11.5, E)
    stick_relaxation_time: 2e-4   # tau_st, s (11.5, numerical)
    stop_stiffness: 2e5           # k_st, N m/rad (11.5)
    stop_damping: 100             # c_st, N m s/rad (11.5)
    max_swash_angle: 17.92 deg    # alpha_max (11.2, D)
    alpha0: 12.7 deg              # section 10.5: the expected angle
  actuator_lever: {type: mechanical/rotational/TangentLever, r: 70 mm, alpha_max: 17.92 deg}   # r_act (11.5, E/C)
  actuator:
    type: hydraulic/VariableVolume
    area: 615.8 mm^2              # A_act, Ø 28 mm (11.5, E/C)
    dead_volume: 10 cm^3          # V_act0 (11.5, E)
    ambient_pressure: 1 bar       # p_case
    p0: 45 bar                    # section 10.5, real case
  bias_spring_seat: {type: mechanical/translational/Fixed, s0: 0.1}
  # rod on flange_a, seat on flange_b: the spring pushes the rod towards -x_act (upstroke);
  # length s_seat - x_act, so f = F_s0 + k_s x_act with s_rel0 = s_seat (A13)
  bias_spring: {type: mechanical/translational/SpringWithPreload, k: 25 N/mm, preload: 500, s_rel0: 0.1}   # k_s, F_s0 (11.5, E)
  servo_valve:
    type: valves/ServoValveThreeWay   # section 9, values of 11.6
    natural_frequency: 150 Hz         # f_n (E)
    damping_ratio: 0.7                # zeta (E)
    max_stroke: 1.3 mm                # x_max (C)
    area_gradient: 31.4 mm            # w = pi 10 mm (E)
    leakage_area: 1e-8                # A_lk, m^2 (E)
  delivery_pressure_sensor: {type: hydraulic/PressureSensor}
  load_sensing_set_point: {type: control/Constant, value: 1.3e7}   # p_LS = 130 bar (section 14, V1)
  load_sensing_controller:
    type: control/LoadSensingController   # section 10.1 with anti-windup
    pressure_margin: 20 bar               # dp_m (11.6, L/E)
    proportional_gain: 7.5e-9             # K_P, 1/Pa (11.6, C)
    integral_gain: 1.5e-7                 # K_I, 1/(Pa s) (11.6, C)
  command_saturation: {type: control/Saturation, lower_limit: -1, upper_limit: 1}   # u = sat(u_LS), 10.1
nodes:
  suction: [supply_tank.port, pump.inlet]
  case: [case_drain.port, pump.case, servo_valve.T]
  delivery: [pump.outlet, delivery_hose.port, load_valve.a, servo_valve.P, delivery_pressure_sensor.port]
  drain: [load_valve.b, return_tank.port]
  load_opening: [load_valve_opening.output, load_valve.area]
  swash_plate: [pump.swash, swash.flange, actuator_lever.flange_rotational]
  actuator_rod: [actuator_lever.flange_translational, actuator.flange, bias_spring.flange_a]
  spring_seat: [bias_spring.flange_b, bias_spring_seat.flange]
  actuator_line: [servo_valve.A, actuator.port]
  measured_delivery_pressure: [delivery_pressure_sensor.p, load_sensing_controller.delivery_pressure]
  set_point: [load_sensing_set_point.output, load_sensing_controller.load_sensing_pressure]
  load_sensing_command: [load_sensing_controller.command, command_saturation.input]
  valve_command: [command_saturation.output, servo_valve.command]
simulation: {t_end: 0.3 s, method: BDF, rtol: 1e-5, atol: 1e-4, max_step: 2e-5 s, output_interval: 1e-5 s}   # section 10.5
