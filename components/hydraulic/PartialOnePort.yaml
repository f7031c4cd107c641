schema_version: 1
component: PartialOnePort
partial: true
doc: One hydraulic port. Extended by sources, volumes and plugs.
ports:
  port: {domain: hydraulic, doc: the hydraulic connection}
