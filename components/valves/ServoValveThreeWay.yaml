schema_version: 1
component: ServoValveThreeWay
doc: >
  The three-way servo valve of PUMP_MODEL.md section 9 that meters
  oil into and out of the displacement actuator (section 8): a second-order
  spool (valves/Spool; natural frequency f_n, damping zeta, stroke x_max, or
  the ideal valve of section 10.3 with ideal = 1) driving critical-centre
  metering edges (valves/ThreeWayMetering; A_PA = w max(s, 0) + A_lk,
  A_AT = w max(-s, 0) + A_lk with the position clipped to +-x_max, orifice
  law of section 2 with C_d = 0.7). Normalised command u in [-1, 1]: u > 0
  opens P->A (pressurise the actuator, destroke), u < 0 opens A->T (drain to
  the case, upstroke). The spool states are spool.s and spool.v; the edge
  flows metering.m_flow_PA and metering.m_flow_AT. Defaults from section
  11.6 (w = 31.4 mm, x_max = 1.3 mm, A_lk = 0.01 mm^2, 150 Hz, 0.7).
ports:
  P: {domain: hydraulic, doc: 'supply port (the delivery pressure p_2M)'}
  A: {domain: hydraulic, doc: 'actuator port'}
  T: {domain: hydraulic, doc: 'tank / case port'}
  command: {domain: input, unit: 1, doc: 'normalised valve command u in [-1, 1] (> 0 opens P->A)'}
parameters:
  natural_frequency: {unit: Hz, default: 150 Hz, min: 1e-6, doc: 'undamped natural frequency f_n of the spool (section 11.6)'}
  damping_ratio: {unit: 1, default: 0.7, min: 0, doc: 'damping ratio zeta of the spool (section 11.6)'}
  max_stroke: {unit: m, default: 1.3 mm, min: 1e-12, doc: 'stroke x_max at full command and mechanical stop (section 11.6)'}
  ideal: {unit: 1, default: 0, min: 0, max: 1, doc: '1 for the ideal servo valve of section 10.3 (position = x_max u), 0 for the second-order spool'}
  area_gradient: {unit: m, default: 31.4 mm, min: 0, doc: 'area gradient w of the metering edges (section 11.6)'}
  leakage_area: {unit: m^2, default: 1e-8, min: 0, doc: 'leakage area A_lk of each land (section 11.6)'}
  overlap_PA: {unit: m, default: 0, doc: 'overlap of the P->A edge (> 0 overlap, < 0 underlap)'}
  overlap_AT: {unit: m, default: 0, doc: 'overlap of the A->T edge (> 0 overlap, < 0 underlap)'}
  C_d: {unit: 1, default: 0.7, min: 0, max: 1, doc: 'discharge coefficient of the edges (section 2)'}
  dp_transition: {unit: Pa, default: 2 kPa, min: 1, doc: 'regularisation pressure drop of the orifice law (section 2)'}
components:
  spool:
    type: valves/Spool
    natural_frequency: natural_frequency
    damping_ratio: damping_ratio
    max_stroke: max_stroke
    ideal: ideal
  metering:
    type: valves/ThreeWayMetering
    area_gradient: area_gradient
    max_stroke: max_stroke
    leakage_area: leakage_area
    overlap_PA: overlap_PA
    overlap_AT: overlap_AT
    C_d: C_d
    dp_transition: dp_transition
nodes:
  command_in: [command, spool.command]
  spool_to_edges: [spool.position, metering.spool_position]
  supply: [P, metering.P]
  actuator: [A, metering.A]
  tank: [T, metering.T]
