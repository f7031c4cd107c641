schema_version: 1
component: AxialPistonPump
doc: >
  Swash-plate axial piston pump with `pistons` cylinders and a plain
  filling-and-emptying delivery cavity: pumps/PartialAxialPistonPump
  (sections 0, 3, 5, 10.4 and 11.3 of PUMP_MODEL.md: suction port, V_1A, the
  cylinder array, leakage, swash-plate torques) with V_1M a
  hydraulic/Volume that drains to the outlet through the orifice Omega_1M
  (hydraulic/CompressibleOrifice, 1000 mm^2, a loss of about 0.01 bar at
  90 L/min). This variant has no delivery-side fluid inertia: the
  cylinders' column flanges (the section 4 jet and port-pressure forces) are
  grounded on a mechanical/translational/Fixed, so those forces do nothing,
  and the 5.7 kHz V_1M-inertance-V_2M resonance is absent; the volumes and
  areas of section 11.4 are kept. pumps/AxialPistonPumpWithInertia is the
  same pump with the momentum state c_1M of section 4. V_1M starts at
  delivery_start_pressure (section 10.5).
extends: pumps/PartialAxialPistonPump
components:
  delivery_cavity: {type: hydraulic/Volume, V: V_1M, p0: delivery_start_pressure}
  delivery_passage: {type: hydraulic/CompressibleOrifice, area: Omega_1M, C_d: C_d, dp_transition: dp_transition}
  column_ground: {type: mechanical/translational/Fixed}
nodes:
  delivery_gallery: ["cylinder[*].delivery", delivery_cavity.port, delivery_passage.a]
  delivery_line: [delivery_passage.b, outlet]
  jet: ["cylinder[*].column", column_ground.flange]
