schema_version: 1
circuit: S2
doc: >
  Test-bench case S2 of PUMP_MODEL.md section 14 (load step test at low
  pressure, seed Fig. 9b): the bench of case V1 (V1.yaml, which this file
  extends) at 2000 r/min with p_LS = 30 bar, so the load-sensing controller
  regulates p_d = p_ref = p_LS + dp_m = 50 bar, and a load-valve opening that
  steps between 28 % and 47 % of Omega_2M,100% = 22.7 mm^2 (6.36 and
  10.67 mm^2): up (28 -> 47 %, the pump upstrokes) at t0 = 0.15 s and back
  down (47 -> 28 %, the pump destrokes) at t0 + 0.25 s = 0.4 s, a
  control/TimeTable as in case S1 (S1.yaml). t0 = 0.15 s is the LS settling
  time of section 10.5, from start values at the first operating point
  (section 10.5: p_1M = p_2M = p_ref = 50 bar, the swash plate at 3.36 deg).
  Expected (section 13.3, S2): swash angle 3.36 -> 5.43 deg up, 5.44 -> 3.33
  deg down; 10-90 % times 7.6 -> 39 ms up, 6.2 -> 20 ms down; the upstroke
  slower than the destroke; p_d back at p_ref after each step (PI).
extends: V1.yaml
components:
  pump: {shaft_speed: 2000 rpm, delivery_start_pressure: 50 bar}   # n (section 14, S2); p_1M(0) = p_ref (10.5)
  delivery_hose: {p0: 50 bar}                                      # p_2M(0) = p_ref (10.5)
  load_valve_opening:   # Omega_2M(t) [m^2]: 28 % <-> 47 % of 22.7 mm^2 (section 14, S2), steps at t0 = 0.15 s, t0 + 0.25 s
    type: control/TimeTable
    profile:
      - [0 s, 6.36e-6]          # 28 %: 6.36 mm^2
      - [0.15 s, 6.36e-6]
      - [0.15001 s, 10.67e-6]   # up: 47 %, 10.67 mm^2
      - [0.4 s, 10.67e-6]
      - [0.40001 s, 6.36e-6]    # down: 28 %
  swash: {alpha0: 3.36 deg}     # section 10.5: start at the expected angle of the first operating point (13.3, S2 up start)
  load_sensing_set_point: {value: 3.0e6}   # p_LS = 30 bar (section 14, S2) -> p_ref 50 bar
simulation: {t_end: 0.6 s}      # t0 + 0.25 s + 0.2 s for the destroke and the PI to settle (13.3: 90 % within 20 ms)
