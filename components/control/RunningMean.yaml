schema_version: 1
component: RunningMean
doc: >
  Running mean of the input over the last window T, mean(t) = (1/T) integral
  of input from t - T to t (used for the mean delivery pressure over the last
  revolution or piston period, PUMP_MODEL.md section 10.2 and
  10.5). The exact moving average has the transfer function
  M(s) = (1 - exp(-sT)) / (sT); it needs the input delayed by T, and no finite
  set of ODEs has a transcendental transfer function, so the mean cannot be
  exact without a delay (hydronet has none). It is realised with the [8/8]
  Pade approximant P(s) = Q(-sT)/Q(sT) of the delay exp(-sT), Q(z) = sum
  c_k z^k, c_k = (16 - k)! 8! / (16! k! (8 - k)!): M(s) ~ (Q(sT) - Q(-sT)) /
  (sT Q(sT)), an 8-state stable filter (its poles are the roots of Q, all in
  the left half plane, the slowest decaying as exp(-5.68 t/T)). Scaled
  states stage_k = c_k (sT)^k W with Q(sT) W = input keep every state of the
  order of the input: T d(stage_k)/dt = g_k stage_(k+1) for k = 0..6,
  T d(stage_7)/dt = g_7 (input - sum of all stages), g_k = c_k / c_(k+1) =
  (k+1)(16-k)/(8-k) = 2, 30/7, 7, 52/5, 15, 22, 35, 72, and
  mean = 2 (stage_0/2 + stage_2/7 + stage_4/15 + stage_6/35). Accuracy (both
  the approximation and the exact mean are linear, so a sine of frequency f
  shows the whole story): the error of the mean of a sine of amplitude A is
  below A |M(j w) - M_exact(j w)|, which is 1.7e-11 A at f T = 1/2, 7.1e-7 A
  at f T = 1 (a sine whose period is the window: the exact mean is 0),
  6.1e-3 A at f T = 2 and, because the Pade delay is all-pass, at most
  2 A / (2 pi f T) at any higher frequency (0.035 A at f T = 9). DC and
  ramps are exact: a constant is reproduced and a ramp a t is followed by
  a (t - T/2), the exact mean, once the start transient has decayed. So
  choose the window as one piston period (f_r T = 1) rather than one
  revolution when the signal has a strong ripple at f_r. Start: the states
  start at the steady state of a constant input equal to initial_value, so
  the output is the exact running mean of the input continued backwards in
  time by initial_value (within the accuracy above); the start transient of
  the approximation decays within about 3 T.
ports:
  input: {domain: input, doc: the signal to average}
  output: {domain: output, doc: 'the running mean of the input over the last window'}
parameters:
  window: {unit: s, default: 1, min: 1e-12, doc: 'averaging window T, for example one piston period 1/f_r or one revolution 60/n'}
  initial_value: {unit: 1, default: 0, doc: 'value the input is taken to have held before the start; the output starts here'}
variables:
  stage_0: {unit: 1, start: initial_value, doc: 'scaled state c_0 W of the Pade filter (the slow part; the mean of a constant)'}
  stage_1: {unit: 1, start: 0, doc: 'scaled state c_1 (sT) W of the Pade filter'}
  stage_2: {unit: 1, start: 0, doc: 'scaled state c_2 (sT)^2 W of the Pade filter'}
  stage_3: {unit: 1, start: 0, doc: 'scaled state c_3 (sT)^3 W of the Pade filter'}
  stage_4: {unit: 1, start: 0, doc: 'scaled state c_4 (sT)^4 W of the Pade filter'}
  stage_5: {unit: 1, start: 0, doc: 'scaled state c_5 (sT)^5 W of the Pade filter'}
  stage_6: {unit: 1, start: 0, doc: 'scaled state c_6 (sT)^6 W of the Pade filter'}
  stage_7: {unit: 1, start: 0, doc: 'scaled state c_7 (sT)^7 W of the Pade filter'}
equations:
  - {name: stage_0_dynamics, eq: "window * der(stage_0) == 2 * stage_1"}
  - {name: stage_1_dynamics, eq: "window * der(stage_1) == 30 / 7 * stage_2"}
  - {name: stage_2_dynamics, eq: "window * der(stage_2) == 7 * stage_3"}
  - {name: stage_3_dynamics, eq: "window * der(stage_3) == 52 / 5 * stage_4"}
  - {name: stage_4_dynamics, eq: "window * der(stage_4) == 15 * stage_5"}
  - {name: stage_5_dynamics, eq: "window * der(stage_5) == 22 * stage_6"}
  - {name: stage_6_dynamics, eq: "window * der(stage_6) == 35 * stage_7"}
  - name: stage_7_dynamics
    eq: >-
      window * der(stage_7) == 72 * (input - stage_0 - stage_1 - stage_2 - stage_3
      - stage_4 - stage_5 - stage_6 - stage_7)
  - {name: running_mean, eq: "output == stage_0 + 2 / 7 * stage_2 + 2 / 15 * stage_4 + 2 / 35 * stage_6"}
