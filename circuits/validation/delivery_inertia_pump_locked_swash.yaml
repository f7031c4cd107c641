schema_version: 1
circuit: delivery_inertia_pump_locked_swash
doc: >
  circuits/validation/pump_locked_swash.yaml with the delivery-side fluid
  inertia of PUMP_MODEL.md section 4: the MVP60-84 pump as
  pumps/AxialPistonPumpWithInertia (V_1M with the momentum state c_1M and
  the cylinders' jet and port-pressure forces on the column, section 11
  parameter set, 9 pistons, 1500 r/min), swash plate locked at 12.7 deg,
  delivering into the hose V_2M = 400 cm^3 that drains to the tank through
  the fixed load-valve area Omega_2M = 10.9 mm^2 (section 11.4). Section 13.5
  step 4 expects 9.2 bar peak-to-peak and 1.71 bar at f_r = 225 Hz (+-40 %)
  at about 150 bar. The V_1M-inertance-V_2M resonance (about 5.7 kHz) is
  resolved by max_step = 2e-5 s only coarsely (9 steps per period); BDF damps
  what it cannot resolve, which does not touch the 225 Hz ripple.
fluid: {type: fluids/MixtureOil}
components:
  pump: {type: pumps/AxialPistonPumpWithInertia, shaft_speed: 1500 rpm, pistons: 9}
  swash_lock: {type: mechanical/rotational/Fixed, phi0: 12.7 deg}
  supply_tank: {type: hydraulic/Tank, p: 1 bar}
  case_drain: {type: hydraulic/Tank, p: 1 bar}
  delivery_hose: {type: hydraulic/Volume, V: 400 cm^3, p0: 150 bar}
  load_valve: {type: hydraulic/CompressibleOrifice, area: 10.9 mm^2}
  return_tank: {type: hydraulic/Tank, p: 1 bar}
nodes:
  suction: [supply_tank.port, pump.inlet]
  case: [case_drain.port, pump.case]
  plate: [swash_lock.flange, pump.swash]
  delivery: [pump.outlet, delivery_hose.port, load_valve.a]
  drain: [load_valve.b, return_tank.port]
simulation: {t_end: 0.1 s, method: BDF, rtol: 1e-5, atol: 1e-4, max_step: 2e-5 s, output_interval: 1e-5 s}
