schema_version: 1
component: Free
doc: >
  Leaves a rotational flange free on purpose: no torque acts on it
  (flange.tau = 0), its angle is whatever the body it closes does. hydronet
  refuses unconnected ports, so a free end of an inertia, a spring or a lever
  is closed with this part (the rotational counterpart of hydraulic/Plug).
ports:
  flange: {domain: rotational, doc: "the free flange (no torque acts on it)"}
equations:
  - {name: no_torque, eq: "flange.tau == 0"}
