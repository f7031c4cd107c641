schema_version: 1
report: Lagged sine
window: {revolutions: 2, shaft_speed: 1500 rpm, pistons: 9}
cases:
  lag:
    circuit: lagged_sine.yaml
    quick: {t_end: 0.045 s, revolutions: 1}
    checks:
      # |H(j w)| = 1 / sqrt(1 + (w T)^2) with w = 2 pi 225 Hz, T = 1 ms: 0.5776, times 2 bar
      - {quantity: lagged amplitude at f_r, value: "order(lag.output, 9)", unit: bar, expected: 1.1552, tolerance: 0.5%}
      - {quantity: mean, value: mean(lagged), unit: bar, paper: 5, expected: 5, tolerance: 0.001}
      - {quantity: peak-to-peak, value: ptp(lag.output), unit: bar, expected: 2.3104, tolerance: 0.5%}
      - {quantity: deliberately wrong, value: mean(lagged), unit: bar, expected: 6, tolerance: 1%}
