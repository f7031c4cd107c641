schema_version: 1
circuit: hydraulic_load_valve
doc: >
  A constant-flow pump (90 L/min) feeds a 0.4 L delivery hose that drains to
  the tank through the load valve, a variable orifice whose area is ramped
  from its 100 % opening (22.7 mm^2) down to 48 % (10.9 mm^2) between 0.05 s
  and 0.15 s: the load valve Omega_2M of ../shared/PUMP_MODEL.md section 11.4
  with the orifice law of section 2. The delivery pressure rises as the valve
  closes and settles where the valve passes the pump flow, about 174 bar at
  48 %. A pressure sensor reads it.
fluid: {type: fluids/MixtureOil}
components:
  pump:       {type: hydraulic/FlowSource, Q: 90 L/min}
  hose:       {type: hydraulic/Volume, V: 0.4 L, p0: 30 bar}
  load_valve: {type: hydraulic/VariableOrifice, C_d: 0.7, leakage_area: 0 m^2}
  opening:    {type: control/Ramp, offset: 22.7e-6, height: -11.8e-6, start_time: 0.05 s, duration: 0.1 s}
  tank:       {type: hydraulic/Tank, p: 1 bar}
  gauge:      {type: hydraulic/PressureSensor}
  delivery_pressure: {type: control/SignalSink}
nodes:
  delivery: [pump.port, hose.port, load_valve.a, gauge.port]
  drain:    [load_valve.b, tank.port]
  valve_area: [opening.output, load_valve.area]
  pressure_signal: [gauge.p, delivery_pressure.input]
simulation: {t_end: 0.3 s, method: BDF, rtol: 1e-8, atol: 1e-8}
