schema_version: 1
component: Tank
doc: >
  Reservoir open to the atmosphere, large enough that its pressure does not
  change: it holds its port at the absolute tank pressure p whatever flows in or
  out (an ideal pressure source). The pump sucks from it and the load valve,
  the servo valve and the leakage drain to it or to the case, both at 1 bar
  absolute in PUMP_MODEL.md section 11.4 (p_tank, p_case). Only the
  pressure is modelled: no level, temperature or air release.
extends: hydraulic/PartialOnePort
parameters:
  p: {unit: Pa, default: 1 bar, min: 0, doc: 'absolute tank pressure p_tank (section 11.4)'}
equations:
  - {name: tank_pressure, eq: "port.p == p"}
