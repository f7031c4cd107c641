schema_version: 1
circuit: S1
doc: >
  Test-bench case S1 of PUMP_MODEL.md section 14 (load step test, seed
  Fig. 9a): the bench of case V1 (V1.yaml, which this file extends) at
  1500 r/min with p_LS = 130 bar (p_ref = 150 bar), whose load-valve opening
  steps between 23 % and 48 % of Omega_2M,100% = 22.7 mm^2 (5.22 and
  10.9 mm^2): up (23 -> 48 %, the pump upstrokes) at t0 = 0.15 s and back
  down (48 -> 23 %, the pump destrokes) at t0 + 0.25 s = 0.4 s. The opening is a
  control/TimeTable (a jump over 10 us, half the solver's max_step; the
  orifice step is "instantaneous" in section 13.3). t0 = 0.15 s gives the
  load-sensing loop the settling time of section 10.5 (0.15-0.2 s), from
  start values at the first operating point (the swash plate at 6.38 deg;
  p_d at p_ref as in V1): a 0.05 s trial run showed a residual LS swing of
  +-2.5 bar with a period of about 40 ms. Expected (section 13.3, S1): swash angle
  6.38 -> 12.77 deg up, 12.74 -> 6.39 deg down; 10-90 % times 8.6 -> 41 ms
  up, 4.9 -> 15 ms down; the upstroke slower than the destroke; p_d back at
  p_ref after each step (PI).
extends: V1.yaml
components:
  load_valve_opening:   # Omega_2M(t) [m^2]: 23 % <-> 48 % of 22.7 mm^2 (section 14, S1), steps at t0 = 0.15 s, t0 + 0.25 s
    type: control/TimeTable
    profile:
      - [0 s, 5.22e-6]          # 23 %: 5.22 mm^2
      - [0.15 s, 5.22e-6]
      - [0.15001 s, 10.9e-6]    # up: 48 %, 10.9 mm^2
      - [0.4 s, 10.9e-6]
      - [0.40001 s, 5.22e-6]    # down: 23 %
  swash: {alpha0: 6.38 deg}     # section 10.5: start at the expected angle of the first operating point (13.3, S1 up start)
simulation: {t_end: 0.6 s}      # t0 + 0.25 s + 0.2 s for the destroke and the PI to settle (13.3: 90 % within 15 ms)
