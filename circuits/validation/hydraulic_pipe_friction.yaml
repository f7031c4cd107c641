schema_version: 1
circuit: hydraulic_pipe_friction
doc: >
  Steady flow through a 5 m hose of 10 mm bore between a 20 bar supply and the
  tank, with both friction terms of hydraulic/InertiaPipe: the flow starts
  from rest, accelerates with the time constant of the oil column and settles
  where the pressure difference equals the friction drop,
  p_supply - p_tank = 128 mu L Q / (pi d^4) + f (L/d) rho c^2 / 2 with
  Q = c pi d^2 / 4: a quadratic in Q with one positive root (about 66 L/min
  here, Reynolds number about 4300, with the Darcy factor f = 0.03 taken as given).
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa, density: 860 kg/m^3}
components:
  supply: {type: hydraulic/PressureSource, p: 20 bar}
  hose:   {type: hydraulic/InertiaPipe, length: 5 m, diameter: 10 mm, viscosity: 0.028 Pa*s, friction_factor: 0.03}
  tank:   {type: hydraulic/Tank, p: 1 bar}
nodes:
  inlet:  [supply.port, hose.a]
  outlet: [hose.b, tank.port]
simulation: {t_end: 0.5 s, method: BDF, rtol: 1e-9, atol: 1e-9}
