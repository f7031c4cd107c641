schema_version: 1
circuit: filling_with_relief
doc: >
  A flow source fills a 2 L volume that bleeds to tank through a laminar
  orifice; a second branch ends in a plug (a deliberately closed port). The
  pressure rises towards p_tank + Q/G = 51 bar with time constant V/(B G).
fluid: {type: fluids/Liquid}
components:
  pump:   {type: hydraulic/FlowSource, Q: 30 L/min}
  volume: {type: hydraulic/Volume, V: 2 L, p0: 1 bar}
  relief: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}
  tank:   {type: hydraulic/PressureSource, p: 1 bar}
  branch: {type: hydraulic/LaminarOrifice, G: 1e-12 m^3/(s*Pa)}
  cap:    {type: hydraulic/Plug}
nodes:
  supply: [pump.port, volume.port, relief.a, branch.a]
  drain:  [relief.b, tank.port]
  dead_end: [branch.b, cap.port]
simulation: {t_end: 1 s, rtol: 1e-9, atol: 1e-6}
