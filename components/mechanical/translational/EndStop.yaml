schema_version: 1
component: EndStop
doc: >
  Elastic end stops for a relative travel s_rel = flange_b.s - flange_a.s
  limited to [s_min, s_max]: no force inside the range; outside it a stiff
  spring k and a damper d act on the penetration, f = k (s_rel - s_max) +
  d ds_rel/dt above s_max and f = k (s_rel - s_min) + d ds_rel/dt below
  s_min. It is the translational form of the swash-plate end stops of
  PUMP_MODEL.md section 6 (T_stop = -k_st (alpha - alpha_max) -
  c_st dalpha/dt beyond alpha_max), and like them the damping acts on the
  full relative velocity while the stop is penetrated (the section 6 form; a
  fast rebound can therefore pull briefly, as in that spec). Mount it with
  flange_a on the frame (a Fixed) and flange_b on the moving body. Sign rule of
  hydronet/domains.py as for a spring: flange_b.f = f, flange_a.f = -f, so
  a positive f (beyond s_max) pushes the body back towards the range. The
  static penetration under a load F is F / k.
ports:
  flange_a: {domain: translational, doc: "frame side of the stops"}
  flange_b: {domain: translational, doc: "moving side, whose travel relative to flange_a is limited"}
parameters:
  s_min: {unit: m, doc: "lower end of the free travel (flange_b.s - flange_a.s)"}
  s_max: {unit: m, doc: "upper end of the free travel (flange_b.s - flange_a.s)"}
  k: {unit: N/m, min: 0, doc: "contact stiffness of the stops"}
  d: {unit: N*s/m, default: 0, min: 0, doc: "contact damping of the stops (acts only while a stop is penetrated)"}
variables:
  f: {unit: N, nominal: 100, doc: "stop force, positive beyond s_max (pushes flange_b towards -s), negative below s_min"}
equations:
  - name: stop_law
    eq: >-
      f == (k * (flange_b.s - flange_a.s - s_max) + d * der(flange_b.s - flange_a.s)
      if flange_b.s - flange_a.s > s_max else
      (k * (flange_b.s - flange_a.s - s_min) + d * der(flange_b.s - flange_a.s)
      if flange_b.s - flange_a.s < s_min else 0))
  - {name: force_at_b, eq: "flange_b.f == f"}
  - {name: massless, eq: "flange_a.f + flange_b.f == 0"}
