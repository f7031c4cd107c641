schema_version: 1
circuit: hydraulic_orifice_law
doc: >
  Test stand for the orifice laws: two ideal pressure sources across a
  compressible orifice (../shared/PUMP_MODEL.md section 2, seed Eq. 4) and,
  in parallel, an incompressible turbulent orifice of the same area. With
  no state the run just evaluates both laws at the set pressures; sweep
  upstream.p to draw the flow characteristic. With gas_mass_fraction = 0 and
  dp << B_0 the compressible law reduces to Cd A sqrt(2 rho dp); with gas
  (the default y = 1e-5) it delivers less mass at low downstream pressure,
  because the throat density rho(p_lo) is that of the expanded mixture.
fluid: {type: fluids/MixtureOil}
components:
  upstream:      {type: hydraulic/PressureSource, p: 11 bar}
  compressible:  {type: hydraulic/CompressibleOrifice, area: 10 mm^2, C_d: 0.7}
  incompressible: {type: hydraulic/TurbulentOrifice, area: 10 mm^2, C_d: 0.7}
  downstream:    {type: hydraulic/Tank, p: 1 bar}
nodes:
  high: [upstream.port, compressible.a, incompressible.a]
  low:  [compressible.b, incompressible.b, downstream.port]
simulation: {t_end: 1e-3 s}
