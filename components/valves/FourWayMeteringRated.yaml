schema_version: 1
component: FourWayMeteringRated
doc: >
  valves/FourWayMetering sized by its rated flow instead of its area
  gradient: rated_flow is the volume flow through one fully open edge
  (position = max_stroke, critical centre) at the rated pressure drop across
  that edge, for an incompressible oil of density rated_density,
  Q_rated = C_d (w x_max + A_lk) sqrt(2 dp_rated / rho_rated) (the orifice law
  of PUMP_MODEL.md section 2 in its incompressible limit), so
  w = (Q_rated / (C_d sqrt(2 dp_rated / rho_rated)) - A_lk) / x_max. Catalogues
  that quote the flow at a total valve drop P->A->B->T split that drop
  over two edges: give rated_pressure_drop per edge. The equations are those
  of valves/PartialFourWayMetering.
extends: valves/PartialFourWayMetering
parameters:
  rated_flow: {unit: m^3/s, min: 0, doc: 'volume flow through one fully open edge at the rated pressure drop'}
  rated_pressure_drop: {unit: Pa, default: 35 bar, min: 1, doc: 'pressure drop across one edge at which rated_flow is quoted (per land)'}
  rated_density: {unit: kg/m^3, default: 860 kg/m^3, min: 1, doc: 'oil density of the rating'}
  area_gradient:
    unit: m
    default: (rated_flow / (C_d * sqrt(2 * rated_pressure_drop / rated_density)) - leakage_area) / max_stroke
    min: 0
    doc: 'area gradient w, computed from the rated flow (give it directly only to override the rating)'
