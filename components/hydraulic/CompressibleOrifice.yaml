schema_version: 1
component: CompressibleOrifice
doc: >
  Fixed sharp-edged restriction with the compressible, signed and regularised
  orifice law of PUMP_MODEL.md section 2. From seed Eq. 3-4, the
  mass flow from a to b is
  m_flow = sign(dp) C_d area rho(p_lo) c(p_hi, p_lo) phi(dp), with the throat
  velocity c of seed Eq. 4 for the circuit's fluid, the density at the throat
  (downstream) pressure p_lo = min(a.p, b.p), and the regularisation
  phi = [dp^2/(dp^2 + dp_transition^2)]^(1/4) that keeps the Jacobian finite at
  dp = 0 (details in hydraulic/PartialCompressibleOrifice). In the
  incompressible limit (gas_mass_fraction = 0, dp << B_0, |dp| >> dp_transition)
  it is Cd A sqrt(2 rho dp). This is the law of every port of the seed pump: the
  suction port Omega_1A, the cylinder ports, the load valve Omega_2M and the
  servo-valve edges. Needs fluids/MixtureOil (or another fluid with
  mean_specific_volume).
extends: hydraulic/PartialCompressibleOrifice
parameters:
  area: {unit: m^2, min: 0, doc: 'flow area Omega of the restriction'}
equations:
  - {name: fixed_area, eq: "open_area == area"}
