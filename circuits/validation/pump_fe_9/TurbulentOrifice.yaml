schema_version: 1
component: TurbulentOrifice
doc: >
  Sharp-edged orifice of fixed area with a smooth signed square root, exactly
  the orifice law of the pump-fe-9 benchmark (shared/BENCHMARKS.md,
  "orifice" and "root"): m_flow = Cd * area * sqrt(2 * rho((a.p + b.p) / 2))
  * rr(dp), with rr(dp) = dp / (dp^2 + dp_tr^2)^(1/4). The density is the
  fluid's, taken at the mean of the two port pressures. rr behaves as
  sign(dp) sqrt(|dp|) for |dp| >> dp_tr and is linear (laminar-like,
  dp / sqrt(dp_tr)) near dp = 0, so the flow is smooth through zero and the
  Jacobian stays finite. In pump-fe-9 it joins the delivery volume to the
  hose (area A_12) and the hose to the tank (area A_load).
extends: hydraulic/PartialTwoPort
parameters:
  area: {unit: m^2, min: 0, doc: flow area of the orifice (A_12 or A_load in BENCHMARKS.md)}
  discharge_coefficient: {unit: "1", default: 0.7, min: 0, max: 1, doc: discharge coefficient Cd}
  transition_pressure: {unit: Pa, default: 10 kPa, min: 0, doc: "pressure drop dp_tr below which rr(dp) turns linear"}
equations:
  - name: orifice_law
    eq: "m_flow == discharge_coefficient * area * sqrt(2 * fluid.rho((a.p + b.p) / 2)) * dp / (dp**2 + transition_pressure**2)**(1/4)"
