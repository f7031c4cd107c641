schema_version: 1
circuit: valve_active_command
doc: >
  The valve command chain of PUMP_MODEL.md section 10: the load-sensing
  controller (section 10.1, here in equilibrium: p_d = p_LS + dp_m, so its
  error is zero and its integral term holds 0.2) plus the shaft-synchronous
  square wave (section 10.2, U_AC = 0.5, 9 pistons at 1500 r/min, f_r =
  225 Hz), saturated to +-1 (u = sat(u_LS + u_AC)), drives the three-way
  servo valve of section 9 feeding an actuator chamber. At 225 Hz the
  150 Hz / 0.7 spool answers the fundamental of the command with the
  amplitude ratio 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2) = 0.409 and a lag of
  120.8 deg (r = 1.5; section 11.6: about 0.41 and 120 deg).
fluid: {type: fluids/Liquid, density: 860 kg/m^3, bulk_modulus: 1.6 GPa}
components:
  load_pressure: {type: control/Constant, value: 1.3e7}
  delivery_pressure: {type: control/Constant, value: 1.5e7}
  controller: {type: control/LoadSensingController, initial_integral: 1333333.3333333333}
  active_command: {type: control/ShaftSynchronousSquareWave, amplitude: 0.5, shaft_speed: 1500 rpm, harmonic_order: 9}
  total: {type: control/Sum}
  saturation: {type: control/Saturation, lower_limit: -1, upper_limit: 1}
  valve: {type: valves/ServoValveThreeWay}
  supply: {type: hydraulic/PressureSource, p: 150 bar}
  chamber: {type: hydraulic/Volume, V: 0.3 L, p0: 45 bar}
  case: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  p_LS: [load_pressure.output, controller.load_sensing_pressure]
  p_d: [delivery_pressure.output, controller.delivery_pressure]
  u_LS: [controller.command, total.input_1]
  u_AC: [active_command.output, total.input_2]
  u_sum: [total.output, saturation.input]
  u: [saturation.output, valve.command]
  supply_line: [supply.port, valve.P]
  actuator: [chamber.port, valve.A]
  case_line: [case.port, valve.T]
simulation: {t_end: 60 ms, method: BDF, rtol: 1e-8, atol: 1e-8, max_step: 20 us, output_interval: 10 us}
