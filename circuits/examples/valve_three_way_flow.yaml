schema_version: 1
circuit: valve_three_way_flow
doc: >
  Flow map of the three-way metering edges of PUMP_MODEL.md section 9
  between fixed pressures (supply 150 bar, actuator 115 bar, case 1 bar; the
  P->A drop is the 35 bar of the catalogue rating). The ideal spool follows a
  command ramp from -1.2 to +1.2 in 1 s, so the position is clipped at the
  stops for |u| > 1. At full opening the P->A edge has the area
  w x_max + A_lk = 31.4 mm x 1.3 mm + 0.01 mm^2 = 40.83 mm^2 and passes
  C_d A sqrt(2 dp / rho) = 154.7 L/min (section 11.6: about 155 L/min at
  35 bar per land). The rated variant is sized by 100 L/min at 35 bar.
fluid: {type: fluids/Liquid, density: 860 kg/m^3, bulk_modulus: 1.6 GPa}
components:
  command: {type: control/Ramp, offset: -1.2, height: 2.4, duration: 1 s}
  spool: {type: valves/SpoolIdeal, max_stroke: 1.3 mm}
  valve: {type: valves/ThreeWayMetering, area_gradient: 31.4 mm, max_stroke: 1.3 mm, leakage_area: 0.01 mm^2}
  rated_valve: {type: valves/ThreeWayMeteringRated, rated_flow: 100 L/min, rated_pressure_drop: 35 bar, max_stroke: 1.3 mm, leakage_area: 0.01 mm^2}
  supply: {type: hydraulic/PressureSource, p: 150 bar}
  actuator: {type: hydraulic/PressureSource, p: 115 bar}
  case: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  u: [command.output, spool.command]
  position: [spool.position, valve.spool_position, rated_valve.spool_position]
  supply_line: [supply.port, valve.P, rated_valve.P]
  actuator_line: [actuator.port, valve.A, rated_valve.A]
  case_line: [case.port, valve.T, rated_valve.T]
simulation: {t_end: 1 s, method: BDF, output_interval: 1 ms}
