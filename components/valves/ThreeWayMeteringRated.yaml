schema_version: 1
component: ThreeWayMeteringRated
doc: >
  valves/ThreeWayMetering sized by its rated flow instead of its area
  gradient, as valve catalogues do: rated_flow is the volume flow through one
  fully open edge (position = max_stroke, critical centre) at the rated
  pressure drop, for an incompressible oil of density rated_density,
  Q_rated = C_d (w x_max + A_lk) sqrt(2 dp_rated / rho_rated) (the orifice law
  of PUMP_MODEL.md section 2 in its incompressible limit). The area
  gradient follows, w = (Q_rated / (C_d sqrt(2 dp_rated / rho_rated)) - A_lk)
  / x_max; the equations are those of valves/PartialThreeWayMetering. Section 11.6
  quotes about 155 L/min at 35 bar per land for w = 31.4 mm and x_max = 1.3 mm.
extends: valves/PartialThreeWayMetering
parameters:
  rated_flow: {unit: m^3/s, min: 0, doc: 'volume flow through one fully open edge at the rated pressure drop (catalogue value, e.g. 155 L/min)'}
  rated_pressure_drop: {unit: Pa, default: 35 bar, min: 1, doc: 'pressure drop across one edge at which rated_flow is quoted (35 bar per land is the usual catalogue basis)'}
  rated_density: {unit: kg/m^3, default: 860 kg/m^3, min: 1, doc: 'oil density of the rating'}
  area_gradient:
    unit: m
    default: (rated_flow / (C_d * sqrt(2 * rated_pressure_drop / rated_density)) - leakage_area) / max_stroke
    min: 0
    doc: 'area gradient w, computed from the rated flow (give it directly only to override the rating)'
