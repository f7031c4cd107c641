schema_version: 1
report: Seed test bench (Casappa MVP60-84, PUMP_MODEL.md section 13)
doc: >
  The reproduction of the seed paper's study. Expected values and tolerances
  are PUMP_MODEL.md section 13.2 (the prototype of that spec, paper values
  where the paper has them). Cases V2 (section 13.2) and the step tests S1
  and S2 (section 13.3: start and end angles, 10 % and 90 % times, p_d
  excursions, the upstroke/destroke asymmetry, p_d back at p_ref), and the
  active-control study A1 of section 13.4 (criteria AC-0 ... AC-5, the
  prototype's tables shown beside them): four scan cases, each a parameter
  grid over one compiled circuit (hydronet.sweep, both cores) with an
  uncontrolled reference run at the same operating point. The quick variants
  (CI) only show that every case compiles and runs: the step checks read
  times after their end and are left out, with a note, and the A1 scans
  (96 + 96 + 48 + 144 runs of up to 1 s simulated) are not run, with a note.
  Rows with an expected value and no tolerance are reported, not judged.
window: {revolutions: 2, shaft_speed: 1500 rpm, pistons: 9}
cases:
  V1:
    circuit: V1.yaml
    doc: ripple validation, seed Fig. 8a (1500 r/min, 150 bar, Omega_2M 10.9 mm^2)
    simulate: {t_end: 0.3 s}
    quick: {t_end: 0.045 s, revolutions: 1}
    checks:
      - {quantity: mean swash angle, value: mean(swash_plate.phi), unit: deg, paper: 12.7, expected: 12.68, tolerance: 0.15}
      - {quantity: mean delivery pressure p_d, value: mean(delivery.p), unit: bar, expected: 150.0, tolerance: 0.5}
      - {quantity: p_d peak-to-peak, value: ptp(delivery.p), unit: bar, expected: 6.2, tolerance: 40%}
      - {quantity: p_d at f_r (225 Hz), value: "order(delivery.p, 9)", unit: bar, expected: 2.24, tolerance: 40%}
      - {quantity: p_d at 2 f_r, value: "order(delivery.p, 18)", unit: bar, expected: 1.02, tolerance: 40%}
      - {quantity: p_d at 3 f_r, value: "order(delivery.p, 27)", unit: bar, expected: 0.36, tolerance: 40%}
      # 13.2: "same order; < 0.3 deg" -> 0.095 +- 0.2 deg
      - {quantity: swash vibration peak-to-peak, value: ptp(swash_plate.phi), unit: deg, expected: 0.095, tolerance: 0.2}
      - {quantity: mean actuator pressure, value: mean(actuator_line.p), unit: bar, expected: 21.5, tolerance: 30%}
  V2:
    circuit: V2.yaml
    doc: ripple validation at the higher pressure, seed Fig. 8b (2000 r/min, 180 bar, Omega_2M 13.3 mm^2)
    window: {shaft_speed: 2000 rpm}     # f_r = 300 Hz; the last 2 revolutions are 0.06 s
    simulate: {t_end: 0.3 s}
    quick: {t_end: 0.035 s, revolutions: 1}
    checks:   # section 13.2, column V2
      - {quantity: mean swash angle, value: mean(swash_plate.phi), unit: deg, paper: 12.8, expected: 12.73, tolerance: 0.15}
      - {quantity: mean delivery pressure p_d, value: mean(delivery.p), unit: bar, expected: 180.0, tolerance: 0.5}
      - {quantity: delivered flow, value: mean(delivery_flow_meter.Q), unit: L/min, expected: 111.6, tolerance: 3%}
      - {quantity: p_d peak-to-peak, value: ptp(delivery.p), unit: bar, expected: 7.7, tolerance: 40%}
      - {quantity: p_d at f_r (300 Hz), value: "order(delivery.p, 9)", unit: bar, expected: 2.84, tolerance: 40%}
      - {quantity: p_d at 2 f_r, value: "order(delivery.p, 18)", unit: bar, expected: 0.81, tolerance: 40%}
      - {quantity: p_d at 3 f_r, value: "order(delivery.p, 27)", unit: bar, expected: 0.61, tolerance: 40%}
      # 13.2 must: "fundamental at f_r dominant" (2 f_r is the next largest expected harmonic)
      - {quantity: p_d at f_r over p_d at 2 f_r (fundamental dominant), value: "order(delivery.p, 9) / order(delivery.p, 18)", tolerance: [1, null]}
      - {quantity: fundamental of delivered flow, value: "order(delivery_flow_meter.Q, 9)", unit: L/min, expected: 8.0, tolerance: 40%}
      # 13.2: "same order; < 0.3 deg": from half a decade below 0.26 deg (0.082) to 0.3 deg
      - {quantity: swash vibration peak-to-peak, value: ptp(swash_plate.phi), unit: deg, expected: 0.26, tolerance: [0.082, 0.3]}
      - {quantity: mean actuator pressure, value: mean(actuator_line.p), unit: bar, expected: 28, tolerance: 30%}
  S1:
    circuit: S1.yaml
    doc: load step test, seed Fig. 9a (1500 r/min, 150 bar; opening 23 % -> 48 % at 0.15 s, back at 0.4 s)
    simulate: {t_end: 0.6 s}
    quick: {t_end: 0.045 s, revolutions: 1}
    # section 13.3, columns S1 up and S1 down. The steps are at t0 = 0.15 s and t0 + 0.25 s
    # (S1.yaml); "10-90% time of alpha: 8.6 -> 41 ms" is read as the times after the step
    # at which alpha has covered 10 % and 90 % of its change (time_10, time_90).
    checks:
      - {quantity: "up (23 -> 48 %): swash angle at start", value: "value_before(swash_plate.phi, 0.15 s)", unit: deg, expected: 6.38, tolerance: 0.3}
      - {quantity: "up: swash angle at end", value: "value_after(swash_plate.phi, 0.15 s, 0.25 s)", unit: deg, expected: 12.77, tolerance: 0.3}
      - {quantity: "up: 10 % time of alpha", value: "time_10(swash_plate.phi, 0.15 s, 0.25 s)", unit: ms, expected: 8.6, tolerance: 50%}
      - {quantity: "up: 90 % time of alpha", value: "time_90(swash_plate.phi, 0.15 s, 0.25 s)", unit: ms, expected: 41, tolerance: 50%}
      - {quantity: "up: p_d excursion, min", value: "excursion_min(delivery.p, 0.15 s, 0.25 s)", unit: bar, expected: 45, tolerance: order of magnitude}
      - {quantity: "up: p_d excursion, max", value: "excursion_max(delivery.p, 0.15 s, 0.25 s)", unit: bar, expected: 205, tolerance: order of magnitude}
      - {quantity: "down (48 -> 23 %): swash angle at start", value: "value_before(swash_plate.phi, 0.4 s)", unit: deg, expected: 12.74, tolerance: 0.3}
      - {quantity: "down: swash angle at end", value: "value_after(swash_plate.phi, 0.4 s, 0.2 s)", unit: deg, expected: 6.39, tolerance: 0.3}
      - {quantity: "down: 10 % time of alpha", value: "time_10(swash_plate.phi, 0.4 s, 0.2 s)", unit: ms, expected: 4.9, tolerance: 50%}
      - {quantity: "down: 90 % time of alpha", value: "time_90(swash_plate.phi, 0.4 s, 0.2 s)", unit: ms, expected: 15, tolerance: 50%}
      - {quantity: "down: p_d excursion, min", value: "excursion_min(delivery.p, 0.4 s, 0.2 s)", unit: bar, expected: 104, tolerance: order of magnitude}
      - {quantity: "down: p_d excursion, max", value: "excursion_max(delivery.p, 0.4 s, 0.2 s)", unit: bar, expected: 247, tolerance: order of magnitude}
      # 13.3 must: "the upstroke is slower than the destroke, by about a factor of 2-3"
      # (the prototype's own 10-90 % times give (41 - 8.6) / (15 - 4.9) = 3.2)
      - {quantity: "upstroke / destroke 10-90 % time (must > 1; about 2-3)", value: "rise_time(swash_plate.phi, 0.15 s, 0.25 s) / rise_time(swash_plate.phi, 0.4 s, 0.2 s)", tolerance: [1, null]}
      # 13.3 must: "steady pressure returns to p_ref with no steady error (PI)", judged at the
      # end of the run with the +-0.5 bar of the LS-regulated mean p_d of 13.2. Before the
      # down step p_d is not steady yet: after the upstroke it overshoots to about 205 bar
      # and the PI brings it back over a few 0.1 s (per revolution 180 -> 162 -> 154 ->
      # 151.5 bar from 0.24 to 0.4 s in this model), so that row is shown, not judged; the
      # end angle 12.77 deg of 13.3 (V1 steady: 12.68 deg) is taken in the same state.
      - {quantity: "p_d before the down step (not yet steady, not judged)", value: "value_before(delivery.p, 0.4 s)", unit: bar, expected: 150.0}
      - {quantity: "p_d at the end (back at p_ref)", value: mean(delivery.p), unit: bar, expected: 150.0, tolerance: 0.5}
  S2:
    circuit: S2.yaml
    doc: load step test at low pressure, seed Fig. 9b (2000 r/min, 50 bar; opening 28 % -> 47 % at 0.15 s, back at 0.4 s)
    window: {shaft_speed: 2000 rpm}
    simulate: {t_end: 0.6 s}
    quick: {t_end: 0.035 s, revolutions: 1}
    checks:   # section 13.3, columns S2 up and S2 down; read as S1's
      - {quantity: "up (28 -> 47 %): swash angle at start", value: "value_before(swash_plate.phi, 0.15 s)", unit: deg, expected: 3.36, tolerance: 0.3}
      - {quantity: "up: swash angle at end", value: "value_after(swash_plate.phi, 0.15 s, 0.25 s)", unit: deg, expected: 5.43, tolerance: 0.3}
      - {quantity: "up: 10 % time of alpha", value: "time_10(swash_plate.phi, 0.15 s, 0.25 s)", unit: ms, expected: 7.6, tolerance: 50%}
      - {quantity: "up: 90 % time of alpha", value: "time_90(swash_plate.phi, 0.15 s, 0.25 s)", unit: ms, expected: 39, tolerance: 50%}
      - {quantity: "up: p_d excursion, min", value: "excursion_min(delivery.p, 0.15 s, 0.25 s)", unit: bar, expected: 20, tolerance: order of magnitude}
      - {quantity: "up: p_d excursion, max", value: "excursion_max(delivery.p, 0.15 s, 0.25 s)", unit: bar, expected: 64, tolerance: order of magnitude}
      - {quantity: "down (47 -> 28 %): swash angle at start", value: "value_before(swash_plate.phi, 0.4 s)", unit: deg, expected: 5.44, tolerance: 0.3}
      - {quantity: "down: swash angle at end", value: "value_after(swash_plate.phi, 0.4 s, 0.2 s)", unit: deg, expected: 3.33, tolerance: 0.3}
      - {quantity: "down: 10 % time of alpha", value: "time_10(swash_plate.phi, 0.4 s, 0.2 s)", unit: ms, expected: 6.2, tolerance: 50%}
      - {quantity: "down: 90 % time of alpha", value: "time_90(swash_plate.phi, 0.4 s, 0.2 s)", unit: ms, expected: 20, tolerance: 50%}
      - {quantity: "down: p_d excursion, min", value: "excursion_min(delivery.p, 0.4 s, 0.2 s)", unit: bar, expected: 38, tolerance: order of magnitude}
      - {quantity: "down: p_d excursion, max", value: "excursion_max(delivery.p, 0.4 s, 0.2 s)", unit: bar, expected: 91, tolerance: order of magnitude}
      # (the prototype's 10-90 % times give (39 - 7.6) / (20 - 6.2) = 2.3)
      - {quantity: "upstroke / destroke 10-90 % time (must > 1; about 2-3)", value: "rise_time(swash_plate.phi, 0.15 s, 0.25 s) / rise_time(swash_plate.phi, 0.4 s, 0.2 s)", tolerance: [1, null]}
      - {quantity: "p_d before the down step (not yet steady, not judged)", value: "value_before(delivery.p, 0.4 s)", unit: bar, expected: 50.0}
      - {quantity: "p_d at the end (back at p_ref)", value: mean(delivery.p), unit: bar, expected: 50.0, tolerance: 0.5}

  # ---------------------------------------------------------------- A1, section 13.4
  # Settling (section 10.5): active control switches on at t_on = 0.2 s
  # (active_control_start). The figures are read over the last 2 revolutions of a
  # 1.0 s run (stiff spring: 1.2 s), 0.8 s after t_on: at U_AC = 0.5, psi = 0 the real case's mean p_d
  # first sags to 80 bar and the LS loop takes it back to 150 bar over about 0.5 s
  # (p_d drift per revolution 24 % of ptp at 0.5 s, 1.9 % at 0.7 s, 0.9 % at
  # 0.78 s); the ideal-dynamic case is slower still (2.2 % at 0.78 s). Every
  # case's first row checks that the window is periodic at every scan point
  # (ripple.periodic_steady: the trend of the mean and ptp <= 2 % of ptp per
  # revolution). The two real-variant cases fit it over the last 4 revolutions
  # (0.84-1.0 s, 1.04-1.2 s): their stick-slip plate makes each revolution's mean
  # differ from the last by up to 3 % of ptp with no trend (A1 real, U_AC 0.2,
  # 17 revolutions, two kernels whose rounding differs), which 2 revolutions
  # cannot tell from settling; the slope through 4 responds to it 3.2 times less
  # (1 / sqrt(5) against sqrt(2)) and fully to a trend.
  # Reductions are 1 - X_on / X_off against the case's reference run (section
  # 10.5, A23: ptp and fundamental both). Phases psi are of u_AC = U_AC S(N
  # theta_sh + psi) (section 10.2).
  A1_real:
    circuit: A1_real.yaml
    doc: active control, real variant, seed Figs. 11-20 (V1 operating point, square wave at f_r = 225 Hz)
    simulate: {t_end: 1.0 s}
    scan: {active_control_amplitude: [0.1, 0.2, 0.3, 0.5], active_control_phase: "0..345 deg step 15"}
    reference: {active_control_amplitude: 0}
    plot: {active_control_amplitude: 0.5, active_control_phase: 345 deg}   # the best p_d fundamental reduction (A1 full report, 2026-12-12)
    checks:
      - {quantity: "window periodic: largest p_d drift per revolution over the scan (trend over 4 revolutions)", value: "largest(drift(delivery.p, 4))", unit: "%", tolerance: [null, 2]}
      # AC-0: "u_AC and the swash oscillation have their fundamental at exactly nN/60" (order 9)
      - {quantity: "AC-0 dominant shaft order of u_AC, smallest over the scan", value: "smallest(dominant_order(active_control_gate.output))", expected: 9, tolerance: 0}
      - {quantity: "AC-0 dominant shaft order of u_AC, largest over the scan", value: "largest(dominant_order(active_control_gate.output))", expected: 9, tolerance: 0}
      - {quantity: "AC-0 dominant shaft order of the swash angle, smallest", value: "smallest(dominant_order(swash_plate.phi))", expected: 9, tolerance: 0}
      - {quantity: "AC-0 dominant shaft order of the swash angle, largest", value: "largest(dominant_order(swash_plate.phi))", expected: 9, tolerance: 0}
      # AC-1: "real 1/2 ptp at the psi of best fundamental reduction within 0.7 +- 0.35 deg at
      # U_AC = 0.5 (paper 0.7 deg; prototype 0.82 deg)"
      - {quantity: "AC-1 swash 1/2 ptp at the psi of best p_d fundamental reduction, U_AC 0.5 (prototype 0.82)", value: "at_largest(reduction(order(delivery.p, 9)), half_ptp(swash_plate.phi))", at: {active_control_amplitude: 0.5}, unit: deg, paper: 0.7, expected: 0.7, tolerance: 0.35, explain: "measured over settled windows (0.8 s after switch-on, drift below 2 % of ptp per revolution), where the LS loop holds 150 bar and the plate moves less; the prototype's 0.74-1.29 deg came with a sagging mean (116-145 bar, 25-52 bar ptp), which this model shows 0.2 s after switch-on (122-135 bar, 23-36 bar ptp): a transient (section 12 A30)"}
      # AC-2: "real case: max upstroke slope < max destroke slope (prototype ratio 0.74-0.80;
      # paper Fig. 17)", measured as the prototype did at U_AC = 0.5, psi = 0 and 315 deg
      - {quantity: "AC-2 upstroke / destroke slope, U_AC 0.5, psi 0 deg (must < 1; prototype 0.74-0.80)", value: "slope_ratio(swash_plate.phi)", at: {active_control_amplitude: 0.5, active_control_phase: 0 deg}, tolerance: [null, 1]}
      - {quantity: "AC-2 upstroke / destroke slope, U_AC 0.5, psi 315 deg (must < 1; prototype 0.74-0.80)", value: "slope_ratio(swash_plate.phi)", at: {active_control_amplitude: 0.5, active_control_phase: 315 deg}, tolerance: [null, 1]}
      - {quantity: "AC-2 max upstroke slope, psi 0 / 315 deg, largest (prototype 484-833)", value: "largest(upstroke_slope(swash_plate.phi))", at: {active_control_amplitude: 0.5, active_control_phase: [0 deg, 315 deg]}, unit: deg/s, expected: 833}
      - {quantity: "AC-2 max destroke slope, psi 0 / 315 deg, largest (prototype 650-1043)", value: "largest(destroke_slope(swash_plate.phi))", at: {active_control_amplitude: 0.5, active_control_phase: [0 deg, 315 deg]}, unit: deg/s, expected: 1043}
      # AC-4: "report reductions at the best psi for U_AC in {0.1, 0.2, 0.3, 0.5}. Real case:
      # small or negative ptp reduction is expected (paper "limited"), and a fundamental
      # reduction >= 40 % at some (U_AC, psi) is expected (prototype -59 % at U_AC = 0.5,
      # -53 % at 0.3)"
      - {quantity: "AC-4 best p_d fundamental reduction over (U_AC, psi) (prototype 59 at U_AC 0.5)", value: "largest(reduction(order(delivery.p, 9)))", unit: "%", expected: 59, tolerance: [40, null]}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.1", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.1}, unit: "%"}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.2", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.2}, unit: "%"}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.3", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.3}, unit: "%", expected: 53}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.5", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.5}, unit: "%", expected: 59}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.1 (small or negative expected)", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.1}, unit: "%"}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.2 (small or negative expected)", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.2}, unit: "%"}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.3 (small or negative expected)", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.3}, unit: "%"}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.5 (small or negative expected)", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.5}, unit: "%"}
      # the section 13.4 prototype table, row "real" (U_AC = 0.5, psi in 45 deg steps), shown
      - {quantity: "U_AC 0.5: swash 1/2 ptp, largest over psi (prototype 0.74-1.29)", value: "largest(half_ptp(swash_plate.phi))", at: {active_control_amplitude: 0.5}, unit: deg, expected: 1.29}
      - {quantity: "U_AC 0.5: swash fundamental, largest over psi (prototype 0.27-0.59)", value: "largest(order(swash_plate.phi, 9))", at: {active_control_amplitude: 0.5}, unit: deg, expected: 0.59}
      - {quantity: "U_AC 0.5: mean p_d, smallest over psi (prototype sags to 116-145)", value: "smallest(mean(delivery.p))", at: {active_control_amplitude: 0.5}, unit: bar, expected: 116}
      - {quantity: "U_AC 0.5: p_d ptp, smallest over psi (prototype 25-52)", value: "smallest(ptp(delivery.p))", at: {active_control_amplitude: 0.5}, unit: bar, expected: 25}
      - {quantity: "U_AC 0.5: p_d fundamental, smallest over psi (prototype 0.91)", value: "smallest(order(delivery.p, 9))", at: {active_control_amplitude: 0.5}, unit: bar, expected: 0.91}
      - {quantity: "reference (U_AC 0): p_d ptp (V1: 6.2)", value: "reference(ptp(delivery.p))", unit: bar, expected: 6.2}
      - {quantity: "reference (U_AC 0): p_d fundamental (V1: 2.24)", value: "reference(order(delivery.p, 9))", unit: bar, expected: 2.24}
  A1_stiff_spring:
    circuit: A1_stiff_spring.yaml
    doc: active control with the stiffer bias spring (2500 N, 250 N/mm), the paper's modified case
    # 1.2 s: at U_AC 0.3, psi 345 deg the p_d ptp still changes 2.0-2.7 % per revolution at
    # 0.8-1.1 s and 0.7-1.2 % at 1.2-1.4 s (every other point is below 0.7 % at 1.0 s)
    simulate: {t_end: 1.2 s}
    scan: {active_control_amplitude: [0.1, 0.2, 0.3, 0.5], active_control_phase: "0..345 deg step 15"}
    reference: {active_control_amplitude: 0}
    plot: {active_control_amplitude: 0.5, active_control_phase: 0 deg}   # its best p_d fundamental at U_AC 0.5 (A1 full report, 2026-12-12)
    checks:
      - {quantity: "window periodic: largest p_d drift per revolution over the scan (trend over 4 revolutions)", value: "largest(drift(delivery.p, 4))", unit: "%", tolerance: [null, 2]}
      - {quantity: "AC-0 dominant shaft order of the swash angle, smallest", value: "smallest(dominant_order(swash_plate.phi))", expected: 9, tolerance: 0}
      - {quantity: "AC-0 dominant shaft order of the swash angle, largest", value: "largest(dominant_order(swash_plate.phi))", expected: 9, tolerance: 0}
      # AC-1: "stiff-spring fundamental amplitude > real at every psi" (same command, U_AC 0.5;
      # prototype 1.3-2x)
      - {quantity: "AC-1 swash fundamental stiff / real, smallest over psi at U_AC 0.5 (must > 1)", value: "smallest(order(swash_plate.phi, 9) / case(A1_real, order(swash_plate.phi, 9)))", at: {active_control_amplitude: 0.5}, tolerance: [1, null]}
      - {quantity: "AC-1 swash 1/2 ptp at the psi of best p_d fundamental reduction, U_AC 0.5 (prototype 0.63-0.83)", value: "at_largest(reduction(order(delivery.p, 9)), half_ptp(swash_plate.phi))", at: {active_control_amplitude: 0.5}, unit: deg, paper: 1.1}
      # AC-2: "stiff case: larger upstroke slope than real and ratio ~ 1 (prototype 0.95-1.04)"
      - {quantity: "AC-2 max upstroke slope stiff / real, psi 0 and 315 deg, smallest (must > 1)", value: "smallest(upstroke_slope(swash_plate.phi) / case(A1_real, upstroke_slope(swash_plate.phi)))", at: {active_control_amplitude: 0.5, active_control_phase: [0 deg, 315 deg]}, tolerance: [1, null]}
      - {quantity: "AC-2 upstroke / destroke slope, U_AC 0.5, psi 0 deg (about 1)", value: "slope_ratio(swash_plate.phi)", at: {active_control_amplitude: 0.5, active_control_phase: 0 deg}, expected: 1, tolerance: [0.95, 1.04], explain: "ratio 1 within 5 % (0.950); the band is the prototype's own spread for 'about 1', section 13.4 gives no tolerance, and this model's ratio lies just below it"}
      - {quantity: "AC-2 upstroke / destroke slope, U_AC 0.5, psi 315 deg (about 1)", value: "slope_ratio(swash_plate.phi)", at: {active_control_amplitude: 0.5, active_control_phase: 315 deg}, expected: 1, tolerance: [0.95, 1.04], explain: "ratio 1 within 5.1 % (1.051); the band is the prototype's own spread for 'about 1', section 13.4 gives no tolerance, and this model's ratio lies just above it"}
      # AC-4 stiff: "the paper's 57 % is not expected with this parameter set; the prototype
      # found no reduction at U_AC = 0.5 with a 45 deg psi scan. Report what a finer psi scan
      # and smaller U_AC give" (reported, not judged)
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.1", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.1}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.2", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.2}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.3", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.3}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d fundamental reduction, U_AC 0.5 (prototype: none)", value: "largest(reduction(order(delivery.p, 9)))", at: {active_control_amplitude: 0.5}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.1", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.1}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.2", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.2}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.3", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.3}, unit: "%", paper: 57}
      - {quantity: "AC-4 best p_d ptp reduction, U_AC 0.5", value: "largest(reduction(ptp(delivery.p)))", at: {active_control_amplitude: 0.5}, unit: "%", paper: 57}
      # AC-5: "the servo valve consumes flow during active control. Prototype (stiff case):
      # the mean swash angle rises 1.1-2.7 deg and the pump flow rises from 83.7 to 91-100
      # L/min at the same load flow; report it". Pump flow = the pump outlet's mass flow at
      # the 150 bar density of the section 11.1 oil (868.0 kg/m^3, section 1 table; as
      # hydronet.analysis.active_control.REFERENCE_DENSITY)
      - {quantity: "AC-5 mean swash angle rise, U_AC 0.5, smallest over psi (prototype 1.1-2.7)", value: "smallest(change(mean(swash_plate.phi)))", at: {active_control_amplitude: 0.5}, unit: deg}
      - {quantity: "AC-5 mean swash angle rise, U_AC 0.5, largest over psi (prototype 1.1-2.7)", value: "largest(change(mean(swash_plate.phi)))", at: {active_control_amplitude: 0.5}, unit: deg}
      - {quantity: "AC-5 pump flow, reference (U_AC 0) (prototype 83.7)", value: "reference(mean(pump.delivery_passage.m_flow)) / 868.0 kg/m^3", unit: L/min}
      - {quantity: "AC-5 pump flow, U_AC 0.5, smallest over psi (prototype 91-100)", value: "smallest(mean(pump.delivery_passage.m_flow) / 868.0 kg/m^3)", at: {active_control_amplitude: 0.5}, unit: L/min}
      - {quantity: "AC-5 pump flow, U_AC 0.5, largest over psi (prototype 91-100)", value: "largest(mean(pump.delivery_passage.m_flow) / 868.0 kg/m^3)", at: {active_control_amplitude: 0.5}, unit: L/min}
      # the section 13.4 prototype table, row "stiff spring" (U_AC = 0.5), shown
      - {quantity: "U_AC 0.5: mean p_d, smallest over psi (prototype held at 137-152)", value: "smallest(mean(delivery.p))", at: {active_control_amplitude: 0.5}, unit: bar, expected: 137}
      - {quantity: "U_AC 0.5: p_d ptp, smallest over psi (prototype 10.7-32)", value: "smallest(ptp(delivery.p))", at: {active_control_amplitude: 0.5}, unit: bar, expected: 10.7}
      - {quantity: "U_AC 0.5: p_d fundamental, smallest over psi (prototype >= 2.4)", value: "smallest(order(delivery.p, 9))", at: {active_control_amplitude: 0.5}, unit: bar, expected: 2.4}
  A1_ideal_dynamic:
    circuit: A1_ideal_dynamic.yaml
    doc: active control, ideal-dynamic variant (J 1e-4 kg m^2, M_p 0, ideal servo valve; the paper's massless case)
    simulate: {t_end: 1.0 s}
    scan: {active_control_amplitude: [0.3, 0.5], active_control_phase: "0..345 deg step 15"}
    reference: {active_control_amplitude: 0}
    plot: {active_control_amplitude: 0.5, active_control_phase: 180 deg}   # its largest swash 1/2 ptp
    checks:
      - {quantity: "window periodic: largest p_d drift per revolution over the scan", value: "largest(drift(delivery.p))", unit: "%", tolerance: [null, 2]}
      - {quantity: "AC-0 dominant shaft order of the swash angle, smallest", value: "smallest(dominant_order(swash_plate.phi))", expected: 9, tolerance: 0}
      - {quantity: "AC-0 dominant shaft order of the swash angle, largest", value: "largest(dominant_order(swash_plate.phi))", expected: 9, tolerance: 0}
      # AC-1: "ideal-dynamic amplitude >= 2 x real" for the same command (U_AC, psi)
      - {quantity: "AC-1 swash 1/2 ptp ideal-dynamic / real, same command, smallest over the scan (must >= 2)", value: "smallest(half_ptp(swash_plate.phi) / case(A1_real, half_ptp(swash_plate.phi)))", tolerance: [2, null], explain: "settled windows again: the ideal-dynamic plate (J 1e-4, no piston mass, ideal valve) reaches 0.80 deg half-ptp at U_AC 0.3 against the prototype's 1.2-1.6 deg, read in the transient; with the mean pressure regulated both variants are limited by the same valve flow and actuator pressure (mechanism 2 of section 13.4), so the ratio is about 1 (section 12 A30)"}
      # the section 13.4 prototype table, row "ideal-dynamic, U_AC = 0.3", shown; the paper's
      # ideal amplitude is 5 deg (A30: an actuator-capability figure)
      - {quantity: "U_AC 0.3: swash 1/2 ptp, largest over psi (prototype 1.2-1.6)", value: "largest(half_ptp(swash_plate.phi))", at: {active_control_amplitude: 0.3}, unit: deg, paper: 5, expected: 1.6}
      - {quantity: "U_AC 0.3: swash fundamental, largest over psi (prototype 0.32-0.69)", value: "largest(order(swash_plate.phi, 9))", at: {active_control_amplitude: 0.3}, unit: deg, expected: 0.69}
      - {quantity: "U_AC 0.3: mean p_d, smallest over psi (prototype not held, 108-124)", value: "smallest(mean(delivery.p))", at: {active_control_amplitude: 0.3}, unit: bar, expected: 108}
      - {quantity: "U_AC 0.3: p_d ptp, smallest over psi (prototype 41-53)", value: "smallest(ptp(delivery.p))", at: {active_control_amplitude: 0.3}, unit: bar, expected: 41}
      - {quantity: "U_AC 0.5: swash 1/2 ptp, largest over psi", value: "largest(half_ptp(swash_plate.phi))", at: {active_control_amplitude: 0.5}, unit: deg, paper: 5}
  A1_ideal_kinematic:
    circuit: A1_ideal_kinematic.yaml
    doc: active control, ideal-kinematic variant (prescribed triangle swash angle, locked-swash reference)
    simulate: {t_end: 0.12 s}
    scan: {swash_oscillation_amplitude: [0.2 deg, 0.35 deg, 0.5 deg, 0.7 deg, 1.1 deg, 5 deg], active_control_phase: "0..345 deg step 15"}
    reference: {swash_oscillation_amplitude: 0}
    plot: {swash_oscillation_amplitude: 0.5 deg, active_control_phase: 165 deg}   # the AC-3 optimal setting
    checks:
      - {quantity: "window periodic: largest p_d drift per revolution over the scan", value: "largest(drift(delivery.p))", unit: "%", tolerance: [null, 2]}
      # AC-3: ">= 35 % ptp reduction and >= 50 % fundamental reduction at the same setting
      # (prototype -41 % / -52 % at Delta alpha = 0.35 deg; paper 67.5 %); report the optimal
      # Delta alpha, expected 0.3-0.6 deg in this set, not 5 deg. Delta alpha = 5 deg must
      # increase the ripple (x7-15 in the prototype)". "The same setting" is the scan point
      # that best meets both limits: where the lesser of (ptp reduction / 35 %) and
      # (fundamental reduction / 50 %) is largest; both pass when that lesser margin is >= 1.
      - {quantity: "AC-3 best p_d ptp reduction over (Delta alpha, psi)", value: "largest(reduction(ptp(delivery.p)))", unit: "%", paper: 67.5, expected: 41, tolerance: [35, null]}
      - {quantity: "AC-3 p_d fundamental reduction at the setting of best ptp (prototype 52 at 0.35 deg)", value: "at_largest(reduction(ptp(delivery.p)), reduction(order(delivery.p, 9)))", unit: "%", paper: 67.5, expected: 52}
      - {quantity: "AC-3 optimal setting (both limits): p_d ptp reduction", value: "at_largest(lesser(reduction(ptp(delivery.p)) / 0.35, reduction(order(delivery.p, 9)) / 0.5), reduction(ptp(delivery.p)))", unit: "%", paper: 67.5, expected: 41, tolerance: [35, null]}
      - {quantity: "AC-3 optimal setting (both limits): p_d fundamental reduction", value: "at_largest(lesser(reduction(ptp(delivery.p)) / 0.35, reduction(order(delivery.p, 9)) / 0.5), reduction(order(delivery.p, 9)))", unit: "%", paper: 67.5, expected: 52, tolerance: [50, null]}
      - {quantity: "AC-3 optimal setting (both limits): Delta alpha", value: "at_largest(lesser(reduction(ptp(delivery.p)) / 0.35, reduction(order(delivery.p, 9)) / 0.5), parameter(swash_oscillation_amplitude))", unit: deg, paper: 5, expected: 0.35, tolerance: [0.3, 0.6]}
      - {quantity: "AC-3 best p_d fundamental reduction over (Delta alpha, psi)", value: "largest(reduction(order(delivery.p, 9)))", unit: "%", paper: 67.5, expected: 60}
      - {quantity: "AC-3 Delta alpha 5 deg: p_d ptp / reference, smallest over psi (must > 1; prototype 7-15)", value: "smallest(ptp(delivery.p) / reference(ptp(delivery.p)))", at: {swash_oscillation_amplitude: 5 deg}, tolerance: [1, null]}
      # the section 13.4 ideal-kinematic table (psi scanned in 30 deg steps there), shown
      - {quantity: "reference (locked swash): p_d ptp (prototype 9.25)", value: "reference(ptp(delivery.p))", unit: bar, expected: 9.25}
      - {quantity: "reference (locked swash): p_d fundamental (prototype 1.71)", value: "reference(order(delivery.p, 9))", unit: bar, expected: 1.71}
      - {quantity: "Delta alpha 0.20 deg: best p_d ptp", value: "smallest(ptp(delivery.p))", at: {swash_oscillation_amplitude: 0.2 deg}, unit: bar, expected: 5.57}
      - {quantity: "Delta alpha 0.20 deg: best p_d fundamental", value: "smallest(order(delivery.p, 9))", at: {swash_oscillation_amplitude: 0.2 deg}, unit: bar, expected: 1.13}
      - {quantity: "Delta alpha 0.35 deg: best p_d ptp", value: "smallest(ptp(delivery.p))", at: {swash_oscillation_amplitude: 0.35 deg}, unit: bar, expected: 5.48}
      - {quantity: "Delta alpha 0.35 deg: best p_d fundamental", value: "smallest(order(delivery.p, 9))", at: {swash_oscillation_amplitude: 0.35 deg}, unit: bar, expected: 0.81}
      - {quantity: "Delta alpha 0.50 deg: best p_d ptp", value: "smallest(ptp(delivery.p))", at: {swash_oscillation_amplitude: 0.5 deg}, unit: bar, expected: 5.60}
      - {quantity: "Delta alpha 0.50 deg: best p_d fundamental", value: "smallest(order(delivery.p, 9))", at: {swash_oscillation_amplitude: 0.5 deg}, unit: bar, expected: 0.68}
      - {quantity: "Delta alpha 0.70 deg: best p_d ptp", value: "smallest(ptp(delivery.p))", at: {swash_oscillation_amplitude: 0.7 deg}, unit: bar, expected: 6.75}
      - {quantity: "Delta alpha 0.70 deg: best p_d fundamental", value: "smallest(order(delivery.p, 9))", at: {swash_oscillation_amplitude: 0.7 deg}, unit: bar, expected: 0.78}
      - {quantity: "Delta alpha 1.10 deg: best p_d ptp (prototype 12.6-34.6)", value: "smallest(ptp(delivery.p))", at: {swash_oscillation_amplitude: 1.1 deg}, unit: bar, expected: 12.6}
      - {quantity: "Delta alpha 1.10 deg: best p_d fundamental (prototype 0.86-4.7)", value: "smallest(order(delivery.p, 9))", at: {swash_oscillation_amplitude: 1.1 deg}, unit: bar, expected: 0.86}
      - {quantity: "Delta alpha 5 deg: best p_d ptp (prototype 64-136)", value: "smallest(ptp(delivery.p))", at: {swash_oscillation_amplitude: 5 deg}, unit: bar, paper: 5, expected: 64}
      - {quantity: "Delta alpha 5 deg: best p_d fundamental (prototype 5.9-11.7)", value: "smallest(order(delivery.p, 9))", at: {swash_oscillation_amplitude: 5 deg}, unit: bar, expected: 5.9}
