schema_version: 1
component: TangentLever
doc: >
  Ideal massless lever converting the rotation of a swash plate into the
  stroke of a rod that moves parallel to the shaft and touches the plate at a
  fixed lateral lever arm r from the pivot (PUMP_MODEL.md section 6,
  A14): stroke x = r (tan alpha_max - tan alpha), zero at alpha = alpha_max
  and growing as the plate destrokes, with alpha = flange_rotational.phi and
  flange_translational.s = s0 + x. Forces follow from virtual work
  (no power is stored or lost): flange_rotational.tau dalpha +
  flange_translational.f dx = 0, so the torque passed on to the body on the
  rotational flange is the force coming from the rod times dx/dalpha =
  -r / cos(alpha)^2 = -r (1 + tan(alpha)^2). That is the lever r_act / cos^2(alpha) of the spring
  and actuator torques T_s = (F_s0 + k_s x_act) r_act / cos^2(alpha) and
  T_act = (p_act - p_case) A_act r_act / cos^2(alpha) of section 6. Valid for
  |alpha| < 90 deg. The kinematics is one equation between the two flanges
  (no intermediate variable), so that when the rod side reads der(s) (a
  VariableVolume actuator chamber, a damper) hydronet's index reduction
  differentiates it into dx/dt = -r dalpha/dt / cos^2(alpha), the x_act rate
  of section 6. A rigid link to a second body with its own inertia (a Mass on
  the rod) is not reduced by the core: reflect the rod mass into J instead, as
  section 11.5 does. For the plain crank form x = L sin(alpha) use SineLever.
ports:
  flange_rotational: {domain: rotational, doc: "the swash plate (angle alpha)"}
  flange_translational: {domain: translational, doc: "the rod (position s0 + x)"}
parameters:
  r: {unit: m, min: 0, doc: "lateral lever arm from the pivot to the rod contact (r_act, 70 mm in PUMP_MODEL.md section 11.5)"}
  alpha_max: {unit: rad, min: 0, max: 1.5, doc: "angle at which the stroke is zero (maximum swash angle)"}
  s0: {unit: m, default: 0, doc: "rod position at zero stroke (alpha = alpha_max)"}
equations:
  - {name: lever_kinematics, eq: "flange_translational.s == s0 + r * (tan(alpha_max) - tan(flange_rotational.phi))"}
  - name: virtual_work
    doc: "-dx/dalpha = r / cos(alpha)^2, written as r (1 + tan(alpha)^2)"
    eq: "flange_rotational.tau == flange_translational.f * r * (1 + tan(flange_rotational.phi)**2)"
