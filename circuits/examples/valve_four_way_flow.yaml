schema_version: 1
circuit: valve_four_way_flow
doc: >
  Flow map of a four-way metering spool with a different edge geometry on
  each land: P->A overlapped by 0.1 mm, B->T underlapped by 0.05 mm, P->B
  critical, A->T overlapped by 0.2 mm. Fixed pressures P 150 bar, A 60 bar,
  B 40 bar, T 1 bar; the ideal spool follows a command ramp from -1.2 to +1.2
  (position clipped at the stops +-1.3 mm). Each edge passes
  C_d (w max(+-s - o, 0) + A_lk) sqrt(2 dp / rho) in the incompressible
  limit. The rated variant is sized by 60 L/min at 35 bar per edge.
fluid: {type: fluids/Liquid, density: 860 kg/m^3, bulk_modulus: 1.6 GPa}
components:
  command: {type: control/Ramp, offset: -1.2, height: 2.4, duration: 1 s}
  spool: {type: valves/SpoolIdeal, max_stroke: 1.3 mm}
  valve:
    type: valves/FourWayMetering
    area_gradient: 31.4 mm
    max_stroke: 1.3 mm
    leakage_area: 0.01 mm^2
    overlap_PA: 0.1 mm
    overlap_BT: -0.05 mm
    overlap_PB: 0 mm
    overlap_AT: 0.2 mm
  rated_valve: {type: valves/FourWayMeteringRated, rated_flow: 60 L/min, rated_pressure_drop: 35 bar, max_stroke: 1.3 mm}
  supply: {type: hydraulic/PressureSource, p: 150 bar}
  load_A: {type: hydraulic/PressureSource, p: 60 bar}
  load_B: {type: hydraulic/PressureSource, p: 40 bar}
  tank: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  u: [command.output, spool.command]
  position: [spool.position, valve.spool_position, rated_valve.spool_position]
  supply_line: [supply.port, valve.P, rated_valve.P]
  line_A: [load_A.port, valve.A, rated_valve.A]
  line_B: [load_B.port, valve.B, rated_valve.B]
  tank_line: [tank.port, valve.T, rated_valve.T]
simulation: {t_end: 1 s, method: BDF, output_interval: 1 ms}
