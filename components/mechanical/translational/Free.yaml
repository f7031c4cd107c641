schema_version: 1
component: Free
doc: >
  Leaves a translational flange free on purpose: no force acts on it
  (flange.f = 0), its position is whatever the body it closes does. hydronet
  refuses unconnected ports, so a free end of a mass, a spring or a lever is
  closed with this part (the translational counterpart of hydraulic/Plug).
ports:
  flange: {domain: translational, doc: "the free flange (no force acts on it)"}
equations:
  - {name: no_force, eq: "flange.f == 0"}
