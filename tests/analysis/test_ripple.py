"""Tests of hydronet.analysis.ripple against independent references.

References are synthetic signals whose mean, harmonics and phases are known
by construction, and square/triangle waves whose Fourier series are known in
closed form. Every tolerance is stated next to the check, with the reason.
"""
import math

import numpy as np
import pytest

from hydronet.analysis import (
    dominant_frequency,
    order_spectrum,
    periodic_steady,
    reduction,
    resample_on_shaft_angle,
    ripple_metrics,
    shaft_window,
    swash_amplitude,
)

PISTONS = 9
SHAFT_SPEED = 2 * math.pi * 1500 / 60  # rad/s, 1500 r/min -> f_r = 225 Hz
PERIOD = 2 * math.pi / SHAFT_SPEED  # 0.04 s per revolution
BAR = 1e5

# p_d of case V1 (PUMP_MODEL.md §13.2): mean 150 bar, 2.24 / 1.02 / 0.36 bar at f_r, 2 f_r, 3 f_r.
V1_HARMONICS = {9: (2.24 * BAR, 0.7), 18: (1.02 * BAR, -2.1), 27: (0.36 * BAR, 3.0)}
V1_MEAN = 150 * BAR


def harmonic_signal(shaft_angle, mean, harmonics):
    """mean + sum A_k sin(k theta + phase_k): the sine convention under test."""
    return mean + sum(a * np.sin(k * shaft_angle + phase) for k, (a, phase) in harmonics.items())


def grid_on_resample_points(revolutions_simulated=5, points_per_revolution=2048):
    """Uniform time grid that contains every point the resampler will ask for."""
    count = revolutions_simulated * points_per_revolution
    return np.arange(count + 1) * (PERIOD / points_per_revolution)


def solver_like_grid(duration, mean_step, seed=0):
    """Non-uniform increasing grid: random steps between 0.2 and 1.8 x mean_step (like ODE output)."""
    rng = np.random.default_rng(seed)
    steps = mean_step * rng.uniform(0.2, 1.8, int(1.2 * duration / mean_step))
    t = np.concatenate([[0.0], np.cumsum(steps)])
    t = t[t < duration]
    return np.append(t, duration)


# ---------------------------------------------------------------- window

def test_shaft_window_is_last_whole_revolutions():
    t = np.linspace(0.0, 0.1, 1001)  # 2.5 revolutions
    window = shaft_window(t, SHAFT_SPEED, revolutions=2)
    assert window.end_time == 0.1
    assert window.start_time == pytest.approx(0.1 - 2 * PERIOD, abs=1e-15)
    assert window.period == pytest.approx(PERIOD, rel=1e-15)
    inside = t[window.indices]
    assert inside[0] >= window.start_time - 1e-15 and inside[-1] <= window.end_time
    assert t[window.start_index - 1] < window.start_time  # nothing inside the window is left out
    assert window.stop_index == t.size


def test_shaft_window_with_t_end_inside_record():
    t = np.linspace(0.0, 0.2, 2001)
    window = shaft_window(t, SHAFT_SPEED, revolutions=1, t_end=0.15)
    assert (window.start_time, window.end_time) == pytest.approx((0.11, 0.15), abs=1e-12)


def test_resample_grid_is_uniform_on_shaft_angle():
    t = solver_like_grid(0.1, 2e-5)
    theta_zero = 0.3
    signal = np.sin(PISTONS * (SHAFT_SPEED * t + theta_zero))
    shaft_angle, values = resample_on_shaft_angle(t, signal, SHAFT_SPEED, revolutions=2,
                                                  points_per_revolution=512,
                                                  shaft_angle_at_zero=theta_zero)
    assert shaft_angle.size == values.size == 2 * 512
    np.testing.assert_allclose(np.diff(shaft_angle), 2 * math.pi / 512, rtol=1e-9)
    # window ends at t = 0.1; the end point itself is excluded (periodic FFT input)
    end_angle = SHAFT_SPEED * 0.1 + theta_zero
    assert shaft_angle[0] == pytest.approx(end_angle - 4 * math.pi, rel=1e-12)
    assert shaft_angle[-1] == pytest.approx(end_angle - 2 * math.pi / 512, rel=1e-12)
    # linear interpolation error <= h^2/8 max|x''| = (9 w dt)^2 / 8 with dt <= 3.6e-5 s: ~2.6e-3
    np.testing.assert_allclose(values, np.sin(PISTONS * shaft_angle), atol=3e-3)


