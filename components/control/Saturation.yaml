schema_version: 1
component: Saturation
doc: >
  Hard limiter: output = clip(input, lower_limit, upper_limit), the input
  itself between the limits. With the defaults it is the saturation of the
  total valve command, u = sat_[-1,1](u_LS + u_AC), of PUMP_MODEL.md
  section 10.1. The limits must satisfy lower_limit <= upper_limit. The
  output has kinks (not jumps) at the limits.
ports:
  input: {domain: input, doc: the signal to limit}
  output: {domain: output, doc: the limited signal}
parameters:
  lower_limit: {unit: 1, default: -1, doc: 'lower limit of the output, in the SI unit of the signal'}
  upper_limit: {unit: 1, default: 1, doc: 'upper limit of the output (>= lower_limit), in the SI unit of the signal'}
equations:
  - {name: saturation_law, eq: "output == clip(input, lower_limit, upper_limit)"}
