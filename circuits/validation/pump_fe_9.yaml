schema_version: 1
circuit: pump_fe_9
doc: >
  pump-fe-9 (shared/BENCHMARKS.md): filling and emptying of a 9-piston axial
  pump at a fixed swash angle, exactly as the benchmark defines it. Nine
  cylinders (pump_fe_9/Cylinder: a PistonChamber between a suction and a
  delivery PortPlateOrifice; phase 2 pi i / 9) draw from a 1 bar suction
  line and deliver into the delivery volume p1 (V1M = 0.2 L), which
  feeds the hose volume p2 (V2M = 0.5 L) through A_12 = 5e-5 m^2; the hose
  drains to a 1 bar tank through A_load = 1.049e-5 m^2. Oil: rho(p) = 860
  kg/m^3 exp((p - 1 bar) / 1.6 GPa) (fluids/Liquid). 11 states; start:
  chambers at 1 bar, p1 = p2 = 150 bar; 0.2 s = 5 revolutions at 1500 rpm.
  Tolerances as the benchmark: rtol 1e-6 and atol 1 Pa on every state
  (atol is scaled by each state's nominal of 1e5 Pa, hence 1e-5). The parts
  under pump_fe_9/ implement the benchmark's formulas as written; the
  hand-written baselines are in benchmarks/baselines/.
fluid: {type: fluids/Liquid, density: 860 kg/m^3, bulk_modulus: 1.6 GPa, reference_pressure: 1 bar}
components:
  cylinder: {type: pump_fe_9/Cylinder, count: 9, shaft_speed: 1500 rpm, phase: "2 * pi * index / count", p0: 1 bar}
  suction_supply: {type: hydraulic/PressureSource, p: 1 bar}
  delivery_volume: {type: hydraulic/Volume, V: 0.2 L, p0: 150 bar}
  hose_orifice: {type: pump_fe_9/TurbulentOrifice, area: 5.0e-5 m^2}
  hose_volume: {type: hydraulic/Volume, V: 0.5 L, p0: 150 bar}
  load_orifice: {type: pump_fe_9/TurbulentOrifice, area: 1.049e-5 m^2}
  tank: {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  suction: [suction_supply.port, "cylinder[*].suction"]
  delivery: ["cylinder[*].delivery", delivery_volume.port, hose_orifice.a]
  hose: [hose_orifice.b, hose_volume.port, load_orifice.a]
  drain: [load_orifice.b, tank.port]
simulation: {t_end: 0.2 s, method: BDF, rtol: 1e-6, atol: 1e-5, output_interval: 1e-5 s}
