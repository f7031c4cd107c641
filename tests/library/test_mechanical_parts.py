"""Mechanical parts (components/mechanical/rotational and translational) against
independent references: closed-form vibration solutions, the swash-plate lever
geometry and torques of ../shared/PUMP_MODEL.md section 6, conservation of
energy through the ideal levers, and static stop deflections F / k.
Tolerances are written beside each check.
"""
from pathlib import Path

import numpy as np
import pytest

import hydronet

EXAMPLES = Path(__file__).resolve().parents[2] / "circuits" / "examples"


def _compile(name, overrides=None):
    return hydronet.load(EXAMPLES / f"{name}.yaml", overrides=overrides).compile()


# ------------------------------------------------ rotational oscillator
J, STIFFNESS, DAMPING, PHI0 = 0.01, 1000.0, 0.2, 0.01     # kg m^2, N m/rad, N m s/rad, rad


@pytest.fixture(scope="module")
def oscillator():
    return _compile("mechanical_torsion_oscillator").simulate(output_interval=1e-5)


def test_torsion_oscillator_rings_at_the_damped_natural_frequency(oscillator):
    omega_n = np.sqrt(STIFFNESS / J)                          # 316.23 rad/s
    zeta = DAMPING / (2 * np.sqrt(STIFFNESS * J))             # 0.0316
    omega_d = omega_n * np.sqrt(1 - zeta ** 2)                # 316.07 rad/s
    t, phi = oscillator.t, oscillator["rotor.phi"]
    upward = np.flatnonzero((phi[:-1] < 0) & (phi[1:] >= 0))
    crossings = t[upward] - phi[upward] * (t[upward + 1] - t[upward]) / (phi[upward + 1] - phi[upward])
    assert len(crossings) >= 10
    period = np.mean(np.diff(crossings))
    assert abs(2 * np.pi / period - omega_d) <= 1e-6 * omega_d   # rtol 1e-9 run: 1e-6
    # The whole free response against the closed form of J phi'' + d phi' + c phi = 0
    # from phi(0) = PHI0, w(0) = 0: within 1e-5 of the initial angle.
    decay = zeta * omega_n                                       # 10 1/s
    exact = np.exp(-decay * t) * PHI0 * (np.cos(omega_d * t) + decay / omega_d * np.sin(omega_d * t))
    assert np.max(np.abs(phi - exact)) <= 1e-5 * PHI0
    # The angle sensor reports the rotor angle and loads nothing.
    np.testing.assert_array_equal(oscillator["sensor.angle"], phi)
    np.testing.assert_array_equal(oscillator["sensor.flange.tau"], 0.0)


# ------------------------------------------------------------ levers
R_ACT, ALPHA_MAX = 0.070, np.radians(17.92)                 # PUMP_MODEL.md section 11.5
F_S0, K_S = 500.0, 25e3                                      # N, N/m (bias spring)
CRANK_L, CRANK_K = 0.050, 1e4                                # m, N/m
ALPHA_MEAN, ALPHA_AMPLITUDE, DRIVE_HZ = 0.16, 0.14, 2.0      # rad, rad, Hz


@pytest.fixture(scope="module")
def lever_model():
    return _compile("mechanical_swash_levers")


@pytest.fixture(scope="module")
def levers(lever_model):
    return lever_model.simulate()


def test_prescribed_speed_gives_the_prescribed_swash_motion(levers):
    t = levers.t
    expected = ALPHA_MEAN + ALPHA_AMPLITUDE * np.sin(2 * np.pi * DRIVE_HZ * t)
    assert np.max(np.abs(levers["drive.phi"] - expected)) <= 1e-8   # rtol 1e-10 run


def test_lever_strokes_follow_the_geometry(levers):
    alpha = levers["drive.phi"]
    x_act = R_ACT * (np.tan(ALPHA_MAX) - np.tan(alpha))            # PUMP_MODEL.md section 6
    # (the rods start at s0 = 0, so their positions are the strokes)
    np.testing.assert_allclose(levers["actuator_lever.flange_translational.s"], x_act, rtol=0,
                               atol=1e-15)
    np.testing.assert_allclose(levers["rod_sensor.position"], x_act, rtol=0, atol=1e-15)
    np.testing.assert_allclose(levers["crank.flange_translational.s"], CRANK_L * np.sin(alpha),
                               rtol=0, atol=1e-15)
    # Spot values of section 11.5: 22.6 mm at alpha = 0, 6.87 mm at 12.7 deg.
    assert abs(R_ACT * np.tan(ALPHA_MAX) - 22.6e-3) < 0.05e-3
    assert abs(R_ACT * (np.tan(ALPHA_MAX) - np.tan(np.radians(12.7))) - 6.87e-3) < 0.01e-3


