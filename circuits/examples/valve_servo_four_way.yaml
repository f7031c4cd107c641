schema_version: 1
circuit: valve_servo_four_way
doc: >
  A four-way servo valve (valves/ServoValveFourWay) at zero command holding
  both chambers of a blocked double-acting actuator (two fixed 10 cm^3
  volumes) between a 150 bar supply and a 1 bar tank. With critical centre
  edges only the four land leakages are open, and each chamber settles at
  (p_P + p_T) / 2 = 75.5 bar (incompressible balance of two equal leakage
  areas), from 30 bar in A and 120 bar in B.
fluid: {type: fluids/Liquid, density: 860 kg/m^3, bulk_modulus: 1.6 GPa}
components:
  command: {type: control/Constant, value: 0}
  valve: {type: valves/ServoValveFourWay}
  supply: {type: hydraulic/PressureSource, p: 150 bar}
  chamber_A: {type: hydraulic/Volume, V: 10 cm^3, p0: 30 bar}
  chamber_B: {type: hydraulic/Volume, V: 10 cm^3, p0: 120 bar}
  tank: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  u: [command.output, valve.command]
  supply_line: [supply.port, valve.P]
  line_A: [chamber_A.port, valve.A]
  line_B: [chamber_B.port, valve.B]
  tank_line: [tank.port, valve.T]
simulation: {t_end: 1.2 s, method: BDF, rtol: 1e-8, atol: 1e-8}
