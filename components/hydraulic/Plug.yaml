schema_version: 1
component: Plug
doc: Closes a hydraulic port on purpose (no flow). Use it where a port is deliberately left unconnected.
extends: hydraulic/PartialOnePort
equations:
  - {name: no_flow, eq: "port.m_flow == 0"}