ROD_DAMPING = 200.0                                          # N s/m


def test_tangent_lever_passes_the_section_6_spring_torque(levers):
    """T_s = (F_s0 + k_s x_act) r_act / cos^2(alpha) from the bias spring, and the
    damper beside it reads dx_act/dt = -r_act (dalpha/dt) / cos^2(alpha) (section 6,
    by the chain rule through the lever kinematics): the torque on the plate is
    minus the torque acting on the lever at its rotational flange."""
    alpha, omega = levers["drive.phi"], levers["speed_signal.output"]
    x_act = R_ACT * (np.tan(ALPHA_MAX) - np.tan(alpha))
    x_act_rate = -R_ACT * omega / np.cos(alpha) ** 2
    np.testing.assert_allclose(levers["bias_spring.f_compression"], F_S0 + K_S * x_act, rtol=1e-12)
    np.testing.assert_allclose(levers["rod_damper.f"], ROD_DAMPING * x_act_rate, rtol=1e-9,
                               atol=1e-9)
    # The spring pushes the rod towards -x with F_s, the damper resists +x with d x_rate.
    rod_force = F_S0 + K_S * x_act + ROD_DAMPING * x_act_rate
    plate_torque = rod_force * R_ACT / np.cos(alpha) ** 2
    np.testing.assert_allclose(-levers["actuator_lever.flange_rotational.tau"], plate_torque,
                               rtol=1e-9)


@pytest.mark.parametrize("lever, rod", [("actuator_lever", "rod_sensor.position"),
                                        ("crank", "crank.flange_translational.s")])
def test_levers_are_lossless(levers, lever, rod):
    """Power in at the rotational flange plus power in at the translational flange
    is zero (virtual work), with the rod speed taken by central differences of the
    rod position (0.1 ms samples) and the plate speed from the speed signal."""
    t = levers.t
    dt = np.diff(t)
    assert np.allclose(dt, 1e-4)
    omega = levers["speed_signal.output"]
    x = levers[rod]
    x_dot = np.gradient(x, t, edge_order=2)
    power_rotational = levers[f"{lever}.flange_rotational.tau"] * omega
    power_translational = levers[f"{lever}.flange_translational.f"] * x_dot
    scale = np.max(np.abs(power_rotational))
    inner = slice(2, -2)
    # Central differences are exact to (dt w)^2 / 6 ~ 3e-7 relative here: 1e-5.
    assert np.max(np.abs(power_rotational + power_translational)[inner]) <= 1e-5 * scale


def test_work_of_the_drive_equals_the_energy_stored_and_dissipated(levers):
    """Integrated over the prescribed motion (trapezoid, 0.1 ms): the work put
    into each lever equals the change of its spring's energy, E = F0 c + k c^2 / 2
    for a preloaded spring compressed by c, k x^2 / 2 for the plain one, plus,
    on the actuator rod, the heat of the damper, the integral of f^2 / d."""
    t, omega = levers.t, levers["speed_signal.output"]

    def integral(power):
        return np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])

    c = levers["actuator_lever.flange_translational.s"]
    dissipated = integral(levers["rod_damper.f"] ** 2 / ROD_DAMPING)
    assert dissipated[-1] > 0.1                              # J
    bias = F_S0 * c + 0.5 * K_S * c ** 2 + dissipated
    x = levers["crank.flange_translational.s"]
    crank = 0.5 * CRANK_K * x ** 2
    for lever, energy in (("actuator_lever", bias), ("crank", crank)):
        balance = energy - energy[0]
        scale = np.max(np.abs(balance))
        assert scale > 0.5
        # Trapezoid error (dt^2 / 12) * integral |P''| is below 1e-6 of the scale: 1e-5.
        work = integral(levers[f"{lever}.flange_rotational.tau"] * omega)
        assert np.max(np.abs(work - balance)) <= 1e-5 * scale, lever


def test_preloaded_spring_lifts_off_past_its_free_length(lever_model):
    """Zero preload at 40 mm installed length with the seat at 50 mm: the spring
    is compressed by c = x_act - 10 mm; beyond its free length (c < 0) a resting
    spring carries nothing (lift_off = 1) and a fixed one pulls (lift_off = 0)."""
    common = {"bias_spring.preload": 0.0, "bias_spring.s_rel0": 0.040}
    for lift_off in (1.0, 0.0):
        result = lever_model.simulate(params={**common, "bias_spring.lift_off": lift_off},
                                      output_interval=1e-3)
        compression = result["actuator_lever.flange_translational.s"] - 0.010
        assert compression.min() < -1e-3 and compression.max() > 1e-3
        linear = K_S * compression
        expected = np.maximum(linear, 0.0) if lift_off else linear
        np.testing.assert_allclose(result["bias_spring.f_compression"], expected, rtol=1e-12,
                                   atol=1e-9)


