schema_version: 1
component: PartialThreeWayMetering
partial: true
doc: >
  Metering edges of a three-way servo valve (ports P supply, A consumer, T
  tank or case), PUMP_MODEL.md section 9, driven by the spool
  position. The position is clipped to +-max_stroke (the mechanical stops,
  section 9) and opens one edge on each side: A_PA = w max(s - o_PA, 0) + A_lk,
  A_AT = w max(-s - o_AT, 0) + A_lk, with the area gradient w (the
  circumference of a full-annulus port), a constant leakage area A_lk on each
  land, and a per-edge overlap o (o > 0: the edge stays closed over the first
  o of travel; o < 0: underlap, open by w |o| at centre; o = 0: the critical
  centre of section 9). Each edge passes the mass flow of the orifice law of
  section 2 (seed Eq. 4): m_flow = C_d A rho(p_lo) sqrt(2 vbar) dp / (dp^2 +
  dp_transition^2)^(1/4), which is sign(dp) C_d A rho(p_lo) c phi(dp) with
  c = sqrt(2 |dp| vbar) and phi the regularisation of section 2 (linear in dp
  below dp_transition, a finite Jacobian at dp = 0), rho(p_lo) the density at
  the throat (lower) pressure, and vbar the mean specific volume of the fluid
  over [p_lo, p_hi], so that 2 |dp| vbar = 2 * integral of dp/rho is the
  bracket of seed Eq. 4. vbar is evaluated here with Simpson's rule from the
  fluid's density alone, (1/rho(p_1) + 4/rho((p_1+p_2)/2) + 1/rho(p_2))/6, so
  the valve works with every fluid: for a liquid of constant bulk modulus B
  its relative error is about (dp/B)^4/2880 (1e-10 at 350 bar and
  1.6 GPa); for the gas-liquid mixture of section 1 (y = 1e-5) the gas term
  is overestimated at large pressure ratios, which raises the flow by
  0.045 % from 45 bar to 1 bar, 0.057 % from 150 bar to 1 bar and less than
  1e-6 from 150 bar to 45 bar (against the exact Eq. 4). In the
  incompressible limit the flow is C_d A sqrt(2 rho dp) (Bernoulli).
  Positive m_flow_PA flows from P to A, positive m_flow_AT from A to T.
  Extended by valves/ThreeWayMetering (sized by its area gradient) and
  valves/ThreeWayMeteringRated (sized by a rated flow at a rated pressure
  drop). Defaults from section 11.6.
ports:
  P: {domain: hydraulic, doc: 'supply port (the delivery pressure p_2M of the pump, section 8)'}
  A: {domain: hydraulic, doc: 'consumer port (the displacement actuator chamber, section 8)'}
  T: {domain: hydraulic, doc: 'tank port (the pump case, section 8)'}
  spool_position: {domain: input, unit: m, doc: 'spool position s (positive opens P->A), from valves/Spool or valves/SpoolIdeal'}
parameters:
  area_gradient: {unit: m, min: 0, doc: 'area gradient w, opened area per spool travel (section 11.6: pi 10 mm = 31.4 mm, a full annulus on a 10 mm spool); the extending part gives its value'}
  max_stroke: {unit: m, default: 1.3 mm, min: 0, doc: 'mechanical stop x_max: the position is clipped to +-max_stroke before the areas are evaluated (section 11.6: 1.3 mm)'}
  leakage_area: {unit: m^2, default: 1e-8, min: 0, doc: 'constant leakage area A_lk of each land (section 11.6: 0.01 mm^2)'}
  overlap_PA: {unit: m, default: 0, doc: 'overlap of the P->A edge (> 0 overlap, < 0 underlap, 0 critical centre)'}
  overlap_AT: {unit: m, default: 0, doc: 'overlap of the A->T edge (> 0 overlap, < 0 underlap, 0 critical centre)'}
  C_d: {unit: 1, default: 0.7, min: 0, max: 1, doc: 'discharge coefficient of the metering edges (section 2: 0.7)'}
  dp_transition: {unit: Pa, default: 2 kPa, min: 1, doc: 'regularisation pressure drop dp_cr of section 2 (0.02 bar)'}
variables:
  stroke: {unit: m, nominal: 1e-3, doc: 'spool position clipped to +-max_stroke'}
  area_PA: {unit: m^2, nominal: 1e-5, doc: 'open area of the P->A edge'}
  area_AT: {unit: m^2, nominal: 1e-5, doc: 'open area of the A->T edge'}
  specific_volume_PA: {unit: m^3/kg, nominal: 1e-3, doc: 'mean specific volume of the fluid between P and A (Simpson)'}
  specific_volume_AT: {unit: m^3/kg, nominal: 1e-3, doc: 'mean specific volume of the fluid between A and T (Simpson)'}
  m_flow_PA: {unit: kg/s, nominal: 1, doc: 'mass flow from P to A'}
  m_flow_AT: {unit: kg/s, nominal: 1, doc: 'mass flow from A to T'}
equations:
  - {name: mechanical_stops, eq: "stroke == clip(spool_position, -max_stroke, max_stroke)"}
  - {name: area_P_to_A, eq: "area_PA == area_gradient * max(stroke - overlap_PA, 0) + leakage_area"}
  - {name: area_A_to_T, eq: "area_AT == area_gradient * max(-stroke - overlap_AT, 0) + leakage_area"}
  - name: mean_specific_volume_P_A
    eq: "specific_volume_PA == (1 / fluid.rho(P.p) + 4 / fluid.rho((P.p + A.p) / 2) + 1 / fluid.rho(A.p)) / 6"
  - name: mean_specific_volume_A_T
    eq: "specific_volume_AT == (1 / fluid.rho(A.p) + 4 / fluid.rho((A.p + T.p) / 2) + 1 / fluid.rho(T.p)) / 6"
  - name: orifice_law_P_to_A
    eq: >-
      m_flow_PA == C_d * area_PA * fluid.rho(min(P.p, A.p)) * sqrt(2 * specific_volume_PA)
      * (P.p - A.p) / ((P.p - A.p)**2 + dp_transition**2)**0.25
  - name: orifice_law_A_to_T
    eq: >-
      m_flow_AT == C_d * area_AT * fluid.rho(min(A.p, T.p)) * sqrt(2 * specific_volume_AT)
      * (A.p - T.p) / ((A.p - T.p)**2 + dp_transition**2)**0.25
  - {name: flow_into_P, eq: "P.m_flow == m_flow_PA"}
  - {name: flow_into_A, eq: "A.m_flow == m_flow_AT - m_flow_PA"}
  - {name: flow_into_T, eq: "T.m_flow == -m_flow_AT"}
