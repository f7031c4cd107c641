schema_version: 1
component: TableOrifice
doc: >
  Restriction whose flow area is read from a table of area against an angle
  signal, with the compressible orifice law of PUMP_MODEL.md section 2 (seed
  Eq. 3-4, details in hydraulic/PartialCompressibleOrifice):
  m_flow = sign(dp) C_d Omega rho(p_lo) c(p_hi, p_lo) phi(dp). The open area
  is Omega = interp(area_table, angle) + leakage_area: linear between the
  points of area_table, holding the first and last area outside them. With
  period > 0 the angle is first wrapped into [angle_0, angle_0 + period), where
  angle_0 is the first breakpoint, so a table of one revolution (period 360 deg)
  describes a port plate's kidney port as the cylinder turns past it (the
  opening areas of section 3 and 11.2 for a table measured or drawn from the
  plate); with period = 0 the table is not periodic. The areas in the table
  must be >= 0 (a negative area would reverse the flow). The slope of the area
  (for the Jacobian) is the slope of the table segment that holds the angle,
  0 outside the points. Needs fluids/MixtureOil (or another fluid with
  mean_specific_volume).
extends: hydraulic/PartialCompressibleOrifice
ports:
  angle: {domain: input, unit: rad, doc: 'angle [rad] at which the area is read from area_table (for a port plate, the cylinder angle)'}
parameters:
  period: {unit: rad, default: 0, min: 0, doc: 'period of area_table in angle (2 pi for one revolution of a port plate); 0 reads the table without wrapping'}
  leakage_area: {unit: m^2, default: 0, min: 0, doc: 'area that stays open where the table area is 0 (land leakage A_lk, section 11.6)'}
tables:
  area_table:
    unit: [rad, m^2]
    doc: >
      flow area Omega against angle, strictly increasing angles; the default is
      a kidney port open over half a revolution (ramps of 30 deg up to 20 mm^2)
    points:
      - [0 deg, 0 mm^2]
      - [30 deg, 20 mm^2]
      - [150 deg, 20 mm^2]
      - [180 deg, 0 mm^2]
      - [360 deg, 0 mm^2]
equations:
  - name: tabulated_area
    eq: >-
      open_area == (interp_periodic(area_table, angle, period) if period > 0
      else interp(area_table, angle)) + leakage_area
