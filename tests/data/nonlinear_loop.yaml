schema_version: 1
circuit: nonlinear_loop
doc: >
  Two square-root orifices in series between 100 bar and 1 bar: a nonlinear
  algebraic loop in the middle pressure, solved by Newton in the generated code;
  by hand K1^2 (p_h - p_m) = K2^2 (p_m - p_l).
components:
  supply: {type: hydraulic/PressureSource, p: 100 bar}
  first:  {type: testparts/SquareRootOrifice, K: 2e-5}
  second: {type: testparts/SquareRootOrifice, K: 1e-5}
  tank:   {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  inlet:  [supply.port, first.a]
  middle: [first.b, second.a]
  outlet: [second.b, tank.port]
simulation: {t_end: 0.01 s}
