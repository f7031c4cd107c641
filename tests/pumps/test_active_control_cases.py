"""Case A1 of PUMP_MODEL.md section 14 (circuits/seed/A1_*.yaml): the active
ripple control of section 10.2 on the V1 bench, in four variants.

Quick tests compile each circuit and simulate a few milliseconds, checking
what the circuit promises against closed forms written out here:

* A1_real: u_AC = U_AC tanh(sin(N omega t + psi) / 0.05) once switched on
  (section 10.2; locked to the shaft, so exactly at f_r), zero before t_on,
  u = sat(u_LS + u_AC) reaches the servo valve, and psi / U_AC / t_on are
  run-time parameters (one compiled model);
* A1_stiff_spring: the bias-spring force F_s0 + k_s x_act of the section
  11.5 stiff variant at the start angle;
* A1_ideal_dynamic: the ideal servo valve x_s = x_max u (section 9, 10.3);
* A1_ideal_kinematic: the swash angle is the section 10.3 triangle exactly,
  its rate is +-4 Delta alpha f_r in every piston's kinematics.

The slow tests run long enough for the section 13.4 figures (AC-0, AC-2,
AC-3) on the scipy backend.

Each circuit is compiled once (about 13 s of CPU each on scipy). A psi scan
of A1_real runs through hydronet.sweep on two worker processes from the one
compiled model, with nothing reduced again.
"""
import math
from pathlib import Path

import numpy as np
import pytest

import hydronet
import hydronet.model
from hydronet.analysis.active_control import compare, figures_of_result
from hydronet.sweep import grid, sweep

ROOT = Path(__file__).resolve().parents[2]
SEED = ROOT / "circuits" / "seed"

# section 11 / 14 values written out independently of the YAML files
PISTONS = 9
OMEGA = 2 * math.pi * 1500 / 60      # rad/s
F_R = PISTONS * 1500 / 60            # 225 Hz (seed Eq. 18)
SMOOTHING = 0.05                     # epsilon of section 10.2
MAX_STROKE = 1.3e-3                  # x_max, m (11.6)
LEVER = 0.070                        # r_act, m (11.5)
MAX_SWASH = math.radians(17.92)      # alpha_max (11.2)
START_SWASH = math.radians(12.7)     # section 10.5 / 10.3 alpha_bar
DEG = math.pi / 180
BAR = 1e5


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    """Compile each A1 circuit once per test module (a real reduction each time: the
    model cache is on, in an empty folder of this module, so that the sweep test's
    worker processes can take A1_real from it)."""
    models = {}
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("HYDRONET_CACHE_DIR", str(tmp_path_factory.mktemp("model_cache")))
        patch.delenv("HYDRONET_NO_CACHE", raising=False)

        def get(name):
            if name not in models:
                models[name] = hydronet.load(SEED / f"{name}.yaml").compile(backend="scipy")
            return models[name]
        yield get


def square_wave(t, amplitude, phase):
    return amplitude * np.tanh(np.sin(PISTONS * OMEGA * t + phase) / SMOOTHING)


# ------------------------------------------------------------------ quick
def test_real_case_command_is_the_shaft_synchronous_square_wave(compiled):
    model = compiled("A1_real")
    assert len(model.state_names) == 18          # V1's states: active control adds none
    amplitude, phase = 0.3, 60 * DEG
    result = model.simulate(t_end=4e-3, params={"active_control_amplitude": amplitude,
                                                "active_control_phase": "60 deg",
                                                "active_control_start": 0.0})
    t = result.t
    u_ac = result["active_control_gate.output"]
    # the command of section 10.2, evaluated here: 1e-12 (double rounding)
    np.testing.assert_allclose(u_ac, square_wave(t, amplitude, phase), rtol=0, atol=1e-12)
    assert np.max(np.abs(u_ac)) == pytest.approx(amplitude * math.tanh(1 / SMOOTHING), rel=1e-3)
    # the sign changes upwards where N omega t + psi = 2 k pi: first at (2 pi - psi) / (N omega)
    rising = t[1:][(u_ac[:-1] < 0) & (u_ac[1:] >= 0)]
    assert rising[0] == pytest.approx((2 * math.pi - phase) / (PISTONS * OMEGA), abs=1e-5)
    # u = sat(u_LS + u_AC) is what the servo valve gets (section 10.1)
    total = result["load_sensing_controller.command"] + u_ac
    np.testing.assert_allclose(result["command_sum.output"], total, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result["servo_valve.spool.command"], np.clip(total, -1, 1),
                               rtol=0, atol=1e-12)


