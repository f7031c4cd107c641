schema_version: 1
component: TurbulentOrifice
doc: >
  Incompressible sharp-edged (turbulent) orifice: volume flow
  Q = C_d area sqrt(2 |dp| / rho) sign(dp) from a to b, mass flow rho Q, with the
  density of the fluid at the upstream pressure max(a.p, b.p). The square root
  has an infinite slope at dp = 0; as for the compressible orifice of
  PUMP_MODEL.md section 2 it is multiplied by
  phi = [dp^2/(dp^2 + dp_transition^2)]^(1/4), i.e.
  m_flow = C_d area sqrt(2 rho) dp / (dp^2 + dp_transition^2)^(1/4): linear
  (laminar-like) below dp_transition, the square-root law above it (within
  1 % for |dp| > 7 dp_transition), with a finite Jacobian everywhere. Works
  with any fluid; use hydraulic/CompressibleOrifice where the gas content
  matters (low pressures, seed Eq. 4).
extends: hydraulic/PartialTwoPort
parameters:
  area: {unit: m^2, min: 0, doc: flow area of the orifice}
  C_d: {unit: 1, default: 0.7, min: 0, max: 1, doc: 'discharge coefficient (0.6-0.75 for sharp edges, section 11.1)'}
  dp_transition: {unit: Pa, default: 2 kPa, min: 1, doc: 'regularisation pressure drop below which the flow becomes linear in dp (section 2)'}
equations:
  - name: turbulent_orifice_law
    eq: "m_flow == C_d * area * sqrt(2 * fluid.rho(max(a.p, b.p))) * dp / (dp**2 + dp_transition**2)**0.25"
