"""Tests of hydronet.analysis.active_control against constructed signals.

Every signal here has its answer known by construction: a triangle with
chosen upstroke and destroke slopes, sines of known order, amplitude and
phase, a square wave whose fundamental is computed by quadrature, means and
flows chosen in advance. Every tolerance is stated next to its check, with
the reason.
"""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from hydronet.analysis.active_control import (
    REFERENCE_DENSITY,
    active_control_statistic,
    best_phase,
    compare,
    order_lock,
    phase_shift,
    run_figures,
    swash_slopes,
)
from hydronet.analysis.ripple import ripple_metrics
from hydronet.results import Result

PISTONS = 9
SHAFT_SPEED = 2 * math.pi * 1500 / 60     # rad/s: 1500 r/min, f_r = 225 Hz
PERIOD = 2 * math.pi / SHAFT_SPEED        # 0.04 s per revolution
F_R = PISTONS * SHAFT_SPEED / (2 * math.pi)
BAR = 1e5
DEG = math.pi / 180
LITRE_PER_MINUTE = 1e-3 / 60


def time_grid(revolutions=3, step=1e-5, jitter=0.0, seed=0):
    """Solver-like output grid over whole revolutions; jitter makes it non-uniform."""
    t = np.arange(0.0, revolutions * PERIOD + 0.5 * step, step)
    if jitter:
        rng = np.random.default_rng(seed)
        t[1:-1] += rng.uniform(-jitter, jitter, t.size - 2) * step
    return t


def asymmetric_triangle(t, mean, height, upstroke_slope, destroke_slope):
    """Periodic at f_r: rises at upstroke_slope, falls at destroke_slope, ptp = height.

    Rise time height/up + fall time height/down must be one period 1/f_r, so
    the height follows from the slopes: height = 1 / (f_r (1/up + 1/down)).
    """
    rise = height / upstroke_slope
    phase = np.mod(t, 1 / F_R)
    going_up = phase < rise
    values = np.where(going_up, phase * upstroke_slope,
                      height - (phase - rise) * destroke_slope)
    return mean - height / 2 + values


# ------------------------------------------------------------------ AC-2 slopes
@pytest.mark.parametrize("jitter", [0.0, 0.3], ids=["uniform", "non_uniform"])
def test_swash_slopes_of_an_asymmetric_triangle(jitter):
    up, down = 600 * DEG, 900 * DEG                       # rad/s, ratio 2/3
    height = 1 / (F_R * (1 / up + 1 / down))              # 1.6 deg peak to peak
    t = time_grid(jitter=jitter)
    alpha = asymmetric_triangle(t, 12.7 * DEG, height, up, down)
    slopes = swash_slopes(t, alpha, SHAFT_SPEED, revolutions=2)
    # The 3-point gradient is exact on straight segments (second-order formula,
    # also on a non-uniform grid); rounding of angle differences of ~1e-7 rad
    # at 1e-16 relative gives ~1e-9 relative: 1e-7 relative tolerance.
    assert slopes.max_upstroke_slope == pytest.approx(up, rel=1e-7)
    assert slopes.max_destroke_slope == pytest.approx(down, rel=1e-7)
    assert slopes.ratio == pytest.approx(2 / 3, rel=1e-7)
    assert slopes.window.revolutions == 2


def test_swash_slopes_of_a_symmetric_triangle_give_ratio_one():
    # Ideal-kinematic triangle of section 10.3: alpha = a + da (2/pi) asin(sin(N theta + psi)),
    # |d alpha / dt| = 4 da f_r on both flanks.
    t = time_grid()
    da = 0.35 * DEG
    alpha = 12.7 * DEG + da * 2 / math.pi * np.arcsin(np.sin(PISTONS * SHAFT_SPEED * t + 0.4))
    slopes = swash_slopes(t, alpha, SHAFT_SPEED)
    # asin(sin x) loses precision only within ~1e-8 rad of its corners, far
    # below the 1e-5 s grid; 1e-6 relative covers the float rounding of asin.
    assert slopes.max_upstroke_slope == pytest.approx(4 * da * F_R, rel=1e-6)
    assert slopes.max_destroke_slope == pytest.approx(4 * da * F_R, rel=1e-6)
    assert slopes.ratio == pytest.approx(1.0, rel=1e-6)


