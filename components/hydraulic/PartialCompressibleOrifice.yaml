schema_version: 1
component: PartialCompressibleOrifice
partial: true
doc: >
  The compressible orifice law of PUMP_MODEL.md section 2 for a flow
  area open_area that the extending part defines (a parameter, a signal, a
  table). Seed Eq. 3-4: the generalised Bernoulli equation c dc = -v dp,
  integrated with the fluid's v(p) from the upstream (stagnation) pressure
  p_hi = max(a.p, b.p) to the downstream (throat) pressure p_lo = min(a.p, b.p),
  gives the ideal throat velocity c = sqrt(2 (p_hi - p_lo) vbar), where vbar is
  the fluid function mean_specific_volume(p_hi, p_lo) (seed Eq. 4 written
  without the 0/0 at dp = 0). The mass flow from a to b is signed and uses the
  density at the throat pressure (A3):
  m_flow = sign(dp) C_d open_area rho(p_lo) c phi(dp), with the regularisation
  phi = [dp^2 / (dp^2 + dp_transition^2)]^(1/4) (section 2: not in the seed,
  a numerical necessity for implicit solvers). Because
  sign(dp) sqrt(|dp|) phi = dp / (dp^2 + dp_transition^2)^(1/4), the law is
  evaluated as m_flow = C_d open_area rho(p_lo) sqrt(2 vbar) dp / (dp^2 +
  dp_transition^2)^(1/4): linear in dp for |dp| << dp_transition, the
  square-root law for |dp| >> dp_transition, with a finite Jacobian
  everywhere. velocity is the signed mean velocity through the area,
  c_Omega = sign(dp) C_d c phi (section 2), used by momentum balances (section 4).
  Needs a fluid with the function mean_specific_volume (fluids/MixtureOil).
extends: hydraulic/PartialTwoPort
parameters:
  C_d: {unit: 1, default: 0.7, min: 0, max: 1, doc: 'discharge coefficient (section 11.1: 0.7 for sharp-edged ports and metering edges)'}
  dp_transition: {unit: Pa, default: 2 kPa, min: 1, doc: 'regularisation pressure drop dp_cr below which the flow becomes linear in dp (section 2, 0.02 bar)'}
variables:
  open_area: {unit: m^2, nominal: 1e-5, doc: 'flow area Omega, set by the extending part'}
  velocity: {unit: m/s, nominal: 10, doc: 'signed mean velocity through the area, c_Omega = m_flow / (rho(p_lo) open_area), positive from a to b'}
equations:
  - name: throat_velocity
    eq: >-
      velocity == C_d * sqrt(2 * fluid.mean_specific_volume(max(a.p, b.p), min(a.p, b.p)))
      * dp / (dp**2 + dp_transition**2)**0.25
  - {name: compressible_orifice_law, eq: "m_flow == fluid.rho(min(a.p, b.p)) * open_area * velocity"}
