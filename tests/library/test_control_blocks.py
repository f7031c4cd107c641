"""The signal blocks of components/control/ against closed forms and hand
calculations (PUMP_MODEL.md section 10). Each test simulates one example
circuit from circuits/examples/control_*.yaml; the reference is written out
here, and every tolerance is stated next to its assertion."""
from functools import lru_cache
from math import atan, exp, pi, sqrt, tanh
from pathlib import Path

import numpy as np
import pytest

import hydronet

EXAMPLES = Path(__file__).resolve().parents[2] / "circuits" / "examples"


@lru_cache(maxsize=None)
def compiled(name):
    return hydronet.load(EXAMPLES / f"{name}.yaml").compile()


@lru_cache(maxsize=None)
def simulated(name):
    return compiled(name).simulate()


def crossings(t, y, level=0.0, rising=True):
    """Times where y crosses level (upwards or downwards), by linear interpolation."""
    d = np.asarray(y) - level
    if rising:
        k = np.flatnonzero((d[:-1] < 0) & (d[1:] >= 0))
    else:
        k = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0))
    return t[k] - d[k] * (t[k + 1] - t[k]) / (d[k + 1] - d[k])


# ------------------------------------------------------------------ sources
def test_square_wave_period_phase_and_plateau():
    result = simulated("control_square_wave")
    t, y = result.t, result["wave.output"]
    frequency, phase, amplitude, offset, smoothing = 50.0, pi / 6, 2.0, 0.5, 0.05
    rising = crossings(t, y, offset, rising=True)
    falling = crossings(t, y, offset, rising=False)
    # Hand calculation: tanh(sin(x)/eps) changes sign with sin(x), x = 2 pi f t + phase,
    # rising where x = 2 k pi, falling where x = (2 k + 1) pi.
    k = np.round(rising * frequency + phase / (2 * pi))
    expected_rising = (k - phase / (2 * pi)) / frequency
    j = np.round(falling * frequency + phase / (2 * pi) - 0.5)
    expected_falling = (j + 0.5 - phase / (2 * pi)) / frequency
    assert len(rising) == 3 and len(falling) == 3  # 60 ms of a 20 ms period
    # 1e-8 s: linear interpolation on a 5 us grid across a transition that is
    # linear to third order (tanh is odd); 5e-7 of the period.
    assert np.max(np.abs(rising - expected_rising)) < 1e-8
    assert np.max(np.abs(falling - expected_falling)) < 1e-8
    assert np.allclose(np.diff(rising), 1 / frequency, rtol=0, atol=1e-8)
    # First rising crossing: x = 2 pi at t = (1 - 1/12)/50 = 18.33 ms.
    assert rising[0] == pytest.approx(11 / 12 / 50, abs=1e-8)
    # The plateau at the crest (sin x = 1) is offset + A tanh(1/eps).
    crest_time = (1 + 0.25 - phase / (2 * pi)) / frequency
    crest = np.interp(crest_time, t, y)
    assert crest == pytest.approx(offset + amplitude * tanh(1 / smoothing), abs=1e-12)
    assert np.max(y) <= offset + amplitude and np.min(y) >= offset - amplitude


def test_shaft_synchronous_square_wave_runs_at_the_ripple_frequency():
    """Section 10.2: u_AC = U tanh(sin(N theta + psi)/eps), theta = omega t; with 9 pistons
    at 1500 r/min it is locked to f_r = N n / 60 = 225 Hz (seed Eq. 18)."""
    result = simulated("control_square_wave")
    t, y = result.t, result["active_command.output"]
    omega = 1500 * 2 * pi / 60
    pistons, psi, amplitude = 9, pi / 4, 0.5
    f_r = pistons * 1500 / 60
    assert f_r == 225.0
    rising = crossings(t, y, 0.0, rising=True)
    # Rising where N omega t + psi = 2 k pi.
    k = np.round((pistons * omega * rising + psi) / (2 * pi))
    expected = (2 * pi * k - psi) / (pistons * omega)
    assert len(rising) == 13  # 60 ms at 225 Hz
    # 1e-7 s tolerance (2e-5 of the 4.44 ms period): interpolation on a 5 us grid
    assert np.max(np.abs(rising - expected)) < 1e-7
    period = np.mean(np.diff(rising))
    assert period == pytest.approx(1 / f_r, rel=1e-6)  # the crossing tolerance over 12 periods
    assert np.max(np.abs(y)) == pytest.approx(amplitude * tanh(1 / 0.05), rel=1e-6)


