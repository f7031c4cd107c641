schema_version: 1
circuit: orifice_discharge
doc: >
  A 0.5 L chamber at 100 bar discharges through a laminar orifice into a tank
  at 1 bar. With a stiff liquid the pressure decays exponentially towards the
  tank pressure with time constant V / (B G).
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
components:
  chamber: {type: hydraulic/Volume, V: 0.5 L, p0: 100 bar}
  orifice: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}
  tank:    {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  outlet: [chamber.port, orifice.a]
  drain:  [orifice.b, tank.port]
simulation: {t_end: 0.2 s, method: BDF, rtol: 1e-8, atol: 1e-6}
