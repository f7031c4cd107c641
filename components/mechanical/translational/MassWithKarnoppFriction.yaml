schema_version: 1
component: MassWithKarnoppFriction
doc: >
  Rigid sliding mass m (two rigid flanges at its position s) with Karnopp
  stick-slip friction against the frame. It is the translational form of
  PUMP_MODEL.md section 7 (seed Eq. 17, A15), in ODE form.
  f_applied = flange_a.f + flange_b.f is the net force the rest of the
  circuit applies to the mass, ds/dt = v, and, as in the table of section 7:
  stick (|v| < v_threshold and |f_applied| <= f_static): the contact takes
  the whole applied force, f_friction = f_applied, and the residual velocity
  relaxes to zero, dv/dt = -v / stick_relaxation_time;
  break-away (|v| < v_threshold and |f_applied| > f_static):
  f_friction = f_static sign(f_applied), m dv/dt = f_applied - f_friction;
  slip (|v| >= v_threshold): f_friction = [f_coulomb + (f_static -
  f_coulomb) exp(-stribeck_decay |v|)] sign(v) + viscous_friction v (the
  Stribeck decay from static to Coulomb friction plus the viscous term),
  m dv/dt = f_applied - f_friction.
  One deliberate difference from the table: the relaxation -v / tau_st acts
  in the whole velocity band, during break-away too, so that dv/dt is
  continuous where |f_applied| crosses f_static inside the band; otherwise an
  applied force that depends on the velocity (a damper, end-stop damping)
  makes both band rows push v onto the surface |f_applied(v)| = f_static, a
  sliding mode on which the solver's step size collapses. The price is an
  extra force (m / tau_st) v inside the band, at most m v_threshold / tau_st:
  from rest the mass leaves the band once |f_applied| exceeds f_static by
  that much. Keep it small against f_static, and tau_st below
  m / viscous_friction.
  Why mass and friction are ONE part (as Modelica's MassWithStopAndFriction):
  Karnopp's law needs the net applied force, and that is only defined on the
  body. A separate friction element between the frame and a Mass would see
  only its own flange force, which the node balance sets from the unknown
  acceleration, so its stick test would be circular (an algebraic loop
  through a discontinuity). Inside one part f_applied is the sum of the
  flange forces of everything attached. Stick is exact: from rest the
  velocity stays zero (dv/dt = -v / tau_st has no drift), and a mass that
  sticks from slip moves at most v_threshold * stick_relaxation_time more
  before it stands still. The flange speed is the state v itself (the spec's
  alpha_dot* = 0 to within that bound), so dampers or end stops attached to a
  flange read a continuous state and no algebraic loop runs through the stick
  switch. Attach further masses through compliant parts or add them to m: a
  rigid link would put their inertia force into f_applied. The right-hand
  side is discontinuous at |v| = v_threshold: use a small max_step
  (section 10.5).
ports:
  flange_a: {domain: translational, doc: "left flange, at the mass position s"}
  flange_b: {domain: translational, doc: "right flange, at the mass position s"}
parameters:
  m: {unit: kg, min: 1e-12, doc: "mass of the sliding body (positive)"}
  f_static: {unit: N, min: 0, doc: "static (break-away) friction force, the largest force the contact can hold"}
  f_coulomb: {unit: N, min: 0, doc: "Coulomb (kinetic) friction force at high speed"}
  stribeck_decay: {unit: s/m, default: 0, min: 0, doc: "Stribeck decay constant: the friction falls from f_static towards f_coulomb as exp(-stribeck_decay |v|); 0 keeps it at f_static"}
  viscous_friction: {unit: N*s/m, default: 0, min: 0, doc: "viscous friction coefficient"}
  v_threshold: {unit: m/s, default: 1e-4, min: 0, doc: "Karnopp velocity band: below it the mass can stick"}
  stick_relaxation_time: {unit: s, default: 2e-4, min: 1e-12, doc: "time constant with which the residual velocity decays to zero while stuck (tau_st)"}
  s0: {unit: m, default: 0, doc: "start position of the mass"}
  v0: {unit: m/s, default: 0, doc: "start velocity of the mass"}
variables:
  s: {unit: m, start: s0, nominal: 0.01, doc: "position of the mass"}
  v: {unit: m/s, start: v0, nominal: 0.1, doc: "velocity of the mass, ds/dt"}
  a: {unit: m/s^2, nominal: 10, doc: "acceleration of the mass, dv/dt"}
  f_applied: {unit: N, nominal: 100, doc: "net force applied to the mass by everything attached"}
  f_friction: {unit: N, nominal: 100, doc: "friction force of the contact, opposing the motion"}
  sticking: {unit: 1, doc: "1 while the mass sticks, 0 while it breaks away or slips"}
equations:
  - {name: position_a, eq: "flange_a.s == s"}
  - {name: position_b, eq: "flange_b.s == s"}
  - {name: kinematics, eq: "der(s) == v"}
  - {name: applied_force, eq: "f_applied == flange_a.f + flange_b.f"}
  - name: stick_condition
    eq: "sticking == (1 if abs(v) < v_threshold and abs(f_applied) <= f_static else 0)"
  - name: karnopp_friction
    eq: >-
      f_friction == (f_applied if sticking > 0.5 else
      (f_static * sign(f_applied) if abs(v) < v_threshold else
      (f_coulomb + (f_static - f_coulomb) * exp(-stribeck_decay * abs(v))) * sign(v)
      + viscous_friction * v))
  - name: equation_of_motion
    eq: "a == (f_applied - f_friction) / m - (v / stick_relaxation_time if abs(v) < v_threshold else 0)"
  - {name: acceleration, eq: "der(v) == a"}
