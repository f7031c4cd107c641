schema_version: 1
component: SpringWithPreload
doc: >
  Massless linear compression spring with a preload, between two flanges: it
  pushes its ends apart with f_compression = preload + k (s_rel0 - s_rel),
  where s_rel = flange_b.s - flange_a.s is its length (relative position) and
  s_rel0 the installed length at which it pushes with the preload. It
  reaches zero force at its free length s_rel0 + preload / k; a spring that
  rests on its seats (lift_off = 1, the default) lifts off there and carries
  no tension beyond it, one fixed at both ends (lift_off = 0) stays linear and
  pulls. This is the bias spring of PUMP_MODEL.md section 6 (A13):
  F_s = F_s0 + k_s x_act, with F_s0 = preload the force at alpha_max and
  x_act = s_rel0 - s_rel the extra compression. Sign rule of
  hydronet/domains.py: the spring pushes flange_b in +s and flange_a in -s,
  so the forces acting ON it are flange_b.f = -f_compression and
  flange_a.f = +f_compression.
ports:
  flange_a: {domain: translational, doc: "seat end of the spring (pushed towards -s)"}
  flange_b: {domain: translational, doc: "moving end of the spring (pushed towards +s)"}
parameters:
  k: {unit: N/m, min: 0, doc: "spring stiffness"}
  preload: {unit: N, default: 0, min: 0, doc: "compression force at the installed length s_rel0 (F_s0 of PUMP_MODEL.md section 6)"}
  s_rel0: {unit: m, default: 0, doc: "installed length: flange_b.s - flange_a.s at which the spring pushes with the preload"}
  lift_off: {unit: 1, default: 1, min: 0, max: 1, doc: "1: the spring rests on its seats and carries no tension beyond its free length s_rel0 + preload/k; 0: linear everywhere"}
variables:
  f_compression: {unit: N, nominal: 100, doc: "force with which the spring pushes its flanges apart"}
equations:
  - {name: preloaded_hooke_law, eq: "f_compression == (max(preload + k * (s_rel0 - (flange_b.s - flange_a.s)), 0) if lift_off > 0.5 else preload + k * (s_rel0 - (flange_b.s - flange_a.s)))"}
  - {name: force_at_b, eq: "flange_b.f == -f_compression"}
  - {name: massless, eq: "flange_a.f + flange_b.f == 0"}