# ---------------------------------------------------------------- spectrum and phase convention

def test_known_harmonics_exact_on_matching_grid():
    """Samples coincide with the resampling grid: interpolation is exact, FFT to round-off."""
    t = grid_on_resample_points()
    signal = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, V1_HARMONICS)
    spectrum = order_spectrum(t, signal, SHAFT_SPEED, revolutions=2, max_order=40)
    assert spectrum.mean == pytest.approx(V1_MEAN, rel=1e-12)
    for order in range(1, 41):
        amplitude, phase = V1_HARMONICS.get(order, (0.0, None))
        assert spectrum.amplitude[order] == pytest.approx(amplitude, abs=1e-6 * BAR)  # round-off
        if phase is not None:
            assert spectrum.phase[order] == pytest.approx(phase, abs=1e-9)
    assert spectrum.frequency[PISTONS] == pytest.approx(225.0, rel=1e-12)  # f_r = n N / 60


@pytest.mark.parametrize("shaft_angle_at_zero", [0.0, 1.234])
@pytest.mark.parametrize(
    "make, expected_phase",
    [(np.sin, 0.0), (np.cos, math.pi / 2), (lambda x: -np.sin(x), math.pi),
     (lambda x: -np.cos(x), -math.pi / 2), (lambda x: np.sin(x + 0.5), 0.5)])
def test_sine_phase_convention(make, expected_phase, shaft_angle_at_zero):
    """x = A sin(N theta_sh + psi) must give phase psi, whatever the window start angle."""
    t = np.linspace(0.0, 0.1234, 60001)  # window starts at a non-round shaft angle
    shaft_angle = SHAFT_SPEED * t + shaft_angle_at_zero
    signal = 3.0 * make(PISTONS * shaft_angle)
    spectrum = order_spectrum(t, signal, SHAFT_SPEED, max_order=30,
                              shaft_angle_at_zero=shaft_angle_at_zero)
    assert spectrum.amplitude[PISTONS] == pytest.approx(3.0, rel=1e-4)  # linear interp, ~6e4 pts
    difference = (spectrum.phase[PISTONS] - expected_phase + math.pi) % (2 * math.pi) - math.pi
    assert abs(difference) < 1e-4  # rad
    assert -math.pi < spectrum.phase[PISTONS] <= math.pi


def test_order_zero_carries_the_mean():
    t = grid_on_resample_points()
    spectrum = order_spectrum(t, -2.5 + np.sin(3 * SHAFT_SPEED * t), SHAFT_SPEED, max_order=5)
    assert spectrum.amplitude[0] == pytest.approx(2.5, rel=1e-12)
    assert spectrum.amplitude[0] * math.sin(spectrum.phase[0]) == pytest.approx(-2.5, rel=1e-12)


def test_reconstruction_from_spectrum():
    """mean + sum A_k sin(k theta + phase_k) rebuilds the resampled window (sine convention)."""
    rng = np.random.default_rng(1)
    harmonics = {k: (rng.uniform(0.1, 1.0), rng.uniform(-math.pi, math.pi)) for k in range(1, 30)}
    t = grid_on_resample_points(points_per_revolution=256)
    signal = harmonic_signal(SHAFT_SPEED * t + 0.4, 7.0, harmonics)
    spectrum = order_spectrum(t, signal, SHAFT_SPEED, points_per_revolution=256,
                              shaft_angle_at_zero=0.4)
    theta = spectrum.samples.shaft_angle
    rebuilt = sum(a * np.sin(k * theta + p)
                  for k, a, p in zip(spectrum.orders, spectrum.amplitude, spectrum.phase))
    np.testing.assert_allclose(rebuilt, spectrum.samples.values, atol=1e-10)


@pytest.mark.parametrize("interpolation, relative_tolerance, phase_tolerance",
                         # linear: amplitude loss ~ (k h)^2 / 12 with k h <= 27*2pi*1.8/16000 ~ 0.02
                         # -> 3e-5; cubic: O((k h)^4) ~ 1e-7
                         [("linear", 2e-4, 1e-4), ("cubic", 1e-6, 1e-6)])
