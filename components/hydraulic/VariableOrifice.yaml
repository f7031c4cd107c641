schema_version: 1
component: VariableOrifice
doc: >
  Restriction whose flow area comes from a signal input, with the compressible
  orifice law of PUMP_MODEL.md section 2. Seed Eq. 3-4 (details in
  hydraulic/PartialCompressibleOrifice): m_flow = sign(dp) C_d Omega rho(p_lo)
  c(p_hi, p_lo) phi(dp). The area signal is clipped at 0, so a command below
  zero closes the orifice instead of reversing the flow; leakage_area is added
  to it (the land leakage A_lk of a closed metering edge, section 9 and 11.6).
  This is the load valve Omega_2M (opening times its 100 % area, section 11.4)
  and a servo-valve metering edge. Needs fluids/MixtureOil (or another fluid
  with mean_specific_volume).
extends: hydraulic/PartialCompressibleOrifice
ports:
  area: {domain: input, unit: m^2, doc: 'commanded flow area Omega [m^2]; values below 0 count as 0'}
parameters:
  leakage_area: {unit: m^2, default: 0, min: 0, doc: 'area that stays open when the command is 0 or below (1e-8 m^2 for the servo valve lands, section 11.6)'}
equations:
  - {name: clipped_area, eq: "open_area == max(area, 0) + leakage_area"}
