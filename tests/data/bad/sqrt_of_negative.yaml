schema_version: 1
circuit: sqrt_of_negative
components:
  tank: {type: testparts/SquareRootDecay}
simulation: {t_end: 2 s}