def test_real_case_switches_on_at_t_on_and_destrokes(compiled):
    """Before t_on the command is V1's; a destroke half-wave (u_AC > 0 first, psi = 90 deg)
    pressurises the actuator and lowers the swash angle below the uncontrolled run."""
    model = compiled("A1_real")
    # 1.1 ms: the first quarter period of the square wave at psi = 90 deg, u_AC = +0.5
    off = model.simulate(t_end=1.1e-3, params={"active_control_start": 1.0})
    assert np.all(off["active_control_gate.output"] == 0.0)
    on = model.simulate(t_end=1.1e-3, params={"active_control_start": 0.0,
                                              "active_control_phase": "90 deg"})
    assert on["active_control_gate.output"][on.t < 1e-3].min() > 0.49
    # P->A opens (section 9): the actuator fills from the 150 bar hose while the
    # uncontrolled one drains towards its 21 bar equilibrium (measured 103 vs 11 bar)
    assert on.final("actuator.p") > off.final("actuator.p") + 30 * BAR
    assert on.final("swash_plate.phi") < off.final("swash_plate.phi") - 0.1 * DEG


def test_stiff_spring_case_has_the_section_11_5_spring(compiled):
    model = compiled("A1_stiff_spring")
    result = model.simulate(t_end=1e-3, params={"active_control_start": 0.0})
    assert result.parameters["actuator.p0"] == pytest.approx(100 * BAR)   # section 10.5
    assert result["actuator.p"][0] == pytest.approx(100 * BAR)
    # F = F_s0 + k_s x_act, x_act = r_act (tan alpha_max - tan alpha) = 6.87 mm at 12.7 deg:
    # 2500 N + 250 N/mm * 6.87 mm = 4217 N, torque 310 N m at the lever (section 11.5 table)
    stroke = LEVER * (math.tan(MAX_SWASH) - math.tan(START_SWASH))
    force = 2500 + 250e3 * stroke
    assert stroke == pytest.approx(6.87e-3, abs=0.01e-3)
    assert result["bias_spring.f_compression"][0] == pytest.approx(force, rel=1e-9)
    assert force * LEVER / math.cos(START_SWASH) ** 2 == pytest.approx(310, abs=1)
    # the active control is A1_real's: the same command law
    np.testing.assert_allclose(result["active_control_gate.output"],
                               square_wave(result.t, 0.5, 0.0), rtol=0, atol=1e-12)


def test_ideal_dynamic_case_has_the_ideal_servo_valve(compiled):
    model = compiled("A1_ideal_dynamic")
    result = model.simulate(t_end=1e-3, params={"active_control_start": 0.0})
    assert result.parameters["swash.J"] == pytest.approx(1e-4)          # J_ideal (11.6)
    assert result.parameters["swash.piston_mass"] == 0.0                # M_p,ideal (11.6)
    assert result.parameters["pump.piston_mass"] == 0.0
    # x_s = x_max u algebraically (sections 9, 10.3): 1e-15 m; the spool state stays at 0
    command = result["servo_valve.spool.command"]
    np.testing.assert_allclose(result["servo_valve.spool.position"],
                               np.clip(MAX_STROKE * command, -MAX_STROKE, MAX_STROKE),
                               rtol=0, atol=1e-15)
    assert np.all(result["servo_valve.spool.s"] == 0.0)
    assert np.max(np.abs(command)) > 0.4   # the square wave is in it


def test_ideal_kinematic_swash_angle_follows_the_triangle_exactly(compiled):
    model = compiled("A1_ideal_kinematic")
    assert "swash.plate.phi" not in model.state_names      # the swash dynamics are removed
    assert "load_sensing_controller.integral" not in model.state_names
    da, phase = 0.5 * DEG, 40 * DEG
    result = model.simulate(t_end=3e-3, params={"swash_oscillation_amplitude": "0.5 deg",
                                                "active_control_phase": "40 deg"})
    t, alpha = result.t, result["swash_plate.phi"]
    x = PISTONS * OMEGA * t + phase
    # section 10.3: alpha = alpha_bar + da (2/pi) asin(sin x): 1e-12 rad
    np.testing.assert_allclose(alpha, START_SWASH + da * 2 / math.pi * np.arcsin(np.sin(x)),
                               rtol=0, atol=1e-12)
    # the pistons see d alpha/dt = +-4 da f_r (sign of cos x), 1e-9 relative
    rate = result["pump.cylinder[0].chamber.swash_rate"]
    clear = np.abs(np.cos(x)) > 1e-6
    np.testing.assert_allclose(rate[clear], 4 * da * F_R * np.sign(np.cos(x[clear])), rtol=1e-9)
    # Delta alpha = 0 is the locked swash plate of the reference run
    locked = model.simulate(t_end=1e-3, params={"swash_oscillation_amplitude": 0.0})
    assert np.all(locked["swash_plate.phi"] == pytest.approx(START_SWASH, abs=1e-15))


