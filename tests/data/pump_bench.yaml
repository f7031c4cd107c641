schema_version: 1
circuit: pump_bench
doc: Test circuit for hierarchy names, count arrays and node merging across levels.
components:
  pump:   {type: testparts/Pump, V_piston: 10 cm^3}
  relief: {type: hydraulic/LaminarOrifice, G: 2e-11 m^3/(s*Pa)}
  tank:   {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  delivery: [pump.outlet, relief.a]
  drain:    [relief.b, tank.port]
simulation: {t_end: 0.05 s, method: BDF, rtol: 1e-8}
