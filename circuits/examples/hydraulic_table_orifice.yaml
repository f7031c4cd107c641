schema_version: 1
circuit: hydraulic_table_orifice
doc: >
  A port-plate kidney as a table orifice: a 0.1 L chamber is fed from a
  200 bar supply through a fixed 20 mm^2 orifice and drained to the tank
  through the kidney, whose area is read from a periodic table of area
  against the cylinder angle (one revolution, period 360 deg). The shaft
  turns at 3000 rpm (its angle is a state of the speed drive, read by an angle
  sensor), so in each revolution of 20 ms the kidney
  opens over 30 deg to 20 mm^2, stays open to 150 deg, closes by 180 deg, and
  is shut for the second half. Open, the two equal orifices divide the
  pressure drop: the chamber sits near (200 + 1)/2 bar; shut, it returns to
  the supply pressure. Gas-free oil (fluids/MixtureOil with gas_mass_fraction
  0) so that the orifice law can be checked by hand (tests/lang/test_tables.py).
fluid: {type: fluids/MixtureOil, gas_mass_fraction: 0}
components:
  supply: {type: hydraulic/PressureSource, p: 200 bar}
  inlet: {type: hydraulic/CompressibleOrifice, area: 20 mm^2}
  chamber: {type: hydraulic/Volume, V: 0.1 L, p0: 200 bar}
  kidney:
    type: hydraulic/TableOrifice
    period: 360 deg
    area_table:
      - [0 deg, 0 mm^2]
      - [30 deg, 20 mm^2]
      - [150 deg, 20 mm^2]
      - [180 deg, 0 mm^2]
      - [360 deg, 0 mm^2]
  shaft_speed: {type: control/Constant, value: 314.1592653589793}
  shaft: {type: mechanical/rotational/PrescribedSpeed, phi0: 0 deg}
  cylinder_angle: {type: mechanical/rotational/AngleSensor}
  tank: {type: hydraulic/Tank, p: 1 bar}
nodes:
  supply_port: [supply.port, inlet.a]
  chamber_port: [inlet.b, chamber.port, kidney.a]
  drain: [kidney.b, tank.port]
  speed_signal: [shaft_speed.output, shaft.speed]
  shaft_flange: [shaft.flange, cylinder_angle.flange]
  angle_signal: [cylinder_angle.angle, kidney.angle]
# max_step: while the kidney is shut der(chamber.p) is exactly 0, and without a
# step limit the solver's step grows past the next opening and skips it.
simulation: {t_end: 0.04 s, method: BDF, rtol: 1e-8, atol: 1e-8, max_step: 0.1 ms, output_interval: 0.1 ms}
