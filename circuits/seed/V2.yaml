schema_version: 1
circuit: V2
doc: >
  Test-bench case V2 of PUMP_MODEL.md section 14 (ripple validation at the
  higher pressure, seed Fig. 8b): the bench of case V1 (V1.yaml, which this
  file extends) at 2000 r/min (f_r = 300 Hz) with p_LS = 160 bar, so the
  load-sensing controller regulates p_d = p_ref = p_LS + dp_m = 180 bar, and
  the load valve at Omega_2M = 13.3 mm^2 (58.6 % of 22.7 mm^2). Everything
  else is V1's (section 11 parameters, real variant, no active control),
  plus a flow meter at the pump outlet for the delivered flow of 13.2.
  Start values of section 10.5 at this operating point: the hose and the
  delivery cavity at p_ref, the swash plate at the expected angle 12.8 deg.
  Expected (section 13.2, V2): mean swash angle 12.73 deg (paper 12.8), mean
  p_d 180.0 bar, p_d 7.7 bar peak-to-peak, 2.84 / 0.81 / 0.61 bar at f_r,
  2 f_r, 3 f_r, swash vibration 0.26 deg, actuator pressure 28 bar mean,
  delivered flow 111.6 L/min with a fundamental of 8.0 L/min.
extends: V1.yaml
components:
  pump: {shaft_speed: 2000 rpm, delivery_start_pressure: 180 bar}   # n (section 14, V2); p_1M(0) = p_ref (10.5)
  delivery_hose: {p0: 180 bar}                                      # p_2M(0) = p_ref (10.5)
  load_valve_opening: {value: 13.3e-6}                              # Omega_2M = 13.3 mm^2, 58.6 % of 22.7 (section 14, V2) [m^2]
  swash: {alpha0: 12.8 deg}                                         # section 10.5: the expected angle (section 14, V2)
  load_sensing_set_point: {value: 1.6e7}                            # p_LS = 160 bar (section 14, V2) -> p_ref 180 bar
  # instrumentation only (no pressure drop, no storage): the delivered flow m_dot_1M / rho of
  # section 13.2, measured at the pump outlet; rho at the outlet pressure, 0.01 bar below p_1M
  delivery_flow_meter: {type: hydraulic/FlowSensor}
  delivered_flow: {type: control/SignalSink}                        # the meter's reading ends here
nodes:
  pump_outlet: [pump.outlet, delivery_flow_meter.a]
  delivered_flow_signal: [delivery_flow_meter.Q, delivered_flow.input]
  delivery: [delivery_flow_meter.b, delivery_hose.port, load_valve.a, servo_valve.P, delivery_pressure_sensor.port]   # V1's, with the meter between