def test_algebraic_blocks_against_hand_calculation():
    result = simulated("control_blocks")
    t = result.t
    a = 0.2 + 1.5 * np.sin(2 * pi * 3 * t)
    b = 0.7
    # Pure arithmetic on the same double-precision inputs: 1e-12 absolute.
    assert np.allclose(result["gain.output"], 2.5 * a, rtol=0, atol=1e-12)
    assert np.allclose(result["weighted_sum.output"], a - 3 * b, rtol=0, atol=1e-12)
    assert np.allclose(result["error.output"], a - b, rtol=0, atol=1e-12)
    assert np.allclose(result["product.output"], a * b, rtol=0, atol=1e-12)
    limited = result["limiter.output"]
    assert np.allclose(limited, np.clip(a * b, -0.5, 1.0), rtol=0, atol=1e-12)
    # Both limits are active somewhere in the run.
    assert np.any(limited == 1.0) and np.any(limited == -0.5)


# --------------------------------------------------------------- dynamics
def test_first_order_lag_step_response():
    result = simulated("control_first_order")
    t, y = result.t, result["lag.output"]
    gain, height, tau, t0 = 1.5, 2.0, 0.2, 0.1
    expected = np.where(t >= t0, gain * height * (1 - np.exp(-(t - t0) / tau)), 0.0)
    # rtol 1e-8 of the solver; 1e-6 absolute on a final value of 3 leaves room for
    # the step being resolved by step-size control (no event handling).
    assert np.max(np.abs(y - expected)) < 1e-6
    # One time constant after the step: 63.2 % of the final value.
    assert np.interp(t0 + tau, t, y) == pytest.approx(3 * (1 - exp(-1)), abs=1e-6)
    assert y[-1] == pytest.approx(3 * (1 - exp(-7)), abs=1e-6)  # 7 time constants at 1.5 s
    assert np.all(y[t < t0] == 0.0)


def test_pi_response_to_a_ramp_and_to_a_step():
    result = simulated("control_pi")
    t = result.t
    kp, ki = 2.0, 5.0
    # Ramp e = a t (a = 0.5 for 1 s, then held): u = kp a t + ki a t^2 / 2, and after the
    # ramp u = kp h + ki (h d / 2 + h (t - d)) with h = 0.5, d = 1 s.
    a, h, d = 0.5, 0.5, 1.0
    expected = np.where(t <= d, kp * a * t + ki * a * t**2 / 2,
                        kp * h + ki * (h * d / 2 + h * (t - d)))
    # 1e-7 absolute on outputs of order 1 (rtol 1e-9 of the solver, kink at t = d).
    assert np.max(np.abs(result["pi_ramp.output"] - expected)) < 1e-7
    # Step e = 0.3 from t = 0: u = kp 0.3 + ki 0.3 t.
    expected_step = kp * 0.3 + ki * 0.3 * t
    assert np.max(np.abs(result["pi_step.output"] - expected_step)) < 1e-9
    # The integrals themselves: a t^2 / 2 during the ramp, 0.3 t for the step.
    ramp = t <= d
    assert np.allclose(result["pi_ramp.integral"][ramp], a * t[ramp] ** 2 / 2, rtol=0, atol=1e-8)


