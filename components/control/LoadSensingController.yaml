schema_version: 1
component: LoadSensingController
doc: >
  The load-sensing ("dedicated") pump controller of PUMP_MODEL.md
  section 10.1. It compares the delivery pressure p_d with the load-sensing
  pressure plus the margin: e_LS = p_d - (p_LS + dp_m). Its normalised valve
  command is u_LS = K_P e_LS + clip_[-L, L](K_I I_LS) with dI_LS/dt = e_LS
  (L = 1 in the spec). Anti-windup: I_LS is frozen while the clipped integral
  term is at +L and e_LS > 0, or at -L and e_LS < 0; it integrates again as
  soon as the error changes sign, so the integral term leaves the clip at
  once. A positive command destrokes the pump (section 9), so a delivery
  pressure above the reference lowers the flow. The total valve command
  u = sat_[-1,1](u_LS + u_AC) is built outside with control/Sum and
  control/Saturation. p_LS is normally an exogenous set-point
  (control/Constant with the value in Pa); p_d comes from a pressure sensor.
  Defaults from section 11.6.
ports:
  delivery_pressure: {domain: input, unit: Pa, doc: 'measured delivery pressure p_d'}
  load_sensing_pressure: {domain: input, unit: Pa, doc: 'load-sensing pressure p_LS (the set-point; p_ref = p_LS + dp_m)'}
  command: {domain: output, unit: 1, doc: 'normalised valve command u_LS (> 0 destrokes)'}
parameters:
  pressure_margin: {unit: Pa, default: 20 bar, doc: 'load-sensing margin dp_m (section 11.6: 20 bar)'}
  proportional_gain: {unit: 1/Pa, default: 7.5e-9, doc: 'proportional gain K_P (section 11.6: 7.5e-4 per bar)'}
  integral_gain: {unit: 1/(Pa*s), default: 1.5e-7, min: 0, doc: 'integral gain K_I (section 11.6: 0.015 per bar s)'}
  integral_term_limit: {unit: 1, default: 1, min: 0, doc: 'clip L of the integral term K_I I_LS (section 10.1: 1)'}
  initial_integral: {unit: Pa*s, default: 0, doc: 'I_LS at the start of the simulation (section 10.5: 0)'}
variables:
  error: {unit: Pa, nominal: 1e5, doc: 'pressure error e_LS = p_d - (p_LS + dp_m)'}
  integral: {unit: Pa*s, start: initial_integral, nominal: 1e5, doc: 'integrated error I_LS (its absolute tolerance is 1e5 atol, bar s as section 10.5 asks)'}
  integral_term: {unit: 1, doc: 'clipped integral term clip(K_I I_LS, -L, L)'}
equations:
  - {name: load_sensing_error, eq: "error == delivery_pressure - (load_sensing_pressure + pressure_margin)"}
  - {name: clipped_integral_term, eq: "integral_term == clip(integral_gain * integral, -integral_term_limit, integral_term_limit)"}
  - name: anti_windup
    eq: >-
      der(integral) == (0 if (integral_gain * integral >= integral_term_limit and error > 0)
      or (integral_gain * integral <= -integral_term_limit and error < 0) else error)
  - {name: load_sensing_command, eq: "command == proportional_gain * error + integral_term"}
