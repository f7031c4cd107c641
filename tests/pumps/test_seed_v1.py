"""Case V1 of PUMP_MODEL.md section 14 (circuits/seed/V1.yaml) and the piston
inertia the movable swash plate carries (A10, section 6).

1. The swash plate (pumps/SwashPlate) under a known torque step accelerates
   with J_eff = J + M_p sum g_i^2, where sum g_i^2 is computed here by hand
   from the piston kinematics of section 5 at every sampled instant.
2. V1 compiles and runs a few milliseconds with sane values (quick).
3. A long V1 run against the section 13.2 figures (slow).
"""
from pathlib import Path

import numpy as np
import pytest

import hydronet
from hydronet.analysis.ripple import ripple_metrics

ROOT = Path(__file__).resolve().parents[2]
V1 = ROOT / "circuits" / "seed" / "V1.yaml"

# section 11.2 / 11.5 values written out independently of the YAML defaults
PISTONS = 9
PITCH_RADIUS = 0.042
ECCENTRICITY = 0.006
BALL_PLANE_OFFSET = 0.010
PISTON_MASS = 0.12
PLATE_INERTIA = 0.008
BLOCK_SPRING_TORQUE = 2000 * ECCENTRICITY  # T_k = F_k e = 12 N m
STATIC_FRICTION = 30.0
MAX_SWASH = np.radians(17.92)
OMEGA = 2 * np.pi * 1500 / 60
REVOLUTION = 60 / 1500

TORQUE_STEP = """schema_version: 1
circuit: swash_plate_torque_step
components:
  swash: {type: pumps/SwashPlate, alpha0: 12.7 deg, tau_static: TAU_STATIC, tau_coulomb: TAU_COULOMB,
          viscous_friction: VISCOUS}
  actuator_torque: {type: mechanical/rotational/ConstantTorque, tau: 100}
nodes:
  plate: [swash.flange, actuator_torque.flange]
simulation: {t_end: 2e-3 s, method: BDF, rtol: 1e-9, atol: 1e-10, max_step: 1e-5 s, output_interval: 1e-4 s}
"""


def _piston_inertia_by_hand(t, alpha):
    """M_p sum_i g_i^2 with g_i = (R sin(theta_i) - e + a sin(alpha)) / cos(alpha)^2 (section 5),
    theta_i = omega t + 2 pi i / N - pi / 2, summed piston by piston."""
    total = np.zeros_like(alpha)
    for i in range(PISTONS):
        theta = OMEGA * t + 2 * np.pi * i / PISTONS - np.pi / 2
        lever = (PITCH_RADIUS * np.sin(theta) - ECCENTRICITY
                 + BALL_PLANE_OFFSET * np.sin(alpha)) / np.cos(alpha)**2
        total += PISTON_MASS * lever**2
    return total


def _torque_step(tmp_path, static, coulomb, viscous):
    text = (TORQUE_STEP.replace("TAU_STATIC", str(static)).replace("TAU_COULOMB", str(coulomb))
            .replace("VISCOUS", str(viscous)))
    path = tmp_path / "swash_plate_torque_step.yaml"
    path.write_text(text)
    return hydronet.load(path).compile(backend="scipy").simulate()


def test_piston_inertia_value_of_section_6():
    """M_p sum g^2 at 12.7 deg: 1.069e-3 kg m^2 by hand, the spec's ~1.05e-3 (its R-only estimate)."""
    alpha = np.radians(12.7)
    by_hand = _piston_inertia_by_hand(np.array([0.0]), np.array([alpha]))[0]
    # closed form for N >= 3 equally spaced pistons: sum sin = 0, sum sin^2 = N / 2
    closed = PISTON_MASS * PISTONS * (PITCH_RADIUS**2 / 2 + (ECCENTRICITY - BALL_PLANE_OFFSET
                                      * np.sin(alpha))**2) / np.cos(alpha)**4
    assert by_hand == pytest.approx(closed, rel=1e-12)
    assert by_hand == pytest.approx(1.05e-3, rel=0.03)  # section 6 quotes "about 1.05e-3"


