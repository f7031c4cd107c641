schema_version: 1
circuit: A1_stiff_spring
extends: A1_real.yaml
doc: >
  Test-bench case A1 (d), "stiff spring" variant, of PUMP_MODEL.md section
  14: case A1_real (V1 bench with the shaft-synchronous square-wave active
  control of section 10.2, u = sat(u_LS + u_AC), run-time parameters
  active_control_amplitude U_AC, active_control_phase psi and
  active_control_start t_on) with the stiffer bias spring of the section
  11.5 table (the paper's "increasing the spring stiffness", A13): preload
  F_s0 = 2500 N at alpha_max and rate k_s = 250 N/mm instead of 500 N and
  25 N/mm, so T_s = 310 N m at 12.7 deg and the equilibrium actuator
  pressure rises to about 78 bar; the actuator starts at p_act = 100 bar
  (section 10.5, stiff case). Everything else is A1_real. The higher
  actuator pressure gives the drain (upstroke) edge more flow, which makes
  the swash oscillation more symmetric and keeps the mean pressure
  regulated (section 13.4 mechanism 2). Expected (section 13.4 prototype,
  U_AC = 0.5): swash half ptp 0.63-0.83 deg, fundamental 0.51-0.75 deg
  (1.3-2x real), mean p_d held at 137-152 bar, p_d ptp 10.7-32 bar,
  fundamental >= 2.4 bar (no reduction), upstroke/destroke slope ratio
  0.95-1.04; the mean swash angle rises 1.1-2.7 deg and the pump flow from
  83.7 to 91-100 L/min (AC-5).
components:
  bias_spring: {k: 250 N/mm, preload: 2500}   # k_s, F_s0 of the stiff-spring variant (11.5, C/E)
  actuator: {p0: 100 bar}                     # p_act start, stiff case (section 10.5)