@pytest.mark.parametrize("sign", [+1, -1], ids=["upper_limit", "lower_limit"])
def test_pi_anti_windup_recovery_time(sign):
    """Hand calculation in circuits/examples/control_anti_windup.yaml: error +E = 1 until
    t1 = 1 s, then -0.5 (mirrored for the lower limit). K_P = 0.5, K_I = 2, limits +-1.
    The output hits the limit when 0.5 + 2 I = 1, at I = 0.25 (t = 0.25 s), and the integral
    freezes there. After t1: u = 0.5 (-0.5) + 2 (0.25 - 0.5 (t - t1)) = 0.25 - (t - t1),
    zero 0.25 s after t1. Without anti-windup I(t1) = 1 and the zero would come at
    t1 + 1.75 s."""
    params = {"error.offset": sign * 1.0, "error.height": sign * -1.5}
    result = compiled("control_anti_windup").simulate(params=params)
    t, u, integral = result.t, sign * result["controller.output"], sign * result["controller.integral"]
    kp, ki, t1 = 0.5, 2.0, 1.0
    # Saturation is reached at t = (1 - kp) / ki = 0.25 s ...
    reach = crossings(t, u, 1.0 - 1e-9, rising=True)[0]
    assert reach == pytest.approx((1 - kp) / ki, abs=1e-4)  # 1e-4 s: the 5 ms max_step grid
    # ... and the integral stays frozen at 0.25 (not 1.0) until the error reverses.
    frozen = (t > 0.3) & (t < t1)
    assert np.allclose(integral[frozen], 0.25, rtol=0, atol=1e-6)
    assert np.all(u[frozen] == 1.0)
    # Recovery: the output leaves the limit at once and crosses zero 0.25 s after t1.
    zero = crossings(t[t > t1], u[t > t1], 0.0, rising=False)[0]
    recovery = zero - t1
    assert recovery == pytest.approx(0.25, abs=1e-4)  # 1e-4 s on a hand value of 0.25 s
    windup_recovery = (ki * 1.0 * t1 - kp * 0.5) / (ki * 0.5)
    assert windup_recovery == pytest.approx(1.75)
    after = (t > t1 + 0.01) & (t < t1 + 0.5)
    assert np.allclose(u[after], 0.25 - (t[after] - t1), rtol=0, atol=1e-6)


def test_pid_ramp_response_with_filtered_derivative():
    result = simulated("control_pid")
    t, u = result.t, result["controller.output"]
    a, kp, ki, kd, tf = 3.0, 1.5, 4.0, 0.2, 0.01
    expected = kp * a * t + ki * a * t**2 / 2 + kd * a * (1 - np.exp(-t / tf))
    # 1e-6 absolute on outputs up to 10 (rtol 1e-9 of the solver).
    assert np.max(np.abs(u - expected)) < 1e-6
    # After 10 filter time constants the derivative term is kd a = 0.6.
    assert result["controller.derivative"][-1] == pytest.approx(kd * a, abs=1e-6)


def test_band_pass_gain_and_phase():
    """H(s) = (w/Q) s / (s^2 + (w/Q) s + w^2): gain 1, phase 0 at f_c; at f_c/2,
    |H| = 1 / sqrt(1 + Q^2 (1/2 - 2)^2) and phase atan(Q (f_c/f - f/f_c))."""
    result = simulated("control_band_pass")
    t = result.t
    f_c, q = 225.0, 2.0
    for name, f in [("filter_centre", 225.0), ("filter_below", 112.5)]:
        # Steady state from 40 ms (transients down by exp(-pi f_c 0.04 / Q) = 7e-7);
        # least-squares fit of a sine and a cosine at the input frequency.
        window = t >= 0.04
        tt, y = t[window], result[f"{name}.output"][window]
        basis = np.column_stack([np.sin(2 * pi * f * tt), np.cos(2 * pi * f * tt)])
        (s_coef, c_coef), *_ = np.linalg.lstsq(basis, y, rcond=None)
        gain, phase = np.hypot(s_coef, c_coef), np.arctan2(c_coef, s_coef)
        ratio = f / f_c
        expected_gain = 1 / sqrt(1 + q**2 * (ratio - 1 / ratio) ** 2)
        expected_phase = atan(q * (1 / ratio - ratio))
        # 1e-5 on the gain and 1e-5 rad on the phase: solver rtol 1e-9 with a 0.1 ms
        # max_step, residual transient < 1e-6.
        assert gain == pytest.approx(expected_gain, abs=1e-5), name
        assert phase == pytest.approx(expected_phase, abs=1e-5), name
    assert expected_gain == pytest.approx(0.3162, abs=1e-4)


