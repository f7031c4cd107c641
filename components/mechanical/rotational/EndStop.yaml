schema_version: 1
component: EndStop
doc: >
  Elastic end stops for a relative rotation phi_rel = flange_b.phi -
  flange_a.phi limited to [phi_min, phi_max]: no torque inside the range;
  outside it a stiff torsion spring k and a damper d act on the penetration.
  These are the swash-plate end stops of PUMP_MODEL.md section 6 at
  alpha = 0 and alpha = alpha_max: T_stop = -k_st (alpha - alpha_max) -
  c_st dalpha/dt for alpha > alpha_max and T_stop = -k_st alpha - c_st
  dalpha/dt for alpha < 0, with flange_a on the housing (a Fixed at 0),
  flange_b on the swash plate, phi_min = 0 and phi_max = alpha_max. As in that
  spec the damping acts on the full velocity while a stop is penetrated (a
  fast rebound can pull briefly). Sign rule of hydronet/domains.py as for a
  spring: flange_b.tau = tau, flange_a.tau = -tau, so the torque on the plate
  is T_stop = -tau. The static penetration under a torque T is T / k.
  Defaults are the section 11.5 values k_st = 2e5 N m/rad, c_st = 100 N m s/rad.
ports:
  flange_a: {domain: rotational, doc: "housing side of the stops"}
  flange_b: {domain: rotational, doc: "moving side (the swash plate), whose rotation relative to flange_a is limited"}
parameters:
  phi_min: {unit: rad, default: 0, doc: "lower end of the free rotation (flange_b.phi - flange_a.phi); 0 for the swash plate"}
  phi_max: {unit: rad, doc: "upper end of the free rotation (flange_b.phi - flange_a.phi); alpha_max for the swash plate"}
  k: {unit: N*m/rad, default: 2e5, min: 0, doc: "contact stiffness of the stops (k_st)"}
  d: {unit: N*m*s/rad, default: 100, min: 0, doc: "contact damping of the stops (c_st, acts only while a stop is penetrated)"}
variables:
  tau: {unit: N*m, nominal: 10, doc: "stop torque, positive beyond phi_max (turns flange_b towards -phi), negative below phi_min"}
equations:
  - name: stop_law
    eq: >-
      tau == (k * (flange_b.phi - flange_a.phi - phi_max) + d * der(flange_b.phi - flange_a.phi)
      if flange_b.phi - flange_a.phi > phi_max else
      (k * (flange_b.phi - flange_a.phi - phi_min) + d * der(flange_b.phi - flange_a.phi)
      if flange_b.phi - flange_a.phi < phi_min else 0))
  - {name: torque_at_b, eq: "flange_b.tau == tau"}
  - {name: massless, eq: "flange_a.tau + flange_b.tau == 0"}
