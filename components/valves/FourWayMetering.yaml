schema_version: 1
component: FourWayMetering
doc: >
  Metering edges of a four-way servo valve (ports P, A, B, T; spool position
  input), sized by the area gradient w of every edge: a positive position
  opens P->A and B->T, a negative one P->B and A->T, each edge with its own
  overlap and the leakage area A_lk, flows by the orifice law of
  PUMP_MODEL.md section 2. The physics is described in
  valves/PartialFourWayMetering; valves/FourWayMeteringRated is the same
  valve sized by a rated flow. Defaults from section 11.6.
extends: valves/PartialFourWayMetering
parameters:
  area_gradient: {unit: m, default: 31.4 mm, min: 0, doc: 'area gradient w of every edge, opened area per spool travel (section 11.6: 31.4 mm)'}
