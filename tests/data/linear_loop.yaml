schema_version: 1
circuit: linear_loop
doc: >
  Two constant-conductance resistors in series between 100 bar and 1 bar: a
  linear algebraic loop in the middle pressure, p_m = (G1 p_h + G2 p_l) / (G1 + G2).
components:
  supply: {type: hydraulic/PressureSource, p: 100 bar}
  first:  {type: testparts/LinearResistor, conductance: 2e-7}
  second: {type: testparts/LinearResistor, conductance: 6e-7}
  tank:   {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  inlet:  [supply.port, first.a]
  middle: [first.b, second.a]
  outlet: [second.b, tank.port]
simulation: {t_end: 0.01 s}
