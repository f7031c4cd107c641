schema_version: 1
circuit: chain_rule_discharge
doc: >
  The orifice_discharge example with the chamber written as d(rho(p) V)/dt =
  m_flow (der of an expression, expanded by the chain rule).
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
components:
  chamber: {type: testparts/MassBalanceVolume, V: 0.5 L, p0: 100 bar}
  orifice: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}
  tank:    {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  outlet: [chamber.port, orifice.a]
  drain:  [orifice.b, tank.port]
simulation: {t_end: 0.2 s, method: BDF, rtol: 1e-8, atol: 1e-6}