def first_rising_phase(result):
    """Sweep statistic: psi recovered from the first upward zero of u_AC,
    N omega t_0 + psi = 2 pi (top level, so that it pickles to the workers)."""
    t, u_ac = result.t, result["active_control_gate.output"]
    k = int(np.flatnonzero((u_ac[:-1] < 0) & (u_ac[1:] >= 0))[0])
    crossing = t[k] - u_ac[k] * (t[k + 1] - t[k]) / (u_ac[k + 1] - u_ac[k])
    return 2 * math.pi - PISTONS * OMEGA * crossing


def test_phase_scan_runs_from_one_compiled_model_on_two_workers(compiled, monkeypatch):
    """A psi scan changes only the parameter vector: once A1_real is compiled, nothing is
    reduced again, neither in this process nor in the two sweep workers (forked, the
    Linux start method, so they inherit the patched module and the cache folder), and
    every case gets its own psi."""
    compiled("A1_real")

    def reduce_again(flat):
        raise AssertionError("the scan reduced the model again")
    monkeypatch.setattr(hydronet.model, "reduce_system", reduce_again)
    phases = [15 * DEG, 105 * DEG, 195 * DEG, 285 * DEG]
    cases = grid({"active_control_phase": phases, "active_control_start": [0.0]})
    runs = sweep(SEED / "A1_real.yaml", cases, statistic=first_rising_phase, backend="scipy",
                 workers=2, t_end=4.5e-3)
    assert all(run.success for run in runs), [run.error for run in runs if not run.success]
    assert [run.parameters["active_control_phase"] for run in runs] == phases
    # the crossing on the 10 us output grid, interpolated: 1e-3 rad of N theta
    recovered = np.mod([run.statistic for run in runs], 2 * math.pi)
    np.testing.assert_allclose(recovered, phases, rtol=0, atol=1e-3)


# ------------------------------------------------------------------ slow
@pytest.mark.slow
def test_ideal_kinematic_large_oscillation_increases_the_ripple(compiled):
    """AC-3, second clause: Delta alpha = 5 deg must increase the p_d ripple (prototype x7-15);
    AC-0 for the prescribed swash. 0.12 s each (hose settling + 2 revolutions)."""
    model = compiled("A1_ideal_kinematic")
    reference = figures_of_result(model.simulate(params={"swash_oscillation_amplitude": 0.0}))
    large = figures_of_result(model.simulate(params={"swash_oscillation_amplitude": "5 deg",
                                                     "active_control_phase": "90 deg"}))
    comparison = compare(large, reference)
    assert large.swash_lock.locked and large.swash_lock.sideband < 1e-3
    assert large.swash.half_peak_to_peak == pytest.approx(5 * DEG, rel=1e-3)
    assert comparison.peak_to_peak_reduction < -2.0   # at least 3x the locked-swash ptp
    # the locked-swash reference of section 13.5 step 4: 9.2 bar ptp +-40 %
    assert reference.pressure.peak_to_peak / BAR == pytest.approx(9.2, rel=0.4)


@pytest.mark.slow
def test_real_case_lock_and_asymmetry(compiled):
    """AC-0 and AC-2 on the default A1_real run (t_on 0.2 s, 0.5 s, U_AC = 0.5, psi = 0):
    u_AC and the swash oscillation at exactly order N; max upstroke slope < max destroke slope."""
    model = compiled("A1_real")
    on = figures_of_result(model.simulate())
    assert on.command_lock.locked and on.command_peak == pytest.approx(0.5, rel=1e-3)
    assert on.swash_lock.locked
    assert on.slopes.ratio < 1.0   # prototype 0.74-0.80 (paper Fig. 17)
