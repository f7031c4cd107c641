"""Ripple metrics of a shaft-driven machine (PUMP_MODEL.md §10.2, §10.5, §13.2, §13.4).

Everything is evaluated over a *window* of the last whole shaft revolutions
of a record, resampled uniformly on the shaft angle so that an FFT over the
window has every shaft order exactly on a bin (no leakage for signals locked
to the shaft).

Conventions
-----------
* SI units: time in s, shaft speed in rad/s (constant), angles in rad,
  frequencies in Hz. Signal values keep whatever unit they come in.
* Shaft angle ``theta_sh(t) = shaft_speed * t + shaft_angle_at_zero``
  (PUMP_MODEL.md §5: theta_sh = omega t, piston 1 at BDC at t = 0).
* Shaft order k is the component at k times the shaft frequency; the pump
  fundamental f_r = n N / 60 is order N (N = number of pistons).
* Sine phase convention (§10.2): a signal is written
  ``x ~ mean + sum_k A_k sin(k theta_sh + phase_k)``, A_k >= 0 the physical
  (one-sided) amplitude, phase_k in rad in (-pi, pi]. So sin(k theta_sh) has
  phase 0, cos(k theta_sh) has phase +pi/2.
* Resampling is **linear** (``numpy.interp``) by default: it never overshoots
  the sharp groove-opening events of a pump trace. ``interpolation="cubic"``
  uses ``scipy.interpolate.CubicSpline`` (more accurate on smooth signals).
* The record may be non-uniform (ODE solver output); it must be finite and
  strictly increasing in time. Bad input raises ``ValueError`` naming the
  problem and the fix; no function returns NaN.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.signal import detrend

__all__ = [
    "ShaftWindow",
    "ShaftAngleSamples",
    "OrderSpectrum",
    "RippleMetrics",
    "SwashAmplitude",
    "PeriodicSteadyResult",
    "shaft_window",
    "resample_on_shaft_angle",
    "order_spectrum",
    "ripple_metrics",
    "swash_amplitude",
    "reduction",
    "periodic_steady",
    "dominant_frequency",
]

INTERPOLATIONS = ("linear", "cubic")
MIN_SAMPLES_PER_REVOLUTION = 4


# --------------------------------------------------------------------------
# input checks (private)
# --------------------------------------------------------------------------

def _checked_record(t, signal) -> tuple[np.ndarray, np.ndarray]:
    """Return (t, signal) as float arrays, or raise ValueError with the fix."""
    time = np.asarray(t, dtype=float)
    values = np.asarray(signal, dtype=float)
    if time.ndim != 1 or values.ndim != 1:
        raise ValueError(
            f"t and signal must be 1-D arrays, got shapes {time.shape} and {values.shape}: "
            "pass one signal at a time (e.g. result.y[i])")
    if time.size != values.size:
        raise ValueError(
            f"t has {time.size} samples but signal has {values.size}: pass a signal sampled at t")
    if time.size < 2:
        raise ValueError(f"the record has {time.size} sample(s); at least 2 are needed: simulate longer")
    for name, array in (("t", time), ("signal", values)):
        bad = np.flatnonzero(~np.isfinite(array))
        if bad.size:
            raise ValueError(
                f"{name} contains {bad.size} non-finite value(s) (NaN/inf), first at index {bad[0]}: "
                "check that the simulation succeeded, or cut the record before the failure")
    steps = np.diff(time)
    if np.any(steps <= 0):
        index = int(np.flatnonzero(steps <= 0)[0])
        raise ValueError(
            f"t must be strictly increasing, but t[{index + 1}] = {time[index + 1]!r} <= "
            f"t[{index}] = {time[index]!r}: sort the record and drop duplicate times "
            "(e.g. np.unique(t, return_index=True) after joining restarted runs)")
    return time, values


def _checked_speed(shaft_speed) -> float:
    speed = float(shaft_speed)
    if not math.isfinite(speed) or speed <= 0:
        raise ValueError(
            f"shaft_speed must be a positive finite value in rad/s, got {shaft_speed!r}: "
            "pass the magnitude, e.g. 2*pi*1500/60 for 1500 r/min")
    return speed


def _checked_count(value, name: str, minimum: int) -> int:
    if isinstance(value, bool) or not float(value).is_integer() or int(value) < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)


# --------------------------------------------------------------------------
# window and resampling
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class ShaftWindow:
    """The last whole revolutions of a record.

    ``start_time = end_time - revolutions * period``; the raw samples with
    ``start_time <= t <= end_time`` are ``t[start_index:stop_index]``.
    """

    start_time: float
    end_time: float
    start_index: int
    stop_index: int
    revolutions: int
    period: float  # s per revolution

    @property
    def indices(self) -> slice:
        """Slice of the raw samples inside the window."""
        return slice(self.start_index, self.stop_index)


def shaft_window(t, shaft_speed, revolutions=2, t_end=None) -> ShaftWindow:
    """Window of the last ``revolutions`` whole shaft revolutions ending at ``t_end``.

    ``t_end`` defaults to the end of the record. The window is a whole number
    of revolutions long; it is not aligned to theta_sh = 0 (phases account for
    that). Raises ValueError if the record is shorter than the window.
    """
    time = np.asarray(t, dtype=float)
    time, _ = _checked_record(time, np.zeros_like(time))
    speed = _checked_speed(shaft_speed)
    revolutions = _checked_count(revolutions, "revolutions", 1)
    period = 2.0 * math.pi / speed
    end = float(time[-1]) if t_end is None else float(t_end)
    if not (time[0] <= end <= time[-1]):
        raise ValueError(
            f"t_end = {t_end!r} s lies outside the record [{time[0]!r}, {time[-1]!r}] s: "
            "pass a t_end inside the record, or None for its end")
    start = end - revolutions * period
    rounding = 1e-9 * period
    if start < time[0] - rounding:
        available = (end - time[0]) / period
        raise ValueError(
            f"the record holds {available:.3f} shaft revolutions before t_end = {end:.6g} s "
            f"(period {period:.6g} s) but {revolutions} whole revolution(s) were requested: "
            f"simulate at least {time[0] - start:.6g} s longer, or request revolutions <= "
            f"{max(int(available), 0)}")
    start = max(start, float(time[0]))
    first = int(np.searchsorted(time, start, side="left"))
    stop = int(np.searchsorted(time, end, side="right"))
    if stop - first < MIN_SAMPLES_PER_REVOLUTION * revolutions:
        raise ValueError(
            f"only {stop - first} samples fall in the last {revolutions} revolution(s); at least "
            f"{MIN_SAMPLES_PER_REVOLUTION} per revolution are needed: store the solution more "
            "densely (smaller max_step or a t_eval grid)")
    return ShaftWindow(start, end, first, stop, revolutions, period)


class ShaftAngleSamples(NamedTuple):
    """Uniform samples on the shaft angle; unpacks as ``(shaft_angle, values)``."""

    shaft_angle: np.ndarray  # rad, absolute (unwrapped) theta_sh, uniform step
    values: np.ndarray


def _interpolate(time, values, window: ShaftWindow, sample_times, interpolation: str):
    """Values of the record at ``sample_times`` (all inside the window)."""
    if interpolation == "linear":
        return np.interp(sample_times, time, values)
    if interpolation == "cubic":
        margin = 3  # neighbours outside the window keep the spline end conditions away
        part = slice(max(window.start_index - margin, 0), min(window.stop_index + margin, time.size))
        return CubicSpline(time[part], values[part])(sample_times)
    raise ValueError(f"interpolation must be one of {INTERPOLATIONS}, got {interpolation!r}")


def _resampled_window(t, signal, shaft_speed, revolutions, points_per_revolution,
                      shaft_angle_at_zero, t_end, interpolation):
    """The window of the last whole revolutions and its uniform shaft-angle samples."""
    time, values = _checked_record(t, signal)
    speed = _checked_speed(shaft_speed)
    points_per_revolution = _checked_count(points_per_revolution, "points_per_revolution", 4)
    window = shaft_window(time, speed, revolutions, t_end)
    count = window.revolutions * points_per_revolution
    sample_times = window.start_time + np.arange(count) * (window.period / points_per_revolution)
    resampled = _interpolate(time, values, window, sample_times, interpolation)
    shaft_angle = speed * sample_times + float(shaft_angle_at_zero)
    return window, ShaftAngleSamples(shaft_angle, resampled)


def resample_on_shaft_angle(t, signal, shaft_speed, revolutions=2, points_per_revolution=2048,
                            shaft_angle_at_zero=0.0, *, t_end=None,
                            interpolation="linear") -> ShaftAngleSamples:
    """Resample the last whole revolutions uniformly on the shaft angle.

    Returns ``revolutions * points_per_revolution`` samples at
    ``theta_sh = theta_start + j * 2 pi / points_per_revolution``; the end of
    the window is excluded, so the samples are exactly periodic-ready for an
    FFT. Interpolation is linear (``numpy.interp``) or ``"cubic"``
    (``scipy.interpolate.CubicSpline``); neither extrapolates.
    """
    return _resampled_window(t, signal, shaft_speed, revolutions, points_per_revolution,
                             shaft_angle_at_zero, t_end, interpolation)[1]


# --------------------------------------------------------------------------
# order spectrum
# --------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class OrderSpectrum:
    """Amplitude and phase of every shaft order 0..max_order.

    ``amplitude[k]`` and ``phase[k]`` belong to order ``k`` so that
    ``x ~ sum_k amplitude[k] * sin(k theta_sh + phase[k])``. Order 0 carries
    the mean: ``amplitude[0] = |mean|`` and ``phase[0] = +-pi/2`` (sign of the
    mean). Phases of near-zero amplitudes are numerical noise.
    """

    orders: np.ndarray  # 0..max_order
    frequency: np.ndarray  # Hz, orders * shaft frequency
    amplitude: np.ndarray  # physical one-sided amplitude, signal units
    phase: np.ndarray  # rad in (-pi, pi], sine convention
    mean: float
    window: ShaftWindow
    samples: ShaftAngleSamples  # the resampled window the FFT was taken of


def _wrapped(angle):
    """Angle(s) wrapped to (-pi, pi]."""
    wrapped = np.angle(np.exp(1j * np.asarray(angle, dtype=float)))
    return np.where(np.isclose(wrapped, -np.pi, rtol=0.0, atol=1e-12), np.pi, wrapped)


def _sine_spectrum(shaft_angle, values, revolutions: int, max_order: int):
    """(amplitude, phase) of orders 0..max_order from uniform whole-revolution samples."""
    coefficients = np.fft.rfft(values) / values.size
    orders = np.arange(max_order + 1)
    complex_amplitude = 2.0 * coefficients[orders * revolutions]  # = -i A exp(i(k theta_0 + phase))
    theta_start = math.fmod(float(shaft_angle[0]), 2.0 * math.pi)
    amplitude = np.abs(complex_amplitude)
    phase = _wrapped(np.angle(1j * complex_amplitude) - orders * theta_start)
    mean = float(coefficients[0].real)
    amplitude[0] = abs(mean)
    phase[0] = math.copysign(math.pi / 2.0, mean)
    return amplitude, phase, mean


def order_spectrum(t, signal, shaft_speed, revolutions=2, max_order=None, *,
                   points_per_revolution=2048, shaft_angle_at_zero=0.0, t_end=None,
                   interpolation="linear") -> OrderSpectrum:
    """Shaft-order spectrum over the last whole revolutions (FFT of the resampled window).

    ``max_order`` defaults to the highest order below the Nyquist limit,
    ``points_per_revolution // 2 - 1``. Content that is not a whole shaft
    order (not locked to the shaft) leaks into neighbouring orders.
    """
    window, samples = _resampled_window(t, signal, shaft_speed, revolutions,
                                        points_per_revolution, shaft_angle_at_zero,
                                        t_end, interpolation)
    points_per_revolution = samples.values.size // window.revolutions
    highest = points_per_revolution // 2 - 1
    max_order = highest if max_order is None else _checked_count(max_order, "max_order", 0)
    if max_order > highest:
        raise ValueError(
            f"max_order = {max_order} is at or above the Nyquist order {points_per_revolution // 2} "
            f"of {points_per_revolution} points per revolution: raise points_per_revolution above "
            f"{2 * max_order + 1}")
    amplitude, phase, mean = _sine_spectrum(samples.shaft_angle, samples.values,
                                            window.revolutions, max_order)
    orders = np.arange(max_order + 1)
    shaft_frequency = 1.0 / window.period
    return OrderSpectrum(orders, orders * shaft_frequency, amplitude, phase, mean, window,
                         samples)


# --------------------------------------------------------------------------
# ripple metrics
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class RippleMetrics:
    """Ripple of one signal over the last whole revolutions.

    ``amplitudes[k]`` / ``phases[k]`` are keyed by shaft order k and hold at
    least orders N, 2N, 3N (N = pistons) plus any requested ones; phases are in
    rad, sine convention ``x ~ mean + A_k sin(k theta_sh + phase_k)``.
    """

    mean: float
    peak_to_peak: float  # max - min of the raw samples (and resampled values) in the window
    rms: float  # RMS of the fluctuation x - mean, time-weighted
    pistons: int
    amplitudes: dict[int, float]
    phases: dict[int, float]
    window: ShaftWindow

    @property
    def fundamental_amplitude(self) -> float:
        """Amplitude at order N (the pumping frequency f_r = n N / 60)."""
        return self.amplitudes[self.pistons]

    @property
    def fundamental_phase(self) -> float:
        """Phase at order N, rad (psi_p1 of PUMP_MODEL.md §10.2 for p_d)."""
        return self.phases[self.pistons]

    @property
    def harmonic_amplitudes(self) -> tuple[float, float, float]:
        """Amplitudes at orders N, 2N, 3N (f_r, 2 f_r, 3 f_r)."""
        return tuple(self.amplitudes[h * self.pistons] for h in (1, 2, 3))


def _peak_to_peak(raw_in_window, resampled) -> float:
    """max - min over the raw samples in the window and the resampled values."""
    return float(max(raw_in_window.max(), resampled.max())
                 - min(raw_in_window.min(), resampled.min()))


def ripple_metrics(t, signal, shaft_speed, pistons, revolutions=2, *, orders: Sequence[int] = (),
                   points_per_revolution=2048, shaft_angle_at_zero=0.0, t_end=None,
                   interpolation="linear") -> RippleMetrics:
    """Mean, peak-to-peak, fluctuation RMS and harmonics at N, 2N, 3N and ``orders``."""
    pistons = _checked_count(pistons, "pistons", 1)
    wanted = sorted({pistons, 2 * pistons, 3 * pistons}
                    | {_checked_count(k, "orders entry", 0) for k in orders})
    spectrum = order_spectrum(t, signal, shaft_speed, revolutions, max(wanted),
                              points_per_revolution=points_per_revolution,
                              shaft_angle_at_zero=shaft_angle_at_zero, t_end=t_end,
                              interpolation=interpolation)
    resampled = spectrum.samples.values
    fluctuation_rms = float(np.sqrt(np.mean((resampled - spectrum.mean) ** 2)))
    raw_in_window = np.asarray(signal, dtype=float)[spectrum.window.indices]
    return RippleMetrics(
        mean=spectrum.mean,
        peak_to_peak=_peak_to_peak(raw_in_window, resampled),
        rms=fluctuation_rms,
        pistons=pistons,
        amplitudes={k: float(spectrum.amplitude[k]) for k in wanted},
        phases={k: float(spectrum.phase[k]) for k in wanted},
        window=spectrum.window,
    )


@dataclass(frozen=True)
class SwashAmplitude:
    """Swash-plate oscillation over the window, in the unit of the input angle (rad)."""

    mean: float
    half_peak_to_peak: float  # PUMP_MODEL.md §10.5 "swash amplitude"
    fundamental_amplitude: float  # amplitude at order N (f_r)
    fundamental_phase: float  # rad, sine convention


def swash_amplitude(t, swash_angle, shaft_speed, pistons, revolutions=2, **options) -> SwashAmplitude:
    """Half peak-to-peak and order-N amplitude of the swash angle (options as ripple_metrics)."""
    metrics = ripple_metrics(t, swash_angle, shaft_speed, pistons, revolutions, **options)
    return SwashAmplitude(metrics.mean, 0.5 * metrics.peak_to_peak,
                          metrics.fundamental_amplitude, metrics.fundamental_phase)


def reduction(value_on, value_off):
    """Fractional reduction ``1 - value_on / value_off`` (0.41 = 41 % smaller; negative = larger).

    Accepts scalars (returns float) or arrays (returns an array).
    """
    on = np.asarray(value_on, dtype=float)
    off = np.asarray(value_off, dtype=float)
    if not (np.all(np.isfinite(on)) and np.all(np.isfinite(off))):
        raise ValueError(f"reduction needs finite values, got on={value_on!r}, off={value_off!r}: "
                         "check the metrics they came from")
    if np.any(off == 0):
        raise ValueError("reduction is undefined when the uncontrolled value (value_off) is 0: "
                         "compare against a run that has ripple, or report the absolute value")
    result = 1.0 - on / off
    return float(result) if result.ndim == 0 else result


# --------------------------------------------------------------------------
# periodicity and frequency
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class PeriodicSteadyResult:
    """Whether the window's revolutions repeat, with the drift figures.

    Drifts are the trends of the revolutions' means and peak-to-peaks: the
    least-squares slope through them, per revolution, in signal units (for
    two revolutions, their difference). The relative drifts divide them by
    the peak-to-peak of the whole window (0 for a constant signal).
    """

    is_periodic: bool
    mean_drift: float
    peak_to_peak_drift: float
    relative_mean_drift: float
    relative_peak_to_peak_drift: float
    revolution_means: tuple[float, ...]
    revolution_peak_to_peaks: tuple[float, ...]
    tolerance: float

    def __bool__(self) -> bool:
        return self.is_periodic

    def describe(self) -> str:
        """One line for a report, e.g. 'not yet periodic: mean drifts 3.1 % of ptp ...'."""
        verdict = "periodic" if self.is_periodic else "not yet periodic"
        return (f"{verdict}: per revolution the mean drifts {100 * self.relative_mean_drift:.3g} % "
                f"and the peak-to-peak {100 * self.relative_peak_to_peak_drift:.3g} % of the "
                f"peak-to-peak (tolerance {100 * self.tolerance:.3g} %)")


def _trend(values: np.ndarray) -> float:
    """|least-squares slope| of values against 0, 1, 2, ...; centred, so that
    equal values give exactly 0 (np.polyfit leaves 3e-16)."""
    index = np.arange(values.size) - (values.size - 1) / 2
    return float(abs(np.dot(index, values - values.mean()) / np.dot(index, index)))


def periodic_steady(t, signal, shaft_speed, revolutions=2, tolerance=0.02, *,
                    points_per_revolution=2048, t_end=None,
                    interpolation="linear") -> PeriodicSteadyResult:
    """Check that the last ``revolutions`` repeat: the trend of their means and ptp.

    Periodic when both the mean and the peak-to-peak drift (least-squares
    slope through the revolutions' values, per revolution) by at most
    ``tolerance`` times the window's peak-to-peak. A trend, not the largest
    change between neighbours: a pump whose swash plate sticks and slips
    repeats each revolution only to within about 1 % of the ptp (the seed
    bench's A1 real case: means 149.9-150.1 bar over 17 revolutions, no
    trend), and over more revolutions the trend tells that scatter from a
    mean still settling.
    """
    revolutions = _checked_count(revolutions, "revolutions", 2)
    tolerance = float(tolerance)
    if not math.isfinite(tolerance) or tolerance <= 0:
        raise ValueError(f"tolerance must be a positive fraction, got {tolerance!r}")
    _, values = resample_on_shaft_angle(t, signal, shaft_speed, revolutions, points_per_revolution,
                                        t_end=t_end, interpolation=interpolation)
    per_revolution = values.reshape(revolutions, -1)
    means = per_revolution.mean(axis=1)
    peak_to_peaks = np.ptp(per_revolution, axis=1)
    mean_drift, ptp_drift = _trend(means), _trend(peak_to_peaks)
    scale = float(np.ptp(values))
    relative_mean = mean_drift / scale if scale > 0 else 0.0
    relative_ptp = ptp_drift / scale if scale > 0 else 0.0
    return PeriodicSteadyResult(
        is_periodic=bool(relative_mean <= tolerance and relative_ptp <= tolerance),
        mean_drift=mean_drift, peak_to_peak_drift=ptp_drift,
        relative_mean_drift=relative_mean, relative_peak_to_peak_drift=relative_ptp,
        revolution_means=tuple(float(m) for m in means),
        revolution_peak_to_peaks=tuple(float(p) for p in peak_to_peaks),
        tolerance=tolerance)


def dominant_frequency(t, signal) -> float:
    """Frequency (Hz) of the largest spectral peak, excluding the mean and linear trend.

    The record is resampled linearly onto a uniform grid with as many points as
    it has samples, detrended, Hann-windowed and FFT'd; the peak is refined by
    Gaussian (log-parabolic) interpolation between bins, so the error is a small
    fraction of 1/duration. For shaft-locked content prefer ``order_spectrum``.
    """
    time, values = _checked_record(t, signal)
    if time.size < 8:
        raise ValueError(f"dominant_frequency needs at least 8 samples, got {time.size}: "
                         "store the solution more densely")
    uniform_time = np.linspace(time[0], time[-1], time.size)
    uniform = detrend(np.interp(uniform_time, time, values), type="linear")
    magnitude = np.abs(np.fft.rfft(uniform * np.hanning(time.size)))
    magnitude[0] = 0.0
    peak = int(np.argmax(magnitude))
    if magnitude[peak] <= 1e-12 * max(np.max(np.abs(values)), np.finfo(float).tiny) * time.size:
        raise ValueError("the signal is constant (or a pure linear trend); it has no dominant "
                         "frequency: check that the right signal was passed")
    offset = 0.0
    if 0 < peak < magnitude.size - 1 and magnitude[peak - 1] > 0 and magnitude[peak + 1] > 0:
        left, centre, right = np.log(magnitude[peak - 1:peak + 2])
        offset = 0.5 * (left - right) / (left - 2.0 * centre + right)
    sample_step = (time[-1] - time[0]) / (time.size - 1)
    return float((peak + offset) / (time.size * sample_step))