# ------------------------------------------------------------ running mean
def test_running_mean_over_one_period_of_a_sine_is_its_offset():
    result = simulated("control_running_mean")
    t, mean = result.t, result["period_mean.output"]
    window, omega = 0.1, 2 * pi * 10
    # Exact running mean of 1 + 0.5 sin(w t), continued by 1 before t = 0:
    # t < T: 1 + 0.5 (1 - cos w t)/(w T); t >= T: 1 (a whole period).
    exact = np.where(t < window, 1 + 0.5 * (1 - np.cos(omega * t)) / (omega * window), 1.0)
    late = t >= 3 * window
    # Pade [8/8] error at f T = 1 is 7.1e-7 of the amplitude 0.5 (component doc): 1e-6.
    assert np.max(np.abs(mean[late] - exact[late])) < 1e-6
    # During the start transient (the input has a kink at t = 0, which the Pade filter
    # smears over about 3 T) the error stays below 1 % of the sine amplitude.
    assert np.max(np.abs(mean - exact)) < 5e-3


def test_running_mean_over_half_a_period_of_a_sine():
    result = simulated("control_running_mean")
    t, mean = result.t, result["half_period_mean.output"]
    window, omega = 0.05, 2 * pi * 10
    exact = np.where(t < window, 1 + 0.5 * (1 - np.cos(omega * t)) / (omega * window),
                     1 + 0.5 * (np.cos(omega * (t - window)) - np.cos(omega * t))
                     / (omega * window))
    late = t >= 4 * window  # start transient down by exp(-5.68 * 4) = 1.3e-10
    # Pade error at f T = 1/2 is 1.7e-11 of the amplitude; 1e-8 covers the solver.
    assert np.max(np.abs(mean[late] - exact[late])) < 1e-8
    # The half-period mean swings by 2/pi of the amplitude: 0.5 * 2/pi about 1.
    assert np.max(mean[late]) == pytest.approx(1 + 0.5 * 2 / pi, abs=1e-4)


def test_running_mean_of_a_ramp_lags_by_half_the_window():
    result = simulated("control_running_mean")
    t, mean = result.t, result["ramp_mean.output"]
    slope, window = 2.0, 0.2
    exact = np.where(t < window, slope * t**2 / (2 * window), slope * (t - window / 2))
    late = t >= 4 * window
    # A ramp is followed exactly once the transient (exp(-5.68 t / T)) has decayed:
    # 1e-8 absolute on values of order 1.
    assert np.max(np.abs(mean[late] - exact[late])) < 1e-8
    assert np.max(np.abs(mean - exact)) < 5e-3  # start transient, 2.5 % of slope * window


# --------------------------------------------------------- load sensing
def test_load_sensing_controller_clips_and_unwinds_as_section_10_1():
    """Section 10.1 with the gains of 11.6: e = +20 bar until 5 s, then -10 bar.
    Command 0.015 + 0.3 t until K_I I = 1 at t = 3.33 s, then 1.015 (frozen);
    after 5 s: -0.0075 + 1 - 0.15 (t - 5), zero at t = 5 + 0.9925 / 0.15."""
    result = simulated("control_load_sensing")
    t, command = result.t, result["controller.command"]
    kp, ki, e1, e2, t1 = 7.5e-9, 1.5e-7, 2e6, -1e6, 5.0
    t_clip = 1 / (ki * e1)
    assert t_clip == pytest.approx(10 / 3)
    expected = np.where(t < t_clip, kp * e1 + ki * e1 * t,
                        np.where(t < t1, kp * e1 + 1, kp * e2 + 1 + ki * e2 * (t - t1)))
    # 1e-6 on a command of order 1 (rtol 1e-9; the switch points are found by
    # step-size control with a 20 ms max_step).
    assert np.max(np.abs(command - expected)) < 1e-6
    frozen = (t > 3.5) & (t < t1)
    assert np.allclose(result["controller.integral"][frozen], 1 / ki, rtol=1e-9)
    zero = crossings(t, command, 0.0, rising=False)[0]
    assert zero - t1 == pytest.approx((1 + kp * e2) / (-ki * e2), abs=1e-5)
    assert zero - t1 == pytest.approx(6.6167, abs=1e-4)