def test_swash_slopes_of_a_rising_ramp_have_no_destroke():
    t = time_grid()
    slopes = swash_slopes(t, 0.2 + 0.5 * t, SHAFT_SPEED)
    assert slopes.max_upstroke_slope == pytest.approx(0.5, rel=1e-9)
    assert slopes.max_destroke_slope == 0.0
    with pytest.raises(ValueError, match="never decreases"):
        _ = slopes.ratio


# ------------------------------------------------------------------ AC-0 lock
def test_order_lock_of_a_sine_at_the_pump_fundamental():
    t = time_grid()
    u = 0.5 * np.sin(PISTONS * SHAFT_SPEED * t + 1.0)
    lock = order_lock(t, u, SHAFT_SPEED, PISTONS)
    assert lock.locked and lock.dominant_order == PISTONS
    assert lock.frequency == pytest.approx(225.0, rel=1e-12)
    # linear resampling of a 225 Hz sine at 2048 points per revolution (228 per
    # period): amplitude error ~ (2 pi / 228)^2 / 12 = 6e-5 relative; 2e-4 allowed.
    assert lock.amplitude == pytest.approx(0.5, rel=2e-4)
    # shaft-locked content does not leak: neighbours below 1e-6 of the order-N line
    assert lock.sideband < 1e-6


def test_order_lock_of_a_sine_off_the_shaft_order_is_not_locked():
    t = time_grid()
    u = 0.5 * np.sin(2 * math.pi * 1.1 * F_R * t)   # 247.5 Hz = order 9.9
    lock = order_lock(t, u, SHAFT_SPEED, PISTONS)
    assert lock.dominant_order == 10 and not lock.locked


def test_order_lock_sees_the_oscillation_through_a_drifting_mean():
    """After switch-on the swash mean still drifts: a ramp of 3 deg over the 2-revolution
    window beside a 0.2 deg oscillation at f_r. A ramp leaks H / (pi m) into FFT bin m, so
    order 1 (bin 2) gets 0.48 deg and dominates; with the line through the revolution
    means removed (exact for a ramp: the sine averages to 0 over a revolution), order N does."""
    t = time_grid()
    oscillation = 0.2 * DEG * np.sin(PISTONS * SHAFT_SPEED * t + 0.5)
    alpha = 12.7 * DEG - 3.0 * DEG * t / (2 * PERIOD) + oscillation
    assert order_lock(t, alpha, SHAFT_SPEED, PISTONS, detrend=False).dominant_order == 1
    lock = order_lock(t, alpha, SHAFT_SPEED, PISTONS)
    assert lock.locked
    # the ramp is removed exactly; 2e-4 relative for the linear resampling
    assert lock.amplitude == pytest.approx(0.2 * DEG, rel=2e-4)
    assert lock.sideband < 1e-6


def test_order_lock_of_the_square_wave_command_and_its_amplitude():
    """u_AC = U tanh(sin(N theta + psi)/eps), section 10.2 with eps = 0.05."""
    t = time_grid(step=2e-6)
    amplitude, epsilon, psi = 0.5, 0.05, 75 * DEG
    u = amplitude * np.tanh(np.sin(PISTONS * SHAFT_SPEED * t + psi) / epsilon)
    lock = order_lock(t, u, SHAFT_SPEED, PISTONS)
    # Independent reference: the Fourier sine coefficient by adaptive quadrature,
    # (1/pi) int_0^2pi tanh(sin x / eps) sin x dx  (-> 4/pi as eps -> 0).
    coefficient = quad(lambda x: math.tanh(math.sin(x) / epsilon) * math.sin(x), 0, 2 * math.pi,
                       limit=200, points=[math.pi])[0] / math.pi
    assert coefficient == pytest.approx(4 / math.pi, rel=0.01)
    assert lock.locked
    # 2e-3 relative: linear resampling (2048 points per revolution) rounds the
    # 0.1 rad wide transitions of the square wave.
    assert lock.amplitude == pytest.approx(amplitude * coefficient, rel=2e-3)
    assert lock.sideband < 1e-6