def test_non_uniform_sampling(interpolation, relative_tolerance, phase_tolerance):
    t = solver_like_grid(0.1, PERIOD / 16000)  # mean 16000 samples per revolution, ratio 9:1
    signal = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, V1_HARMONICS)
    metrics = ripple_metrics(t, signal, SHAFT_SPEED, PISTONS, interpolation=interpolation)
    assert metrics.mean == pytest.approx(V1_MEAN, rel=1e-8)
    for order, (amplitude, phase) in V1_HARMONICS.items():
        assert metrics.amplitudes[order] == pytest.approx(amplitude, rel=relative_tolerance)
        assert metrics.phases[order] == pytest.approx(phase, abs=phase_tolerance)
    assert metrics.harmonic_amplitudes == pytest.approx(
        tuple(a for a, _ in V1_HARMONICS.values()), rel=relative_tolerance)


def test_real_ode_solver_output():
    """Adaptive RK45 steps of x' = d/dt[A sin(N w t + phi)]: the record an ODE backend returns."""
    from scipy.integrate import solve_ivp

    amplitude, phase = 2.24 * BAR, 0.7
    rate = PISTONS * SHAFT_SPEED

    def derivative(t, x):
        return [amplitude * rate * math.cos(rate * t + phase)]

    solution = solve_ivp(derivative, (0.0, 0.12), [V1_MEAN + amplitude * math.sin(phase)],
                         method="RK45", rtol=1e-10, atol=1e-3, max_step=2e-5)
    assert np.ptp(np.diff(solution.t)) > 0  # genuinely non-uniform
    metrics = ripple_metrics(solution.t, solution.y[0], SHAFT_SPEED, PISTONS)
    # max step 2e-5 s = 0.025 rad of the fundamental: linear-interp loss ~ (0.025)^2/12 ~ 5e-5
    assert metrics.fundamental_amplitude == pytest.approx(amplitude, rel=2e-4)
    assert metrics.fundamental_phase == pytest.approx(phase, abs=1e-4)
    assert metrics.mean == pytest.approx(V1_MEAN, rel=1e-9)


def test_record_of_exactly_the_window_length():
    t = np.linspace(0.0, 2 * PERIOD, 4097)  # exactly 2 revolutions, start may round below t[0]
    metrics = ripple_metrics(t, np.sin(PISTONS * SHAFT_SPEED * t), SHAFT_SPEED, PISTONS)
    assert metrics.fundamental_amplitude == pytest.approx(1.0, rel=1e-3)
    assert metrics.window.start_time >= t[0]


# ---------------------------------------------------------------- closed-form waves

def test_square_wave_fourier_coefficients():
    """sgn(sin x) = (4/pi) sum_{n odd} sin(n x) / n  ->  order nN: 4U/(n pi), phase psi; even: 0.

    N = 8 gives 256 resampled points per fundamental period. Sampling a jump aliases the 1/n tail
    onto every harmonic: relative error ~ (pi n / 256)^2 / 3, <= 1.4e-3 for n <= 5; the linear
    ramp over one raw step (1/32 of a resample step) adds less. Tolerance: 2e-3 relative.
    The resampled jump is only located to within half a resample step, 2 pi / 512 of the
    fundamental, so harmonic n has a phase tolerance of n pi / 256 rad.
    """
    pistons, command, psi = 8, 0.5, 0.8
    t = solver_like_grid(0.1, PERIOD / 65536, seed=3)
    signal = command * np.sign(np.sin(pistons * SHAFT_SPEED * t + psi))
    metrics = ripple_metrics(t, signal, SHAFT_SPEED, pistons, orders=(4 * pistons, 5 * pistons))
    for n in (1, 3, 5):
        assert metrics.amplitudes[n * pistons] == pytest.approx(4 * command / (n * math.pi),
                                                                rel=2e-3)
        assert metrics.phases[n * pistons] == pytest.approx(_wrap(n * psi), abs=n * math.pi / 256)
    for n in (2, 4):
        assert metrics.amplitudes[n * pistons] < 2e-3 * command
    assert metrics.fundamental_phase == pytest.approx(psi, abs=math.pi / 256)  # u_AC = U S(N th+psi)
    assert metrics.peak_to_peak == pytest.approx(2 * command, rel=1e-12)  # raw samples hit +-U
    assert metrics.rms == pytest.approx(command, rel=2e-3)  # rms of +-U is U
    assert metrics.mean == pytest.approx(0.0, abs=2e-3 * command)


