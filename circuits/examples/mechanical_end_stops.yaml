schema_version: 1
circuit: mechanical_end_stops
doc: >
  Two bodies pushed into elastic end stops by constant loads. A 1 kg slider
  with free travel [-10 mm, +10 mm] (stop stiffness 1e6 N/m, damping 200 N s/m,
  damping ratio 0.1) is pushed by 500 N; it settles 500 N / 1e6 N/m = 0.5 mm
  beyond the upper stop, at 10.5 mm. A swash plate (J = 0.008 kg m^2, free
  between 0 and alpha_max = 17.92 deg, stops k_st = 2e5 N m/rad, c_st = 100
  N m s/rad as in ../shared/PUMP_MODEL.md sections 6 and 11.5) is turned by
  100 N m; it settles 100 / 2e5 = 5e-4 rad beyond alpha_max.
components:
  frame:        {type: mechanical/translational/Fixed, s0: 0 m}
  slider_stops: {type: mechanical/translational/EndStop, s_min: -10 mm, s_max: 10 mm, k: 1e6 N/m, d: 200 N*s/m}
  slider:       {type: mechanical/translational/Mass, m: 1 kg, s0: 0 m, v0: 0 m/s}
  push:         {type: mechanical/translational/ConstantForce, f: 500 N}
  housing:      {type: mechanical/rotational/Fixed, phi0: 0 rad}
  plate_stops:  {type: mechanical/rotational/EndStop, phi_min: 0 rad, phi_max: 17.92 deg, k: 2e5 N*m/rad, d: 100 N*m*s/rad}
  plate:        {type: mechanical/rotational/Inertia, J: 0.008 kg*m^2, phi0: 0.1 rad}
  turn:         {type: mechanical/rotational/ConstantTorque, tau: 100 N*m}
nodes:
  frame_side:   [frame.flange, slider_stops.flange_a]
  slider_side:  [slider_stops.flange_b, slider.flange_a]
  load_side:    [slider.flange_b, push.flange]
  housing_side: [housing.flange, plate_stops.flange_a]
  plate_side:   [plate_stops.flange_b, plate.flange_a]
  torque_side:  [plate.flange_b, turn.flange]
simulation: {t_end: 0.3 s, method: BDF, rtol: 1e-9, atol: 1e-12, max_step: 1 ms}
