schema_version: 1
circuit: valve_servo_three_way
doc: >
  The three-way servo valve (valves/ServoValveThreeWay, section 9 and 11.6)
  holding an actuator chamber (a fixed 10 cm^3 volume) between a 150 bar
  supply and a 1 bar case at zero command. Only the two land leakages
  A_lk are open, so the chamber settles where the two leakage flows balance;
  for an incompressible oil C_d A_PA sqrt(p_P - p_A) = C_d A_AT sqrt(p_A - p_T)
  gives p_A = (A_PA^2 p_P + A_AT^2 p_T) / (A_PA^2 + A_AT^2) = 75.5 bar for
  equal areas. An underlap of the A->T edge of A_lk / w doubles A_AT and
  moves the balance to (p_P + 4 p_T) / 5 = 30.8 bar.
fluid: {type: fluids/Liquid, density: 860 kg/m^3, bulk_modulus: 1.6 GPa}
components:
  command: {type: control/Constant, value: 0}
  valve: {type: valves/ServoValveThreeWay}
  supply: {type: hydraulic/PressureSource, p: 150 bar}
  chamber: {type: hydraulic/Volume, V: 10 cm^3, p0: 45 bar}
  case: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  u: [command.output, valve.command]
  supply_line: [supply.port, valve.P]
  actuator: [chamber.port, valve.A]
  case_line: [case.port, valve.T]
simulation: {t_end: 1.2 s, method: BDF, rtol: 1e-8, atol: 1e-8}