def test_triangle_swash_of_ideal_kinematic_case():
    """alpha = a0 + da (2/pi) arcsin(sin(N theta + psi))   (PUMP_MODEL.md §10.3)

    Triangle series: (2/pi) arcsin(sin x) = (8/pi^2) sum_{n odd} (-1)^((n-1)/2) sin(n x) / n^2, so
    the fundamental is 8 da / pi^2 with phase psi, the 3rd harmonic 8 da / (9 pi^2) with phase
    3 psi + pi, half ptp = da, rms = da / sqrt(3). The series converges as 1/n^2 (no jump), so
    aliasing is tiny; the linear interpolation only rounds the corners: tolerance 1e-4 relative.
    """
    mean, amplitude, psi = math.radians(12.7), math.radians(0.35), -1.1
    t = solver_like_grid(0.3, 2e-6, seed=4)
    swash = mean + amplitude * (2 / math.pi) * np.arcsin(np.sin(PISTONS * SHAFT_SPEED * t + psi))
    result = swash_amplitude(t, swash, SHAFT_SPEED, PISTONS)
    assert result.mean == pytest.approx(mean, rel=1e-6)
    assert result.half_peak_to_peak == pytest.approx(amplitude, rel=1e-4)
    assert result.fundamental_amplitude == pytest.approx(8 * amplitude / math.pi ** 2, rel=1e-4)
    assert result.fundamental_phase == pytest.approx(psi, abs=1e-4)
    metrics = ripple_metrics(t, swash, SHAFT_SPEED, PISTONS)
    assert metrics.amplitudes[3 * PISTONS] == pytest.approx(8 * amplitude / (9 * math.pi ** 2),
                                                            rel=1e-3)
    assert metrics.phases[3 * PISTONS] == pytest.approx(_wrap(3 * psi + math.pi), abs=1e-3)
    assert metrics.amplitudes[2 * PISTONS] < 1e-5 * amplitude
    assert metrics.rms == pytest.approx(amplitude / math.sqrt(3), rel=1e-4)


def test_ripple_metrics_ptp_rms_and_requested_orders():
    """ptp against a 2-million-point brute-force evaluation; rms by Parseval: sum A_k^2 / 2."""
    harmonics = dict(V1_HARMONICS)
    harmonics[1] = (0.05 * BAR, 0.2)  # a once-per-revolution component, requested explicitly
    t = solver_like_grid(0.1, PERIOD / 20000, seed=5)
    signal = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, harmonics)
    metrics = ripple_metrics(t, signal, SHAFT_SPEED, PISTONS, orders=(1,))
    dense = harmonic_signal(np.linspace(0, 2 * math.pi, 2_000_001), V1_MEAN, harmonics)
    # raw samples are at most h/2 away from the true extremum: error <= (k w h)^2/8 * A ~ 1e-4 bar
    assert metrics.peak_to_peak == pytest.approx(np.ptp(dense), abs=1e-3 * BAR)
    expected_rms = math.sqrt(sum(a ** 2 / 2 for a, _ in harmonics.values()))
    assert metrics.rms == pytest.approx(expected_rms, rel=1e-4)
    assert sorted(metrics.amplitudes) == [1, 9, 18, 27]
    assert metrics.amplitudes[1] == pytest.approx(0.05 * BAR, rel=1e-4)
    assert metrics.phases[1] == pytest.approx(0.2, abs=1e-4)
    assert metrics.fundamental_amplitude == pytest.approx(2.24 * BAR, rel=1e-4)
    assert metrics.fundamental_phase == pytest.approx(0.7, abs=1e-4)


def _wrap(angle):
    return (angle + math.pi) % (2 * math.pi) - math.pi


# ---------------------------------------------------------------- reduction

def test_reduction_arithmetic():
    assert reduction(0.82, 1.71) == pytest.approx(1 - 0.82 / 1.71, rel=1e-15)  # -52 %
    assert reduction(5.48, 9.25) == pytest.approx(0.40757, abs=1e-5)  # -41 % (§13.4)
    assert reduction(1.0, 1.0) == 0.0
    assert reduction(2.0, 1.0) == -1.0  # ripple doubled: negative reduction
    np.testing.assert_allclose(reduction(np.array([0.5, 1.5]), 1.0), [0.5, -0.5])


@pytest.mark.parametrize("on, off, words", [(1.0, 0.0, "value_off"), (math.nan, 1.0, "finite"),
                                            (1.0, math.inf, "finite")])
