schema_version: 1
circuit: singular_loop
components:
  part: {type: testparts/DependentEquations}
