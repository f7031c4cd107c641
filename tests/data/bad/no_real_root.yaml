schema_version: 1
circuit: no_real_root
components:
  part: {type: testparts/NoRealRoot}
simulation: {t_end: 1 s}