def test_reduction_errors(on, off, words):
    with pytest.raises(ValueError, match=words):
        reduction(on, off)


# ---------------------------------------------------------------- periodic steady state

def test_periodic_signal_is_periodic():
    t = solver_like_grid(0.2, 2e-5, seed=6)
    signal = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, V1_HARMONICS)
    result = periodic_steady(t, signal, SHAFT_SPEED, revolutions=3)
    assert result.is_periodic and bool(result)
    assert len(result.revolution_means) == 3
    assert result.relative_mean_drift < 1e-4 and result.relative_peak_to_peak_drift < 1e-2
    assert result.describe().startswith("periodic")


def test_drifting_mean_is_flagged():
    """Mean sags 10 bar/s: 0.4 bar per revolution = 7 % of the 5.6 bar ptp > 2 % tolerance."""
    t = solver_like_grid(0.2, 2e-5, seed=7)
    signal = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, V1_HARMONICS) - 10 * BAR * t
    result = periodic_steady(t, signal, SHAFT_SPEED, revolutions=2, tolerance=0.02)
    assert not result.is_periodic
    assert result.mean_drift == pytest.approx(10 * BAR * PERIOD, rel=1e-3)
    assert result.describe().startswith("not yet periodic")


def test_drift_of_a_report_fits_the_trend_over_the_revolutions_it_is_given():
    """drift(x) over the report window's 2 revolutions is the difference of their
    means, 2 a; drift(x, 4) the slope through 4 revolutions, 0.4 a (as above); both as
    a fraction of the peak-to-peak of the revolutions they read."""
    from hydronet.report.figures import _active_control_figure
    t = solver_like_grid(0.3, 2e-5, seed=9)
    periodic = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, V1_HARMONICS)
    a = 0.01 * np.ptp(periodic[t >= t[-1] - 4 * PERIOD])
    revolution = np.floor((t - (t[-1] - 4 * PERIOD)) / PERIOD)
    signal = periodic + np.where(revolution % 2 == 0, a, -a)
    for span, expected in ((None, 2 * a), (4, 0.4 * a)):
        ptp = np.ptp(signal[t >= t[-1] - (span or 2) * PERIOD])
        drift = _active_control_figure(t, signal, "drift", SHAFT_SPEED, 9, 2, span)
        assert drift == pytest.approx(expected / ptp, rel=0.03)


def test_scatter_from_one_revolution_to_the_next_is_not_a_drift():
    """Revolution means +a, -a, +a, -a about 150 bar, a = 1 % of the ptp: no trend.

    The least-squares slope through (0, a), (1, -a), (2, a), (3, -a) is
    sum (k - 1.5) y_k / sum (k - 1.5)^2 = (-1.5 + 0.5 + 0.5 - 1.5) a / 5 = -0.4 a,
    a fifth of the 2 a between neighbours: the window counts as settled at the
    2 % tolerance, where comparing neighbours would flag it (2 a = 2 % of ptp).
    """
    t = solver_like_grid(0.2, 2e-5, seed=8)
    periodic = harmonic_signal(SHAFT_SPEED * t, V1_MEAN, V1_HARMONICS)
    scale = np.ptp(periodic[t >= t[-1] - 4 * PERIOD])
    a = 0.01 * scale
    revolution = np.floor((t - (t[-1] - 4 * PERIOD)) / PERIOD)
    signal = periodic + np.where(revolution % 2 == 0, a, -a)
    result = periodic_steady(t, signal, SHAFT_SPEED, revolutions=4, tolerance=0.02)
    assert result.mean_drift == pytest.approx(0.4 * a, rel=0.02)
    assert result.is_periodic
    neighbours = np.abs(np.diff(result.revolution_means))
    assert neighbours.max() == pytest.approx(2 * a, rel=0.02)


def test_growing_ripple_is_flagged():
    t = solver_like_grid(0.2, 2e-5, seed=8)
    envelope = 1 - np.exp(-t / 0.05)  # ripple still building up
    signal = V1_MEAN + 2.24 * BAR * envelope * np.sin(PISTONS * SHAFT_SPEED * t)
    result = periodic_steady(t, signal, SHAFT_SPEED)
    assert not result.is_periodic
    assert result.relative_peak_to_peak_drift > 0.02
    assert result.relative_mean_drift < 0.02


