schema_version: 1
component: InertiaWithKarnoppFriction
doc: >
  Rigid rotating body (moment of inertia J, two rigid flanges at its angle
  phi) on a bearing with Karnopp stick-slip friction, such as the swash plate
  on its cradle bearing. It implements PUMP_MODEL.md section 7
  (seed Eq. 17, A15) in ODE form. tau_applied = flange_a.tau + flange_b.tau
  is the net torque the rest of the circuit applies to the body (T_tot of
  section 7), dphi/dt = w, and, as in the table of section 7:
  stick (|w| < w_threshold and |tau_applied| <= tau_static): the bearing
  takes the whole applied torque, tau_friction = tau_applied, and the
  residual velocity relaxes to zero, dw/dt = -w / stick_relaxation_time;
  break-away (|w| < w_threshold and |tau_applied| > tau_static):
  tau_friction = tau_static sign(tau_applied), J dw/dt = tau_applied -
  tau_friction;
  slip (|w| >= w_threshold): tau_friction = [tau_coulomb + (tau_static -
  tau_coulomb) exp(-stribeck_decay |w|)] sign(w) + viscous_friction w (the
  Stribeck decay from static to Coulomb friction plus the viscous term),
  J dw/dt = tau_applied - tau_friction.
  One deliberate difference from the table: the relaxation -w / tau_st acts
  in the whole velocity band, during break-away too, so that dw/dt is
  continuous where |tau_applied| crosses tau_static inside the band. With the
  table as printed, any applied torque that depends on the velocity (the end
  stop damping c_st dalpha/dt, a damper, the piston friction f_i dz_i/dt of
  section 6) makes the two band rows push w from both sides onto the surface
  |tau_applied(w)| = tau_static, a sliding mode on which the solver's step
  size collapses. The price is an extra torque (J / tau_st) w inside the band,
  at most J w_threshold / tau_st (0.2 N m, 0.7 % of T_s,max, with the section
  11.5 values): from rest the body leaves the band once |tau_applied| exceeds
  tau_static by that much. Keep J w_threshold / tau_st small against
  tau_static, and tau_st below J / viscous_friction.
  Why body and friction are ONE part: Karnopp's law needs the net applied
  torque, and that is only defined on the body: a separate friction element
  between the housing and an Inertia would see only its own flange torque,
  which the node balance sets from the unknown acceleration, so the stick
  test would be circular (an algebraic loop through a discontinuity). Inside
  one part tau_applied is the sum of the flange torques of everything
  attached, as in Modelica's MassWithStopAndFriction. Stick is exact: from
  rest the velocity stays zero (dw/dt = -w / tau_st has no drift), and a body
  that sticks from slip moves at most w_threshold * stick_relaxation_time
  more (1e-6 rad with the section 11.5 values) before it stands still. The
  flange speed is the state w itself (the spec's alpha_dot* = 0 to within that
  bound), so dampers, end stops or piston friction attached to the flange read
  a continuous state and no algebraic loop runs through the stick switch.
  Attach further inertias through compliant parts or fold them into J
  (J_eff of section 6): a rigid kinematic link to another mass would put its
  acceleration into tau_applied. The right-hand side is discontinuous at
  |w| = w_threshold: use a small max_step (section 10.5). Defaults are the
  section 11.5 values.
ports:
  flange_a: {domain: rotational, doc: "first flange, at the body angle phi"}
  flange_b: {domain: rotational, doc: "second flange, at the body angle phi"}
parameters:
  J: {unit: kg*m^2, min: 1e-12, doc: "moment of inertia of the body, positive (J_eff of PUMP_MODEL.md section 6)"}
  tau_static: {unit: N*m, default: 30, min: 0, doc: "static (break-away) friction torque T_s,max"}
  tau_coulomb: {unit: N*m, default: 20, min: 0, doc: "Coulomb (kinetic) friction torque T_c at high speed"}
  stribeck_decay: {unit: s/rad, default: 10, min: 0, doc: "Stribeck decay constant c_v: the friction falls from tau_static towards tau_coulomb as exp(-c_v |w|)"}
  viscous_friction: {unit: N*m*s/rad, default: 2, min: 0, doc: "viscous friction coefficient C"}
  w_threshold: {unit: rad/s, default: 5e-3, min: 0, doc: "Karnopp velocity band: below it the body can stick (alpha_dot_th)"}
  stick_relaxation_time: {unit: s, default: 2e-4, min: 1e-12, doc: "time constant tau_st with which the residual velocity decays to zero while stuck"}
  phi0: {unit: rad, default: 0, doc: "start angle of the body"}
  w0: {unit: rad/s, default: 0, doc: "start angular velocity of the body"}
variables:
  phi: {unit: rad, start: phi0, nominal: 0.1, doc: "angle of the body"}
  w: {unit: rad/s, start: w0, nominal: 1, doc: "angular velocity of the body, dphi/dt"}
  a: {unit: rad/s^2, nominal: 100, doc: "angular acceleration of the body, dw/dt"}
  tau_applied: {unit: N*m, nominal: 10, doc: "net torque applied to the body by everything attached (T_tot)"}
  tau_friction: {unit: N*m, nominal: 10, doc: "friction torque of the bearing, opposing the motion (T_a)"}
  sticking: {unit: 1, doc: "1 while the body sticks, 0 while it breaks away or slips"}
equations:
  - {name: angle_a, eq: "flange_a.phi == phi"}
  - {name: angle_b, eq: "flange_b.phi == phi"}
  - {name: kinematics, eq: "der(phi) == w"}
  - {name: applied_torque, eq: "tau_applied == flange_a.tau + flange_b.tau"}
  - name: stick_condition
    eq: "sticking == (1 if abs(w) < w_threshold and abs(tau_applied) <= tau_static else 0)"
  - name: karnopp_friction
    eq: >-
      tau_friction == (tau_applied if sticking > 0.5 else
      (tau_static * sign(tau_applied) if abs(w) < w_threshold else
      (tau_coulomb + (tau_static - tau_coulomb) * exp(-stribeck_decay * abs(w))) * sign(w)
      + viscous_friction * w))
  - name: equation_of_motion
    eq: "a == (tau_applied - tau_friction) / J - (w / stick_relaxation_time if abs(w) < w_threshold else 0)"
  - {name: acceleration, eq: "der(w) == a"}
