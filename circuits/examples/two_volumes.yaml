schema_version: 1
circuit: two_volumes
doc: >
  Two closed volumes exchange oil through a laminar orifice: a 1 L chamber at
  100 bar and a 2 L chamber at 1 bar. No oil leaves the pair, so the total
  mass rho(p_high) V_high + rho(p_low) V_low is conserved while the pressures
  equalise, with time constant about 1 / (B G (1/V_high + 1/V_low)) = 42 ms.
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
components:
  high:    {type: hydraulic/Volume, V: 1 L, p0: 100 bar}
  orifice: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}
  low:     {type: hydraulic/Volume, V: 2 L, p0: 1 bar}
nodes:
  high_side: [high.port, orifice.a]
  low_side:  [orifice.b, low.port]
simulation: {t_end: 0.5 s, method: BDF, rtol: 1e-8, atol: 1e-6}
