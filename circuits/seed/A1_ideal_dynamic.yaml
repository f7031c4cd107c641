schema_version: 1
circuit: A1_ideal_dynamic
extends: A1_real.yaml
doc: >
  Test-bench case A1 (a), "ideal-dynamic" variant, of PUMP_MODEL.md
  sections 10.3 and 14 (the paper's "massless parts, infinite servo
  bandwidth", A20): case A1_real (V1 bench with the shaft-synchronous
  square-wave active control of section 10.2, run-time parameters
  active_control_amplitude U_AC, active_control_phase psi and
  active_control_start t_on) with the swash-plate inertia J lowered to
  J_ideal = 1e-4 kg m^2 (section 11.6; J = 0 would make the swash equation
  algebraic), the piston mass M_p = 0 (no reflected piston inertia on the
  plate, no piston inertia force in the cylinders) and the ideal servo
  valve x_s = x_max u of sections 9 and 10.3 (valves/Spool with ideal = 1:
  the spool position follows the command algebraically, its states stay
  frozen at 0). Everything else, including the actuator chamber, the bias
  spring, the Karnopp friction and the valve areas, is unchanged. The same
  command as A1_real (default U_AC = 0.5) gives the AC-1 comparison
  (ideal-dynamic amplitude >= 2x real); the section 13.4 prototype row is
  at U_AC = 0.3: swash half ptp 1.2-1.6 deg (about 2.5x real), fundamental
  0.32-0.69 deg, the mean p_d not held (108-124 bar), p_d ptp 41-53 bar. The
  prototype needed 35-45 s of CPU per 0.1 s simulated here (section 10.5).
components:
  swash: {J: 1e-4, piston_mass: 0}   # J_ideal (11.6, 10.3) and M_p,ideal = 0 (11.6, 10.3)
  pump: {piston_mass: 0}             # M_p = 0 in the cylinders' piston force too (10.3)
  servo_valve: {ideal: 1}            # ideal servo valve x_s = x_max u (sections 9, 10.3)
