schema_version: 1
component: Constant
doc: >
  Constant signal source: output = value for all time. Signal blocks carry no
  unit of their own, so the value is a plain number in the SI unit of the
  signal it stands for (a load-sensing set-point of 130 bar is written
  1.3e7, a normalised valve command is dimensionless). Used for the exogenous
  set-point p_LS of PUMP_MODEL.md section 10.1.
ports:
  output: {domain: output, doc: the constant signal}
parameters:
  value: {unit: 1, default: 0, doc: 'the value of the signal, a number in the SI unit of the signal'}
equations:
  - {name: constant_value, eq: "output == value"}
