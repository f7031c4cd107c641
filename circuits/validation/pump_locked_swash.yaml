schema_version: 1
circuit: pump_locked_swash
doc: >
  The MVP60-84 pump of PUMP_MODEL.md (components/pumps/AxialPistonPump with
  the section 11 parameter set, 9 pistons, 1500 r/min) with its swash plate
  locked at 12.7 deg (a rotational/Fixed), delivering into the hose V_2M =
  400 cm^3 that drains to the tank through the fixed load-valve area
  Omega_2M = 48 % of 22.7 mm^2 = 10.9 mm^2 (section 11.4); no load-sensing
  control. This is step 4 of the verification ladder, section 13.5: the
  expected delivery-pressure ripple is 9.2 bar peak-to-peak and 1.71 bar at
  the fundamental f_r = 225 Hz (+-40 %), with a mean delivered flow of
  84-85 L/min at about 150 bar. Fluid: fluids/MixtureOil with y = 1e-5
  (section 11.1). The pump starts at p_ref = 150 bar in the delivery
  volumes; the hose settles in a few time constants V_2M / (B_eff dQ/dp),
  about 20 ms, and the ripple is read over the last 2 revolutions.
fluid: {type: fluids/MixtureOil}
components:
  pump: {type: pumps/AxialPistonPump, shaft_speed: 1500 rpm, pistons: 9}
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