# ------------------------------------------------- ideal-kinematic swash angle
TRIANGLE_CIRCUIT = """
schema_version: 1
circuit: control_triangle_wave
components:
  wave: {type: control/ShaftSynchronousTriangleWave, amplitude: 0.35 deg, offset: 12.7 deg,
         phase: 30 deg, shaft_speed: 1500 rpm, harmonic_order: 9}
  drive: {type: mechanical/rotational/PrescribedAngle}
  damper: {type: mechanical/rotational/Damper, d: 2.0}
  ground: {type: mechanical/rotational/Fixed}
nodes:
  signal: [wave.output, drive.angle]
  plate: [drive.flange, damper.flange_b]
  frame: [damper.flange_a, ground.flange]
simulation: {t_end: 0.02 s, max_step: 1e-4 s, output_interval: 5e-6 s}
"""


def test_shaft_synchronous_triangle_wave_and_its_exact_slope(tmp_path):
    """Section 10.3: alpha = alpha_bar + d_alpha (2/pi) asin(sin(N theta + psi)),
    theta = omega t, with d alpha/dt = +-4 d_alpha f_r. Driving a PrescribedAngle
    makes hydronet differentiate the block (index reduction); a damper on that
    flange turns the slope into a torque d * d alpha/dt."""
    path = tmp_path / "control_triangle_wave.yaml"
    path.write_text(TRIANGLE_CIRCUIT)
    result = hydronet.load(path).compile().simulate()
    t, alpha = result.t, result["wave.output"]
    omega, pistons, psi = 1500 * 2 * pi / 60, 9, pi / 6
    mean, half_height, damping = 12.7 * pi / 180, 0.35 * pi / 180, 2.0
    f_r = pistons * 1500 / 60
    x = pistons * omega * t + psi
    # Closed form of the spec, away from the corners where asin(sin x) loses
    # digits: 1e-12 rad absolute (double rounding of angles of order 0.2 rad).
    exact = mean + half_height * 2 / pi * np.arcsin(np.sin(x))
    assert np.max(np.abs(alpha - exact)) < 1e-12
    assert result["drive.flange.phi"] == pytest.approx(alpha, abs=1e-15)
    # Peaks and troughs at mean +- half_height: the 5 us grid passes within
    # 2.5 us of a corner, so within slope * 2.5e-6 s = 1.4e-5 rad of it.
    assert alpha.max() == pytest.approx(mean + half_height, abs=1.5e-5)
    assert alpha.min() == pytest.approx(mean - half_height, abs=1.5e-5)
    # The slope, through the damper torque: exactly +-4 d_alpha f_r, the sign of
    # cos x (rising where cos x > 0), to 1e-9 relative away from the corners.
    slope = 4 * half_height * f_r
    torque = result["damper.tau"]
    clear = np.abs(np.cos(x)) > 1e-6
    assert torque[clear] == pytest.approx(damping * slope * np.sign(np.cos(x[clear])), rel=1e-9)
    # Rising through the mean where N theta + psi = 2 k pi.
    rising = crossings(t, alpha, mean, rising=True)
    k = np.round((pistons * omega * rising + psi) / (2 * pi))
    assert len(rising) == 4  # 20 ms at 225 Hz, the first upward crossing at 3.70 ms
    # 1e-9 s: linear interpolation on a straight flank is exact up to rounding
    assert np.max(np.abs(rising - (2 * pi * k - psi) / (pistons * omega))) < 1e-9
