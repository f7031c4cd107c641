schema_version: 1
component: Fixed
doc: >
  A fixed rotational point (the housing or machine frame): it holds its flange
  at the angle phi0 whatever torque the rest of the circuit applies
  (Modelica.Mechanics.Rotational.Components.Fixed). The reaction torque
  flange.tau is whatever the node balance needs. Equation: flange.phi = phi0.
  It is the housing against which the swash plate of PUMP_MODEL.md
  section 6 turns (pivot, end stops, bearing friction).
ports:
  flange: {domain: rotational, doc: "the fixed flange (angle phi0)"}
parameters:
  phi0: {unit: rad, default: 0, doc: "angle at which the flange is held"}
equations:
  - {name: fixed_angle, eq: "flange.phi == phi0"}