# ------------------------------------------------------------------ phase conversion
def test_phase_shift_of_a_sine_with_known_phase():
    t = time_grid()
    psi_p1 = 70 * DEG
    pressure = 150 * BAR + 3 * BAR * np.sin(PISTONS * SHAFT_SPEED * t + psi_p1)
    measured = ripple_metrics(t, pressure, SHAFT_SPEED, PISTONS).fundamental_phase
    # phase of an exactly shaft-locked sine: 1e-6 rad (linear resampling)
    assert measured == pytest.approx(psi_p1, abs=1e-6)
    assert phase_shift(30 * DEG, measured) == pytest.approx(320 * DEG, abs=1e-6)
    assert phase_shift(np.array([70, 250]) * DEG, psi_p1) == pytest.approx([0, math.pi], abs=1e-12)
    # phi_p = 0: the destroke command u_AC > 0 coincides with the positive
    # half-wave of the pressure fundamental (section 10.2)
    assert phase_shift(psi_p1, psi_p1) == 0.0
    u = np.tanh(np.sin(PISTONS * SHAFT_SPEED * t + psi_p1) / 0.05)
    fluctuation = pressure - 150 * BAR
    clear = np.abs(fluctuation) > 0.1 * BAR
    assert np.all(np.sign(u[clear]) == np.sign(fluctuation[clear]))


# ------------------------------------------------------------------ one run and a comparison
def _run(t, pressure, swash, flow, command=None, phase=None):
    return run_figures(t, pressure, swash, SHAFT_SPEED, PISTONS, command=command,
                       pump_flow=flow, phase=phase, amplitude=None if phase is None else 0.5)


def _brute_peak_to_peak(function):
    theta = np.linspace(0, 2 * math.pi, 2_000_001)
    values = function(theta)
    return values.max() - values.min()


def test_compare_a_controlled_run_with_its_reference():
    t = time_grid()
    theta = SHAFT_SPEED * t
    psi_p1, psi = 0.7, 200 * DEG
    def p_off(x):
        return 150 * BAR + 3 * BAR * np.sin(PISTONS * x + psi_p1)
    def p_on(x):
        return 147 * BAR + 1.2 * BAR * np.sin(PISTONS * x + 0.2) + 0.5 * BAR * np.sin(2 * PISTONS * x)
    swash_off = 12.7 * DEG + 0.047 * DEG * np.sin(2 * PISTONS * theta)
    up, down = 600 * DEG, 900 * DEG
    height = 1 / (F_R * (1 / up + 1 / down))
    swash_on = asymmetric_triangle(t, 13.2 * DEG, height, up, down)
    flow_off = 83.7 * LITRE_PER_MINUTE * (1 + 0.05 * np.sin(PISTONS * theta))
    flow_on = 95.0 * LITRE_PER_MINUTE * (1 + 0.05 * np.sin(PISTONS * theta))
    command = 0.5 * np.tanh(np.sin(PISTONS * theta + psi) / 0.05)
    off = _run(t, p_off(theta), swash_off, flow_off)
    on = _run(t, p_on(theta), swash_on, flow_on, command=command, phase=psi)
    result = compare(on, off)

    # fundamentals 1.2 and 3 bar by construction; 2e-4 relative (linear resampling)
    assert result.fundamental_reduction == pytest.approx(1 - 1.2 / 3, abs=2e-4)
    # ptp by brute force on 2e6 points of the formulas; the 1e-5 s record
    # misses a peak by at most (pi 450 Hz 1e-5 s)^2 / 2 = 1e-4 of the amplitude
    expected = 1 - _brute_peak_to_peak(p_on) / _brute_peak_to_peak(p_off)
    assert result.peak_to_peak_reduction == pytest.approx(expected, abs=3e-4)
    assert result.mean_pressure_change == pytest.approx(-3 * BAR, abs=1.0)   # 1 Pa of 3 bar
    # half ptp of the triangle and its slopes, the swash-angle rise (AC-5)
    assert on.swash.half_peak_to_peak == pytest.approx(height / 2, rel=1e-6)
    assert on.slopes.ratio == pytest.approx(2 / 3, rel=1e-7)
    assert result.mean_swash_angle_rise == pytest.approx(0.5 * DEG, abs=1e-7)  # 1e-7 rad: resampled mean
    assert result.pump_flow_rise == pytest.approx((95.0 - 83.7) * LITRE_PER_MINUTE, rel=1e-6)
    # phase conversion and the AC-0 lock of the command and of the oscillating swash
    assert result.phase_shift == pytest.approx(phase_shift(psi, psi_p1), abs=1e-6)
    assert result.phase_shift == pytest.approx(200 * DEG - 0.7, abs=1e-6)
    assert on.command_lock.locked and on.command_peak == pytest.approx(0.5, rel=1e-12)
    assert on.swash_lock.locked and on.swash_lock.dominant_order == PISTONS
    assert off.swash_lock.dominant_order == 2 * PISTONS   # the uncontrolled vibration is at 2 f_r
    assert off.phase is None and off.command_lock is None
    assert on.pressure_settled.is_periodic and off.pressure_settled.is_periodic


