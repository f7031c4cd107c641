schema_version: 1
component: Evil
doc: A part whose equation tries to call a lambda.
ports: {port: hydraulic}
equations:
  - {name: sneaky, eq: "port.p == (lambda: 1)()"}