# ----------------------------------------------------------- end stops
@pytest.fixture(scope="module")
def stop_model():
    return _compile("mechanical_end_stops")


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_end_stop_static_deflection_is_load_over_stiffness(stop_model, sign):
    force, k_slider, s_max = 500.0, 1e6, 0.010
    torque, k_plate, alpha_max = 100.0, 2e5, np.radians(17.92)
    result = stop_model.simulate(params={"push.f": sign * force, "turn.tau": sign * torque})
    # 0.3 s is 30 decay times of the slider (d / 2m = 100 1/s): settled to 1e-12.
    if sign > 0:
        expected_slider, expected_plate = s_max + force / k_slider, alpha_max + torque / k_plate
    else:
        expected_slider, expected_plate = -s_max - force / k_slider, -torque / k_plate
    assert abs(result["slider.s"][-1] - expected_slider) <= 1e-6 * force / k_slider
    assert abs(result["plate.phi"][-1] - expected_plate) <= 1e-6 * torque / k_plate
    # Stop force balances the load.
    assert abs(result["slider_stops.f"][-1] - sign * force) <= 1e-6 * force


def test_end_stop_is_force_free_inside_its_range(stop_model):
    """Before contact both bodies accelerate freely: the slider as s = (F / 2m) t^2
    until it reaches s_max at sqrt(2 m s_max / F) = 6.32 ms, the plate as
    phi = 0.1 rad + (T / 2J) t^2 until it reaches alpha_max at 5.83 ms."""
    result = stop_model.simulate(t_end=0.0055, max_step=1e-5)
    t = result.t
    np.testing.assert_allclose(result["slider.s"], 250.0 * t ** 2, rtol=0, atol=1e-12)
    np.testing.assert_allclose(result["plate.phi"], 0.1 + 6250.0 * t ** 2, rtol=0, atol=1e-11)
    np.testing.assert_array_equal(result["slider_stops.f"], 0.0)
    np.testing.assert_array_equal(result["plate_stops.tau"], 0.0)


# ------------------------------------------------ prescribed motion
@pytest.fixture(scope="module")
def excitation():
    return _compile("mechanical_base_excitation").simulate()


@pytest.mark.parametrize("body, inertia, stiffness, damping, amplitude, frequency", [
    ("body.s", 1.0, 1e4, 40.0, 1e-3, 5.0),
    ("rotor.phi", 0.01, 100.0, 0.4, 0.02, 10.0),
])
def test_base_excitation_steady_amplitude(excitation, body, inertia, stiffness, damping,
                                          amplitude, frequency):
    """Spring to a prescribed base, damper to ground: |X/Y| = k / |k - m w^2 + i d w|."""
    omega = 2 * np.pi * frequency
    ratio = stiffness / np.hypot(stiffness - inertia * omega ** 2, damping * omega)
    last_period = excitation.t >= excitation.t[-1] - 1.0 / frequency - 1e-9
    response = excitation[body][last_period]
    measured = 0.5 * (response.max() - response.min())
    # Transients have decayed to exp(-20 * 1.1) = 3e-10; sampling at 0.1 ms
    # misses a peak by at most (w dt)^2 / 2 = 2e-5: 1e-4.
    assert abs(measured / amplitude - ratio) <= 1e-4 * ratio


def test_prescribed_position_and_angle_follow_their_signals(excitation):
    t = excitation.t
    np.testing.assert_allclose(excitation["base.flange.s"], 1e-3 * np.sin(2 * np.pi * 5 * t),
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(excitation["shaft_end.flange.phi"],
                               0.02 * np.sin(2 * np.pi * 10 * t), rtol=0, atol=1e-15)


def test_prescribed_speed_drags_a_mass_through_a_damper():
    result = _compile("mechanical_speed_drive").simulate()
    t = result.t
    np.testing.assert_allclose(result["belt.s"], 0.5 * t, rtol=0, atol=1e-9)
    # v = V (1 - exp(-d t / m)), d / m = 4 1/s; rtol 1e-9 run: 1e-7 m/s.
    np.testing.assert_allclose(result["slider.v"], 0.5 * (1 - np.exp(-4.0 * t)), rtol=0, atol=1e-7)