def test_constant_signal_is_periodic():
    t = np.linspace(0, 0.1, 1001)
    result = periodic_steady(t, np.full_like(t, 3.0), SHAFT_SPEED)
    assert result.is_periodic and result.mean_drift == 0.0


# ---------------------------------------------------------------- dominant frequency

@pytest.mark.parametrize("frequency", [225.0, 231.3, 300.7])
def test_dominant_frequency_non_uniform(frequency):
    """Duration 0.1 s -> bin 10 Hz; interpolated peak must be within 0.05 bin = 0.5 Hz."""
    t = solver_like_grid(0.1, 2e-5, seed=9)
    signal = (150 * BAR + 2 * BAR * np.sin(2 * math.pi * frequency * t + 0.3)
              + 0.5 * BAR * np.sin(2 * math.pi * 2 * frequency * t) + 30 * BAR * t)  # + trend
    assert dominant_frequency(t, signal) == pytest.approx(frequency, abs=0.5)


def test_dominant_frequency_of_constant_signal_is_an_error():
    t = np.linspace(0, 0.1, 100)
    with pytest.raises(ValueError, match="no dominant frequency"):
        dominant_frequency(t, np.full_like(t, 2.0))


# ---------------------------------------------------------------- bad input

def _record():
    t = np.linspace(0.0, 0.1, 2001)
    return t, np.sin(PISTONS * SHAFT_SPEED * t)


def test_too_short_record():
    t, signal = _record()  # 2.5 revolutions
    with pytest.raises(ValueError, match=r"2\.500 shaft revolutions.*simulate at least.*longer"):
        ripple_metrics(t, signal, SHAFT_SPEED, PISTONS, revolutions=3)


def test_non_monotonic_time():
    t, signal = _record()
    t = t.copy()
    t[[10, 11]] = t[[11, 10]]
    with pytest.raises(ValueError, match="strictly increasing.*sort"):
        order_spectrum(t, signal, SHAFT_SPEED)


def test_duplicate_time_from_joined_runs():
    t, signal = _record()
    t = np.concatenate([t[:1000], t[999:]])
    signal = np.concatenate([signal[:1000], signal[999:]])
    with pytest.raises(ValueError, match="duplicate"):
        ripple_metrics(t, signal, SHAFT_SPEED, PISTONS)


@pytest.mark.parametrize("which", ["t", "signal"])
def test_nan_is_an_error(which):
    t, signal = _record()
    arrays = {"t": t.copy(), "signal": signal.copy()}
    arrays[which][1500] = math.nan
    with pytest.raises(ValueError, match=rf"{which} contains 1 non-finite.*index 1500"):
        ripple_metrics(arrays["t"], arrays["signal"], SHAFT_SPEED, PISTONS)


@pytest.mark.parametrize(
    "call, words",
    [(lambda t, x: ripple_metrics(t, x[:-1], SHAFT_SPEED, PISTONS), "samples but signal"),
     (lambda t, x: ripple_metrics(t, x, 0.0, PISTONS), "positive finite"),
     (lambda t, x: ripple_metrics(t, x, -SHAFT_SPEED, PISTONS), "magnitude"),
     (lambda t, x: ripple_metrics(t, x, SHAFT_SPEED, PISTONS, revolutions=0), "revolutions"),
     (lambda t, x: ripple_metrics(t, x, SHAFT_SPEED, PISTONS, revolutions=1.5), "revolutions"),
     (lambda t, x: ripple_metrics(t, x, SHAFT_SPEED, 0), "pistons"),
     (lambda t, x: order_spectrum(t, x, SHAFT_SPEED, max_order=32, points_per_revolution=64),
      "Nyquist.*raise points_per_revolution"),
     (lambda t, x: order_spectrum(t, x, SHAFT_SPEED, interpolation="spline"), "interpolation"),
     (lambda t, x: shaft_window(t, SHAFT_SPEED, t_end=0.5), "outside the record"),
     (lambda t, x: periodic_steady(t, x, SHAFT_SPEED, revolutions=1), "revolutions"),
     (lambda t, x: ripple_metrics(t[::400], x[::400], SHAFT_SPEED, PISTONS), "more densely"),
     (lambda t, x: ripple_metrics(np.vstack([t, t]), x, SHAFT_SPEED, PISTONS), "1-D")])
def test_bad_arguments(call, words):
    t, signal = _record()
    with pytest.raises(ValueError, match=words):
        call(t, signal)
