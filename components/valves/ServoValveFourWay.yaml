schema_version: 1
component: ServoValveFourWay
doc: >
  Four-way servo valve for a double-acting actuator: the second-order spool
  of PUMP_MODEL.md section 9 (valves/Spool; or the ideal valve of
  section 10.3 with ideal = 1) driving four metering edges
  (valves/FourWayMetering; positive position opens P->A and B->T, negative
  P->B and A->T, per-edge overlap, leakage area A_lk on each land, orifice
  law of section 2). The spool states are spool.s and spool.v; the edge flows
  metering.m_flow_PA, _PB, _AT and _BT. Defaults from section 11.6.
ports:
  P: {domain: hydraulic, doc: 'supply port'}
  A: {domain: hydraulic, doc: 'consumer port A (fed when the command is positive)'}
  B: {domain: hydraulic, doc: 'consumer port B (fed when the command is negative)'}
  T: {domain: hydraulic, doc: 'tank port'}
  command: {domain: input, unit: 1, doc: 'normalised valve command u in [-1, 1]'}
parameters:
  natural_frequency: {unit: Hz, default: 150 Hz, min: 1e-6, doc: 'undamped natural frequency f_n of the spool (section 11.6)'}
  damping_ratio: {unit: 1, default: 0.7, min: 0, doc: 'damping ratio zeta of the spool (section 11.6)'}
  max_stroke: {unit: m, default: 1.3 mm, min: 1e-12, doc: 'stroke x_max at full command and mechanical stop'}
  ideal: {unit: 1, default: 0, min: 0, max: 1, doc: '1 for the ideal servo valve (position = x_max u), 0 for the second-order spool'}
  area_gradient: {unit: m, default: 31.4 mm, min: 0, doc: 'area gradient w of every metering edge'}
  leakage_area: {unit: m^2, default: 1e-8, min: 0, doc: 'leakage area A_lk of each land'}
  overlap_PA: {unit: m, default: 0, doc: 'overlap of the P->A edge (> 0 overlap, < 0 underlap)'}
  overlap_BT: {unit: m, default: 0, doc: 'overlap of the B->T edge (> 0 overlap, < 0 underlap)'}
  overlap_PB: {unit: m, default: 0, doc: 'overlap of the P->B edge (> 0 overlap, < 0 underlap)'}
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
    type: valves/FourWayMetering
    area_gradient: area_gradient
    max_stroke: max_stroke
    leakage_area: leakage_area
    overlap_PA: overlap_PA
    overlap_BT: overlap_BT
    overlap_PB: overlap_PB
    overlap_AT: overlap_AT
    C_d: C_d
    dp_transition: dp_transition
nodes:
  command_in: [command, spool.command]
  spool_to_edges: [spool.position, metering.spool_position]
  supply: [P, metering.P]
  port_A: [A, metering.A]
  port_B: [B, metering.B]
  tank: [T, metering.T]
