schema_version: 1
circuit: A1_real
extends: V1.yaml
doc: >
  Test-bench case A1 (c), "real" variant, of PUMP_MODEL.md section 14: the
  active pressure-ripple control of section 10.2 (seed paper section 7,
  Figs. 11-20) on the V1 bench (1500 r/min, p_LS 130 bar, p_ref = p_d =
  150 bar, load valve 10.9 mm^2, the real swash plate, actuator, bias spring
  and second-order servo valve). Only the valve command differs from V1: u =
  sat(u_LS + u_AC) (section 10.1) with the shaft-synchronous square wave
  u_AC = U_AC S(N theta_sh + psi), S(x) = tanh(sin x / epsilon), epsilon =
  0.05, N = 9, theta_sh = omega t (section 10.2; locked to the shaft, hence
  exactly at f_r = 225 Hz). u_AC > 0 destrokes. The amplitude U_AC
  (active_control_amplitude, default 0.5) and the phase psi
  (active_control_phase, default 0) are run-time parameters of the circuit, so
  a psi or U_AC scan only changes the parameter vector (hydronet.sweep). The
  square wave is multiplied by a unit step at active_control_start (t_on,
  default 0.2 s): the LS loop settles with u_AC = 0 first (section 10.5: LS
  steady state needs 0.15-0.2 s), then active control runs; evaluate over the
  last 2 revolutions of a 1.0 s run, 0.8 s after t_on. 0.2 s after t_on is
  not enough: when control switches on, the mean p_d sags (to 80 bar at
  U_AC = 0.5, psi = 0) and the LS loop takes it back to 150 bar over about
  0.5 s; the window of p_d repeats (ripple.periodic_steady, 2 % of ptp per
  revolution) from about 0.5 s after t_on here, later in the ideal-dynamic
  variant (t_end below, and circuits/seed/report.yaml). A scan
  can instead simulate one settled run to t_on and start every case from its
  state at t_start = t_on (simulate(x0=..., t_start=t_on)), which keeps the
  absolute time, hence the shaft angle, continuous (section 10.5 restart
  pitfall); hydronet/analysis/active_control.py has the figures (section
  13.4, AC-0..AC-5). Expected (section 13.4 prototype, U_AC = 0.5): swash
  half ptp 0.74-1.29 deg, fundamental 0.27-0.59 deg; the mean p_d sags to
  116-145 bar; p_d ptp 25-52 bar; best fundamental 0.91 bar (-59 %); max
  upstroke / destroke slope 0.74-0.80.
parameters:
  active_control_amplitude: {unit: 1, default: 0.5, min: 0, max: 1, doc: 'U_AC, amplitude of the normalised square-wave command (sections 10.2, 11.6: 0.5; scan 0.1, 0.2, 0.3, 0.5 for AC-4; keep <= 0.7)'}
  active_control_phase: {unit: rad, default: 0, doc: 'psi, phase of the square wave added to N theta_sh (section 10.2: scan 0-345 deg in 15 deg steps)'}
  active_control_start: {unit: s, default: 0.2 s, min: 0, doc: 't_on, time at which active control switches on after the LS loop has settled (section 10.5: about 0.2 s)'}
components:
  active_control_command:
    type: control/ShaftSynchronousSquareWave   # u_AC before the switch, section 10.2
    amplitude: active_control_amplitude        # U_AC (10.2, 11.6)
    phase: active_control_phase                # psi (10.2)
    shaft_speed: 1500 rpm                      # n of case A1 (section 14), theta_sh = omega t (section 5)
    harmonic_order: 9                          # N pistons (11.2): f_r = n N / 60 = 225 Hz (Eq. 18)
    smoothing: 0.05                            # epsilon (10.2, 11.6)
  active_control_switch: {type: control/Step, height: 1, start_time: active_control_start}   # 0 before t_on, 1 after (10.5)
  active_control_gate: {type: control/Product}     # u_AC = step(t_on) U_AC S(N theta_sh + psi)
  command_sum: {type: control/Sum}                 # u_LS + u_AC (10.1)
nodes:
  load_sensing_command: [load_sensing_controller.command, command_sum.input_1]
  square_wave: [active_control_command.output, active_control_gate.input_1]
  switch_on: [active_control_switch.output, active_control_gate.input_2]
  active_command: [active_control_gate.output, command_sum.input_2]
  total_command: [command_sum.output, command_saturation.input]   # u = sat(u_LS + u_AC) (10.1)
simulation: {t_end: 1.0 s}   # t_on 0.2 s + 0.8 s: the mean p_d recovers from the switch-on sag in ~0.5 s (10.5 "more if the mean pressure is still drifting")
