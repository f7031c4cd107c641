schema_version: 1
circuit: mechanical_swash_levers
doc: >
  The two ideal levers from rotation to translation, driven through a
  prescribed swash-angle motion alpha(t) = 0.16 rad + 0.14 rad sin(2 pi 2 Hz t)
  (a PrescribedSpeed fed with the speed 0.14 rad * 2 pi 2 Hz cos(2 pi 2 Hz t)).
  The TangentLever is the actuator lever of ../shared/PUMP_MODEL.md section 6
  (r_act = 70 mm, alpha_max = 17.92 deg): its rod compresses the preloaded bias
  spring (F_s0 = 500 N at alpha_max, k_s = 25 N/mm, section 11.5), whose
  torque on the plate is T_s = (F_s0 + k_s x_act) r_act / cos^2(alpha), and a
  damper (200 N s/m) beside it, which reads the rod speed dx_act/dt =
  -r_act (dalpha/dt) / cos^2(alpha) through the lever (index reduction of
  the lever kinematics). The SineLever (L = 50 mm) moves a rod x = L sin(alpha)
  against a plain spring (10 kN/m). Both levers are lossless: the work the
  drive puts in equals the energy stored in the springs plus the energy the
  damper dissipates.
components:
  speed_signal: {type: control/Sine, amplitude: 0.14 * 2 * pi * 2, frequency: 2 Hz, phase: 90 deg}
  drive:        {type: mechanical/rotational/PrescribedSpeed, phi0: 0.16 rad}
  actuator_lever: {type: mechanical/rotational/TangentLever, r: 70 mm, alpha_max: 17.92 deg}
  bias_spring:  {type: mechanical/translational/SpringWithPreload, k: 25 N/mm, preload: 500 N, s_rel0: 50 mm}
  spring_seat:  {type: mechanical/translational/Fixed, s0: 50 mm}
  rod_damper:   {type: mechanical/translational/Damper, d: 200 N*s/m}
  rod_sensor:   {type: mechanical/translational/PositionSensor}
  record_stroke: {type: control/SignalSink}
  crank:        {type: mechanical/rotational/SineLever, L: 50 mm}
  crank_spring: {type: mechanical/translational/Spring, k: 10 kN/m}
  crank_mount:  {type: mechanical/translational/Fixed, s0: 0 m}
nodes:
  speed:       [speed_signal.output, drive.speed]
  plate:       [drive.flange, actuator_lever.flange_rotational, crank.flange_rotational]
  rod:         [actuator_lever.flange_translational, bias_spring.flange_a, rod_sensor.flange, rod_damper.flange_b]
  seat:        [bias_spring.flange_b, spring_seat.flange, rod_damper.flange_a]
  stroke:      [rod_sensor.position, record_stroke.input]
  crank_rod:   [crank.flange_translational, crank_spring.flange_b]
  crank_anchor: [crank_spring.flange_a, crank_mount.flange]
simulation: {t_end: 0.5 s, method: BDF, rtol: 1e-10, atol: 1e-12, output_interval: 0.1 ms}
