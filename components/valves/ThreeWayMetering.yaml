schema_version: 1
component: ThreeWayMetering
doc: >
  Metering edges of the three-way servo valve of PUMP_MODEL.md
  section 9 (ports P, A, T; spool position input), sized by the area
  gradient w: A_PA = w max(s - o_PA, 0) + A_lk, A_AT = w max(-s - o_AT, 0) +
  A_lk with s clipped to +-x_max, and the orifice law of section 2 on each
  edge. The physics and its accuracy are described in
  valves/PartialThreeWayMetering; valves/ThreeWayMeteringRated is the same
  valve sized by a rated flow. Defaults from section 11.6.
extends: valves/PartialThreeWayMetering
parameters:
  area_gradient: {unit: m, default: 31.4 mm, min: 0, doc: 'area gradient w, opened area per spool travel (section 11.6: pi 10 mm = 31.4 mm, a full annulus on a 10 mm spool)'}
