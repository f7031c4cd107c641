schema_version: 1
component: PartialFourWayMetering
partial: true
doc: >
  Metering edges of a four-way servo valve (ports P supply, A and B
  consumers, T tank), the four-way extension of the three-way valve of
  PUMP_MODEL.md section 9 for a double-acting actuator. The spool
  position is clipped to +-max_stroke (mechanical stops); a positive position
  opens P->A and B->T, a negative one P->B and A->T:
  A_PA = w max(s - o_PA, 0) + A_lk, A_BT = w max(s - o_BT, 0) + A_lk,
  A_PB = w max(-s - o_PB, 0) + A_lk, A_AT = w max(-s - o_AT, 0) + A_lk,
  with the area gradient w, a constant leakage area A_lk on each land and a
  per-edge overlap o (o > 0 overlap: closed over the first o of travel;
  o < 0 underlap: open by w |o| at centre; 0 critical centre). Each edge
  passes the mass flow of the orifice law of section 2 (seed Eq. 4) written as
  in valves/ThreeWayMetering: m_flow = C_d A rho(p_lo) sqrt(2 vbar) dp /
  (dp^2 + dp_transition^2)^(1/4), vbar the mean specific volume over the
  pressure drop by Simpson's rule from the fluid density (the accuracy is
  discussed there), rho(p_lo) the throat density. Positive edge flows run
  P->A, P->B, A->T and B->T. Extended by valves/FourWayMetering (sized by
  its area gradient) and valves/FourWayMeteringRated (sized by a rated flow).
  Defaults from section 11.6.
ports:
  P: {domain: hydraulic, doc: 'supply port'}
  A: {domain: hydraulic, doc: 'consumer port A (fed from P when the position is positive)'}
  B: {domain: hydraulic, doc: 'consumer port B (fed from P when the position is negative)'}
  T: {domain: hydraulic, doc: 'tank port'}
  spool_position: {domain: input, unit: m, doc: 'spool position s (positive opens P->A and B->T)'}
parameters:
  area_gradient: {unit: m, min: 0, doc: 'area gradient w of every edge, opened area per spool travel (section 11.6: 31.4 mm); the extending part gives its value'}
  max_stroke: {unit: m, default: 1.3 mm, min: 0, doc: 'mechanical stop x_max: the position is clipped to +-max_stroke before the areas are evaluated'}
  leakage_area: {unit: m^2, default: 1e-8, min: 0, doc: 'constant leakage area A_lk of each land (section 11.6: 0.01 mm^2)'}
  overlap_PA: {unit: m, default: 0, doc: 'overlap of the P->A edge (> 0 overlap, < 0 underlap)'}
  overlap_BT: {unit: m, default: 0, doc: 'overlap of the B->T edge (> 0 overlap, < 0 underlap)'}
  overlap_PB: {unit: m, default: 0, doc: 'overlap of the P->B edge (> 0 overlap, < 0 underlap)'}
  overlap_AT: {unit: m, default: 0, doc: 'overlap of the A->T edge (> 0 overlap, < 0 underlap)'}
  C_d: {unit: 1, default: 0.7, min: 0, max: 1, doc: 'discharge coefficient of the metering edges (section 2: 0.7)'}
  dp_transition: {unit: Pa, default: 2 kPa, min: 1, doc: 'regularisation pressure drop dp_cr of section 2 (0.02 bar)'}