def test_frictionless_plate_accelerates_with_J_eff(tmp_path):
    """No friction: J_eff d2alpha/dt2 = T + T_k at every sample (the loop is solved exactly), 1e-7."""
    result = _torque_step(tmp_path, 0, 0, 0)
    alpha = result["swash.plate.phi"]
    acceleration = result["swash.plate.a"]
    effective = PLATE_INERTIA + _piston_inertia_by_hand(result.t, alpha)
    expected = (100 + BLOCK_SPRING_TORQUE) / effective
    np.testing.assert_allclose(acceleration, expected, rtol=1e-7)
    # the pistons' share is not negligible: the plate alone would be 13 % faster
    assert (100 + BLOCK_SPRING_TORQUE) / PLATE_INERTIA > 1.12 * expected.max()
    # and the motion integrates it: alpha(t) - alpha0 ~ a t^2 / 2 (J_eff varies < 0.1 % over the run)
    assert alpha[-1] - alpha[0] == pytest.approx(expected[0] * result.t[-1]**2 / 2, rel=2e-3)


def test_breakaway_from_rest_with_J_eff(tmp_path):
    """Karnopp break-away from rest (section 7): J_eff a = T + T_k - T_s,max at t = 0, 1e-7."""
    result = _torque_step(tmp_path, STATIC_FRICTION, 20, 2)
    alpha0 = np.radians(12.7)
    effective = PLATE_INERTIA + _piston_inertia_by_hand(np.array([0.0]), np.array([alpha0]))[0]
    expected = (100 + BLOCK_SPRING_TORQUE - STATIC_FRICTION) / effective  # 9041.8 rad/s^2
    assert result["swash.plate.a"][0] == pytest.approx(expected, rel=1e-7)


@pytest.fixture(scope="module")
def v1():
    return hydronet.load(V1).compile(backend="scipy")


def test_v1_compiles_and_runs_briefly(v1):
    """5 ms of V1 (about 1/8 revolution): the run succeeds and the values stay physical."""
    assert len(v1.state_names) == 18  # section 0's 19 states without c_1M (plain pump)
    result = v1.simulate(t_end=5e-3)
    assert result.t[-1] == pytest.approx(5e-3)
    alpha = result["swash.plate.phi"]
    assert np.all(alpha > 0) and np.all(alpha < MAX_SWASH)
    for name in ("delivery_hose.p", "actuator.p", "pump.suction_cavity.p",
                 *(f"pump.cylinder[{i}].chamber.p" for i in range(PISTONS))):
        assert np.all(result[name] > 0), name
    # the hose stays near p_ref = 150 bar in the first 5 ms (LS regulation, section 10.1)
    assert np.all(np.abs(result["delivery_hose.p"] / 1e5 - 150) < 15)
    assert np.all(np.abs(result["command_saturation.output"]) <= 1)


@pytest.mark.slow
def test_v1_operating_point_of_section_13_2(v1):
    """0.2 s of V1 (LS settles in 0.15 s, section 10.5), read over the last 2 revolutions,
    against the section 13.2 V1 column with its tolerances: mean swash angle 12.68 deg +-0.15,
    mean p_d 150.0 bar +-0.5, p_d 6.2 bar ptp and 2.24 / 1.02 / 0.36 bar at f_r, 2 f_r, 3 f_r
    +-40 % with the fundamental dominant, swash vibration < 0.3 deg ptp, actuator 21.5 bar
    mean +-30 %. (A 0.3 s run gave 12.684 deg, 150.00 bar, 5.81 bar ptp, 2.238 / 1.010 /
    0.356 bar, 0.094 deg ptp, 23.0 bar.)"""
    result = v1.simulate(t_end=0.2)
    def metrics(name):
        return ripple_metrics(result.t, result[name], OMEGA, PISTONS, revolutions=2)
    alpha = metrics("swash.plate.phi")
    pressure = metrics("delivery_hose.p")
    actuator = metrics("actuator.p")
    assert np.degrees(alpha.mean) == pytest.approx(12.68, abs=0.15)
    assert np.degrees(alpha.peak_to_peak) < 0.3
    assert pressure.mean / 1e5 == pytest.approx(150.0, abs=0.5)
    assert pressure.peak_to_peak / 1e5 == pytest.approx(6.2, rel=0.4)
    harmonics = np.array(pressure.harmonic_amplitudes) / 1e5
    np.testing.assert_allclose(harmonics, [2.24, 1.02, 0.36], rtol=0.4)
    assert harmonics[0] > harmonics[1] > harmonics[2]
    assert actuator.mean / 1e5 == pytest.approx(21.5, rel=0.3)
    assert np.all(result["actuator.p"] > 0)
