schema_version: 1
component: LaminarLeakage
doc: >
  Lumped laminar leakage through a clearance (the piston-bore gap of one cylinder
  to the case), PUMP_MODEL.md section 10.4 and section 3 (addition
  A21): m_flow = rho(a.p) G (a.p - b.p), from a to b. The conductance G is the
  volume flow per pressure drop of the gap (pi d h^3 / (12 mu L) for a
  concentric annulus). Connect a to the leaking chamber and b to the case: the
  density is that of the chamber, rho(p_a), as section 3 writes it, in both
  flow directions (unlike hydraulic/LaminarOrifice, which takes the upstream
  density). Set G = 0 to compare with a leak-free reading of the seed.
extends: hydraulic/PartialTwoPort
parameters:
  G: {unit: m^3/(s*Pa), default: 4.0e-13, min: 0, doc: 'laminar leakage conductance G_L (4e-13 per cylinder, section 10.4: about 1.6 L/min for 9 cylinders at 150 bar)'}
equations:
  - {name: leakage_law, eq: "m_flow == fluid.rho(a.p) * G * dp"}
