schema_version: 1
fluid: Liquid
doc: >
  Liquid with constant bulk modulus B: rho(p) = rho0 * exp((p - p0) / B),
  so that dp/drho = B / rho exactly. The default fluid of every circuit.
  It has no free gas: for the gas-liquid oil of PUMP_MODEL.md
  section 1 (seed Eq. 1-2), whose stiffness collapses below a few bar, and
  for the compressible orifice law of section 2 (seed Eq. 4, which needs the
  function mean_specific_volume), use fluids/MixtureOil. To first order in
  (p - p0)/B the two agree when MixtureOil has gas_mass_fraction = 0 (its
  liquid density is linear in p; the difference is ((p - p0)/B)^2/2, about
  1e-4 at 250 bar).
parameters:
  density: {unit: kg/m^3, default: 860 kg/m^3, min: 0, doc: density rho0 at the reference pressure}
  bulk_modulus: {unit: Pa, default: 1.6 GPa, min: 0, doc: isothermal bulk modulus B}
  reference_pressure: {unit: Pa, default: 1 bar, doc: pressure p0 at which the density is rho0}
functions:
  rho:
    args: [p]
    expr: density * exp((p - reference_pressure) / bulk_modulus)
    unit: kg/m^3
    doc: density at absolute pressure p
  dp_drho:
    args: [p]
    expr: bulk_modulus / fluid.rho(p)
    unit: Pa*m^3/kg
    doc: derivative of pressure with respect to density at p
