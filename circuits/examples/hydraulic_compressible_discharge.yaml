schema_version: 1
circuit: hydraulic_compressible_discharge
doc: >
  A 1 L chamber of gas-laden oil (fluids/MixtureOil, y = 1e-5, the fluid of
  ../shared/PUMP_MODEL.md section 1) at 50 bar blows down through a 1 mm^2
  sharp-edged orifice (seed Eq. 4, section 2) into a tank at 1 bar. At high
  pressure the oil is stiff (B_eff about 1.5 GPa) and the pressure falls in
  milliseconds; below a few bar the free air takes over (B_eff = 12.7 MPa at
  1 bar) and the last bar takes much longer to vent. The orifice law stays
  smooth through dp = 0 (regularised below dp_transition = 2 kPa), so the
  implicit solver settles on the tank pressure without chattering.
fluid: {type: fluids/MixtureOil}
components:
  chamber: {type: hydraulic/Volume, V: 1 L, p0: 50 bar}
  orifice: {type: hydraulic/CompressibleOrifice, area: 1 mm^2, C_d: 0.7}
  tank:    {type: hydraulic/Tank, p: 1 bar}
nodes:
  outlet: [chamber.port, orifice.a]
  drain:  [orifice.b, tank.port]
simulation: {t_end: 1 s, method: BDF, rtol: 1e-8, atol: 1e-8}
