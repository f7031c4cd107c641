schema_version: 1
component: SineLever
doc: >
  Ideal massless crank lever of length L converting rotation into
  translation: a rod guided perpendicular to the zero-angle arm moves by
  x = L sin(phi), with phi = flange_rotational.phi and
  flange_translational.s = s0 + x. Forces follow from virtual work (no
  power stored or lost): flange_rotational.tau dphi + flange_translational.f
  dx = 0, so flange_rotational.tau = -flange_translational.f L cos(phi): the
  torque passed on to the body on the rotational flange is the force coming
  from the rod times dx/dphi = L cos(phi). The kinematics is one equation
  between the two flanges (no intermediate variable), so hydronet can
  differentiate it when both sides carry states (see TangentLever). It is the
  plain variant of the
  actuator lever of PUMP_MODEL.md section 6 (TangentLever is the
  form the spec uses).
ports:
  flange_rotational: {domain: rotational, doc: "the turning arm (angle phi)"}
  flange_translational: {domain: translational, doc: "the rod (position s0 + x)"}
parameters:
  L: {unit: m, min: 0, doc: "arm length from the pivot to the rod joint"}
  s0: {unit: m, default: 0, doc: "rod position at phi = 0"}
equations:
  - {name: lever_kinematics, eq: "flange_translational.s == s0 + L * sin(flange_rotational.phi)"}
  - {name: virtual_work, eq: "flange_rotational.tau == -flange_translational.f * L * cos(flange_rotational.phi)"}
