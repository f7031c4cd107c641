schema_version: 1
circuit: joined_volumes
doc: >
  Two volumes joined directly (no resistance between them) draining through
  one orifice: a high-index system; hydronet keeps one state for both.
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
components:
  first:   {type: hydraulic/Volume, V: 0.5 L, p0: 100 bar}
  second:  {type: hydraulic/Volume, V: 1.5 L, p0: 100 bar}
  orifice: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}
  tank:    {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  joined: [first.port, second.port, orifice.a]
  drain:  [orifice.b, tank.port]
simulation: {t_end: 0.5 s, method: BDF, rtol: 1e-8, atol: 1e-6}