def test_compare_refuses_runs_at_different_speeds():
    t = time_grid()
    pressure = 150 * BAR + BAR * np.sin(PISTONS * SHAFT_SPEED * t)
    swash = 0.2 + 1e-4 * np.sin(PISTONS * SHAFT_SPEED * t)
    figures = _run(t, pressure, swash, None)
    other = run_figures(t, pressure, swash, 1.1 * SHAFT_SPEED, PISTONS)
    with pytest.raises(ValueError, match="same operating point"):
        compare(figures, other)


def test_best_phase_of_a_scan():
    t = time_grid(revolutions=2)
    theta = SHAFT_SPEED * t
    swash = 0.2 + 1e-3 * np.sin(PISTONS * theta)

    def run(p1, p2, psi):
        pressure = 150 * BAR + p1 * BAR * np.sin(PISTONS * theta) + p2 * BAR * np.sin(3 * PISTONS * theta)
        return _run(t, pressure, swash, None, phase=psi)
    reference = run(2.24, 0.0, None)
    # fundamentals 1.5, 0.9, 2.0, 1.2 bar; the 3 f_r content makes 0.9 bar the worst ptp
    scan = [run(1.5, 0.0, 0.0), run(0.9, 1.5, 15 * DEG), run(2.0, 0.0, 30 * DEG),
            run(1.2, 0.0, 45 * DEG)]
    index, best = best_phase(scan, reference)
    assert index == 1 and best.on.phase == pytest.approx(15 * DEG)
    assert best.fundamental_reduction == pytest.approx(1 - 0.9 / 2.24, abs=2e-4)
    index, best = best_phase(scan, reference, criterion="peak_to_peak")
    assert index == 3   # ptp 2.4 bar: the smallest single sine, 2 x 1.2 bar
    assert best.peak_to_peak_reduction == pytest.approx(1 - 1.2 / 2.24, abs=3e-4)
    with pytest.raises(ValueError, match="criterion"):
        best_phase(scan, reference, criterion="rms")


# ------------------------------------------------------------------ the sweep statistic
def _result(t, columns, parameters):
    names = tuple(columns)
    return Result(t=t, states=np.empty((t.size, 0)),
                  outputs=np.column_stack([columns[n] for n in names]), state_names=(),
                  output_names=names, aliases={}, node_aliases={}, parameters=parameters)


def test_statistic_reads_the_seed_signal_names_and_parameters():
    t = time_grid()
    theta = SHAFT_SPEED * t
    psi = 45 * DEG
    columns = {
        "delivery.p": 150 * BAR + 2 * BAR * np.sin(PISTONS * theta + 1.0),
        "swash_plate.phi": 12.7 * DEG + 0.5 * DEG * 2 / math.pi * np.arcsin(np.sin(PISTONS * theta)),
        "pump.delivery_passage.m_flow": np.full(t.size, 90 * LITRE_PER_MINUTE * REFERENCE_DENSITY),
        "active_control_gate.output": 0.3 * np.tanh(np.sin(PISTONS * theta + psi) / 0.05),
    }
    parameters = {"pump.shaft_speed": SHAFT_SPEED, "pump.pistons": 9.0,
                  "active_control_phase": psi, "active_control_amplitude": 0.3}
    figures = active_control_statistic(_result(t, columns, parameters))
    assert figures.pistons == 9 and figures.shaft_speed == SHAFT_SPEED
    assert figures.phase == psi and figures.amplitude == 0.3
    assert figures.pump_flow == pytest.approx(90 * LITRE_PER_MINUTE, rel=1e-12)
    assert figures.pressure.fundamental_amplitude == pytest.approx(2 * BAR, rel=2e-4)
    assert figures.swash.half_peak_to_peak == pytest.approx(0.5 * DEG, rel=1e-6)
    assert figures.command_peak == pytest.approx(0.3, rel=1e-12)
    # ideal-kinematic names: no command, Delta alpha as the amplitude
    del columns["active_control_gate.output"]
    parameters = {"pump.shaft_speed": SHAFT_SPEED, "pump.pistons": 9.0,
                  "active_control_phase": psi, "swash_oscillation_amplitude": 0.5 * DEG}
    figures = active_control_statistic(_result(t, columns, parameters))
    assert figures.command_lock is None and figures.amplitude == 0.5 * DEG
    with pytest.raises(ValueError, match="pump.shaft_speed"):
        active_control_statistic(_result(t, columns, {"pump.pistons": 9.0}))