variables:
  stroke: {unit: m, nominal: 1e-3, doc: 'spool position clipped to +-max_stroke'}
  area_PA: {unit: m^2, nominal: 1e-5, doc: 'open area of the P->A edge'}
  area_BT: {unit: m^2, nominal: 1e-5, doc: 'open area of the B->T edge'}
  area_PB: {unit: m^2, nominal: 1e-5, doc: 'open area of the P->B edge'}
  area_AT: {unit: m^2, nominal: 1e-5, doc: 'open area of the A->T edge'}
  specific_volume_PA: {unit: m^3/kg, nominal: 1e-3, doc: 'mean specific volume between P and A (Simpson)'}
  specific_volume_BT: {unit: m^3/kg, nominal: 1e-3, doc: 'mean specific volume between B and T (Simpson)'}
  specific_volume_PB: {unit: m^3/kg, nominal: 1e-3, doc: 'mean specific volume between P and B (Simpson)'}
  specific_volume_AT: {unit: m^3/kg, nominal: 1e-3, doc: 'mean specific volume between A and T (Simpson)'}
  m_flow_PA: {unit: kg/s, nominal: 1, doc: 'mass flow from P to A'}
  m_flow_BT: {unit: kg/s, nominal: 1, doc: 'mass flow from B to T'}
  m_flow_PB: {unit: kg/s, nominal: 1, doc: 'mass flow from P to B'}
  m_flow_AT: {unit: kg/s, nominal: 1, doc: 'mass flow from A to T'}
equations:
  - {name: mechanical_stops, eq: "stroke == clip(spool_position, -max_stroke, max_stroke)"}
  - {name: area_P_to_A, eq: "area_PA == area_gradient * max(stroke - overlap_PA, 0) + leakage_area"}
  - {name: area_B_to_T, eq: "area_BT == area_gradient * max(stroke - overlap_BT, 0) + leakage_area"}
  - {name: area_P_to_B, eq: "area_PB == area_gradient * max(-stroke - overlap_PB, 0) + leakage_area"}
  - {name: area_A_to_T, eq: "area_AT == area_gradient * max(-stroke - overlap_AT, 0) + leakage_area"}
  - name: mean_specific_volume_P_A
    eq: "specific_volume_PA == (1 / fluid.rho(P.p) + 4 / fluid.rho((P.p + A.p) / 2) + 1 / fluid.rho(A.p)) / 6"
  - name: mean_specific_volume_B_T
    eq: "specific_volume_BT == (1 / fluid.rho(B.p) + 4 / fluid.rho((B.p + T.p) / 2) + 1 / fluid.rho(T.p)) / 6"
  - name: mean_specific_volume_P_B
    eq: "specific_volume_PB == (1 / fluid.rho(P.p) + 4 / fluid.rho((P.p + B.p) / 2) + 1 / fluid.rho(B.p)) / 6"
  - name: mean_specific_volume_A_T
    eq: "specific_volume_AT == (1 / fluid.rho(A.p) + 4 / fluid.rho((A.p + T.p) / 2) + 1 / fluid.rho(T.p)) / 6"
  - name: orifice_law_P_to_A
    eq: >-
      m_flow_PA == C_d * area_PA * fluid.rho(min(P.p, A.p)) * sqrt(2 * specific_volume_PA)
      * (P.p - A.p) / ((P.p - A.p)**2 + dp_transition**2)**0.25
  - name: orifice_law_B_to_T
    eq: >-
      m_flow_BT == C_d * area_BT * fluid.rho(min(B.p, T.p)) * sqrt(2 * specific_volume_BT)
      * (B.p - T.p) / ((B.p - T.p)**2 + dp_transition**2)**0.25
  - name: orifice_law_P_to_B
    eq: >-
      m_flow_PB == C_d * area_PB * fluid.rho(min(P.p, B.p)) * sqrt(2 * specific_volume_PB)
      * (P.p - B.p) / ((P.p - B.p)**2 + dp_transition**2)**0.25
  - name: orifice_law_A_to_T
    eq: >-
      m_flow_AT == C_d * area_AT * fluid.rho(min(A.p, T.p)) * sqrt(2 * specific_volume_AT)
      * (A.p - T.p) / ((A.p - T.p)**2 + dp_transition**2)**0.25
  - {name: flow_into_P, eq: "P.m_flow == m_flow_PA + m_flow_PB"}
  - {name: flow_into_A, eq: "A.m_flow == m_flow_AT - m_flow_PA"}
  - {name: flow_into_B, eq: "B.m_flow == m_flow_BT - m_flow_PB"}
  - {name: flow_into_T, eq: "T.m_flow == -m_flow_AT - m_flow_BT"}
