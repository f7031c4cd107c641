schema_version: 1
component: SpoolIdeal
doc: >
  Ideal servo-valve spool of PUMP_MODEL.md sections 9 and 10.3
  (infinite bandwidth): the position follows the normalised command
  algebraically, position = clip(x_max u, -x_max, x_max), with no state.
  Use it for the ideal-dynamic case, or valves/Spool with ideal = 1 when the
  same circuit must switch between the real and the ideal valve.
ports:
  command: {domain: input, unit: 1, doc: 'normalised command u in [-1, 1]'}
  position: {domain: output, unit: m, doc: 'spool position, x_max u clipped to the stops'}
parameters:
  max_stroke: {unit: m, default: 1.3 mm, min: 1e-12, doc: 'stroke x_max at full command (section 11.6: 1.3 mm)'}
equations:
  - {name: ideal_spool, eq: "position == clip(max_stroke * command, -max_stroke, max_stroke)"}
