schema_version: 1
component: Fixed
doc: >
  A fixed point (a wall or the machine frame) for translational parts: it holds
  its flange at the position s0 whatever force the rest of the circuit applies
  to it (Modelica.Mechanics.Translational.Components.Fixed). The reaction force
  flange.f is whatever the node balance needs. Equation: flange.s = s0. Used
  as the ground of the swash-plate and servo-valve spool models
  (PUMP_MODEL.md sections 6 and 9).
ports:
  flange: {domain: translational, doc: the fixed flange (position s0)}
parameters:
  s0: {unit: m, default: 0, doc: position at which the flange is held}
equations:
  - {name: fixed_position, eq: "flange.s == s0"}
