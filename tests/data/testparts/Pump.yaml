schema_version: 1
component: Pump
doc: >
  Test composite with a count array: 'pistons' chambers (testparts/Chamber)
  of volume V_piston (1 + index / count) each, all delivering into the
  composite's outlet, which also feeds a Leak composite one level down.
ports:
  outlet: {domain: hydraulic, doc: the delivery port}
parameters:
  pistons: {unit: 1, default: 4, structural: true, doc: number of chambers}
  V_piston: {unit: m^3, default: 1e-5, doc: volume of the first chamber}
  p_start: {unit: Pa, default: 50 bar, doc: initial chamber pressure}
components:
  piston: {type: testparts/Chamber, count: pistons, V: "V_piston * (1 + index / count)", p_start: p_start}
  leak:   {type: testparts/Leak}
nodes:
  manifold: ["piston[*].port", leak.inlet, outlet]
