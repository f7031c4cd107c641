schema_version: 1
circuit: hydraulic_actuator_spring
doc: >
  A single-acting actuator (the displacement actuator of ../shared/PUMP_MODEL.md
  section 8, with a linear return spring in place of the swash plate) fills
  from a 50 bar supply through a 0.5 mm^2 turbulent orifice and leaks to the
  tank through a laminar gap. The chamber pushes a 0.5 kg piston in +s against
  a preloaded spring (k = 100 kN/m, 500 N at s = 0) and a damper, both
  mounted on a wall at 0.1 m. At steady state the piston is at rest, so the
  pressure force balances the spring: (p - p_case) A = preload + k s (about
  10 mm of stroke at 48 bar), and the flow metered at the supply equals the
  leakage to the tank (mass conservation); the leakage G (p - p_tank) sets the
  small pressure drop across the inlet orifice.
fluid: {type: fluids/MixtureOil}
components:
  supply:  {type: hydraulic/PressureSource, p: 50 bar}
  meter:   {type: hydraulic/FlowSensor}
  inlet:   {type: hydraulic/TurbulentOrifice, area: 0.5 mm^2, C_d: 0.7}
  chamber: {type: hydraulic/VariableVolume, area: 314.159 mm^2, dead_volume: 10 cm^3, ambient_pressure: 1 bar, p0: 20 bar}
  gap:     {type: hydraulic/LaminarLeakage, G: 1.0e-12 m^3/(s*Pa)}
  tank:    {type: hydraulic/Tank, p: 1 bar}
  gauge:   {type: hydraulic/PressureSensor}
  piston:  {type: mechanical/translational/Mass, m: 0.5 kg, s0: 0 m}
  spring:  {type: mechanical/translational/SpringWithPreload, k: 100 kN/m, preload: 500 N, s_rel0: 0.1 m, lift_off: 0}
  damper:  {type: mechanical/translational/Damper, d: 2000 N*s/m}
  wall:    {type: mechanical/translational/Fixed, s0: 0.1 m}
  pressure_record: {type: control/SignalSink}
  flow_record:     {type: control/SignalSink}
nodes:
  supply_line:  [supply.port, meter.a]
  metered:      [meter.b, inlet.a]
  actuator:     [inlet.b, chamber.port, gap.a, gauge.port]
  drain:        [gap.b, tank.port]
  rod:          [chamber.flange, piston.flange_a]
  piston_face:  [piston.flange_b, spring.flange_a, damper.flange_a]
  mount:        [spring.flange_b, damper.flange_b, wall.flange]
  chamber_pressure: [gauge.p, pressure_record.input]
  supply_flow:  [meter.Q, flow_record.input]
simulation: {t_end: 2 s, method: BDF, rtol: 1e-8, atol: 1e-8}
