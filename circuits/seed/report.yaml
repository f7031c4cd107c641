schema_version: 1
report: Seed test bench (Casappa MVP60-84, PUMP_MODEL.md section 13)
doc: >
  The reproduction of the seed paper's study. Expected values and tolerances
  are PUMP_MODEL.md section 13.2 (the prototype of that spec, paper values
  where the paper has them). Cases V2, S1, S2 and A1 follow as their circuits
  land in this folder.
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
