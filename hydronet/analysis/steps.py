"""Step-test figures (PUMP_MODEL.md section 13.3): the value of a signal
before and after a step, its 10-90 % rise (or fall) time, the excursion of a
signal after the step, and the upstroke/destroke asymmetry.

A step test changes an input at a known time ``step_time`` (the load-valve
opening of cases S1 and S2) and watches a response (the swash angle) move
from one steady value to another. With a ripple on the signal (the pump's
f_r oscillation) a single sample is no steady value, so the start value is
the time-weighted mean over an averaging ``window`` that ends at the step,
and the end value the mean over the same length of window that ends at
``step_time + settle`` (``settle``, the settle window, is how long the
response is given to reach its new steady state; pass whole shaft
revolutions as the window and the ripple averages out exactly, as in
analysis.ripple). The response's 10 % (90 %) time is the first instant after
the step at which the signal has covered 10 % (90 %) of the change from the
start to the end value, interpolated linearly between samples; the 10-90 %
rise time is their difference (a fall time for a falling response: it is a
positive duration either way). For a first-order lag with time constant tau
the 10 % and 90 % times are tau ln(10/9) and tau ln 10, and the rise time
tau ln 9 = 2.197 tau.

    response = step_response(t, alpha, step_time=0.1, settle=0.25, window=0.08)
    response.start, response.end, response.time_low, response.time_high,
    response.rise_time, response.minimum, response.maximum
    asymmetry(up, down)   # up.rise_time / down.rise_time: > 1, upstroke slower

All times in seconds, values in the signal's unit. Inputs that cannot give a
figure (a window outside the data by more than one sample interval, a
response that never reaches the 90 % level within the settle window, no
change at all) raise ValueError with the reason.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class StepResponse:
    """The figures of one step of a signal (times relative to the step, seconds)."""

    step_time: float   # when the input stepped (absolute)
    settle: float      # how long after the step the end value is taken
    start: float       # mean over the window that ends at step_time
    end: float         # mean over the window that ends at step_time + settle
    time_low: float    # time after the step at which the signal covers `low` of the change
    time_high: float   # same for `high`
    low: float         # 0.1 for the 10-90 % time
    high: float        # 0.9
    minimum: float     # excursion of the signal in [step_time, step_time + settle]
    maximum: float

    @property
    def rise_time(self) -> float:
        """The 10-90 % time (a positive duration, for rising and falling responses)."""
        return self.time_high - self.time_low

    @property
    def rising(self) -> bool:
        return self.end > self.start


def _arrays(t, y):
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if t.ndim != 1 or t.shape != y.shape or len(t) < 2:
        raise ValueError("time and signal must be 1-D arrays of the same length (>= 2)")
    if np.any(np.diff(t) <= 0):
        raise ValueError("time must be strictly increasing")
    if not np.all(np.isfinite(y)):
        raise ValueError("the signal has non-finite values")
    return t, y


def _check_inside(t, start: float, end: float, what: str) -> None:
    """A window must lie inside the data; it may overrun either end by one sample
    interval (an output grid can stop one interval short of t_end), and is then
    clipped to the data by the callers."""
    if start < t[0] - (t[1] - t[0]) * 1.000001 or end > t[-1] + (t[-1] - t[-2]) * 1.000001:
        raise ValueError(f"{what} [{start:.6g}, {end:.6g}] s is outside the data "
                         f"[{t[0]:.6g}, {t[-1]:.6g}] s")


def window_mean(t, y, start: float, end: float) -> float:
    """Time-weighted mean of y over [start, end] (trapezoids, ends interpolated)."""
    t, y = _arrays(t, y)
    if not end > start:
        raise ValueError(f"the window [{start:.6g}, {end:.6g}] s is empty")
    _check_inside(t, start, end, "the averaging window")
    start, end = max(start, t[0]), min(end, t[-1])
    inside = (t > start) & (t < end)
    times = np.concatenate(([start], t[inside], [end]))
    values = np.interp(times, t, y)
    return float(np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(times)) / (end - start))


def value_before(t, y, step_time: float, window: float) -> float:
    """The start value: mean of y over [step_time - window, step_time]."""
    return window_mean(t, y, step_time - window, step_time)


def value_after(t, y, step_time: float, settle: float, window: float) -> float:
    """The end value: mean of y over [step_time + settle - window, step_time + settle]."""
    if not 0 < window <= settle:
        raise ValueError(f"the averaging window ({window:.6g} s) must be positive and no "
                         f"longer than the settle window ({settle:.6g} s)")
    return window_mean(t, y, step_time + settle - window, step_time + settle)


def excursion(t, y, start: float, end: float) -> tuple[float, float]:
    """(min, max) of y over [start, end], samples and interpolated ends."""
    t, y = _arrays(t, y)
    if not end > start:
        raise ValueError(f"the window [{start:.6g}, {end:.6g}] s is empty")
    _check_inside(t, start, end, "the excursion window")
    start, end = max(start, t[0]), min(end, t[-1])
    inside = (t >= start) & (t <= end)
    values = np.concatenate((np.interp([start, end], t, y), y[inside]))
    return float(values.min()), float(values.max())


def crossing_time(t, y, step_time: float, settle: float, level: float,
                  rising: bool) -> float:
    """Time after step_time at which y first reaches `level` (from below when
    rising, from above when falling) within the settle window, interpolated
    linearly between the samples around the crossing."""
    t, y = _arrays(t, y)
    _check_inside(t, step_time, step_time + settle, "the settle window")
    first = int(np.searchsorted(t, step_time, side="left"))
    last = int(np.searchsorted(t, step_time + settle, side="right"))
    segment_t, segment_y = t[first:last], y[first:last]
    reached = segment_y >= level if rising else segment_y <= level
    if not reached.any():
        raise ValueError(f"the signal does not reach {level:.6g} within {settle:.6g} s after "
                         f"the step at {step_time:.6g} s")
    k = int(np.argmax(reached))
    if k == 0:  # already there at the first sample after the step: interpolate from the step
        if first == 0 or not (y[first - 1] < level if rising else y[first - 1] > level):
            return float(segment_t[0] - step_time)
        before_t, before_y = t[first - 1], y[first - 1]
    else:
        before_t, before_y = segment_t[k - 1], segment_y[k - 1]
    after_t, after_y = segment_t[k], segment_y[k]
    fraction = (level - before_y) / (after_y - before_y)
    return float(max(before_t + fraction * (after_t - before_t), step_time) - step_time)


def step_response(t, y, step_time: float, settle: float, window: float,
                  low: float = 0.1, high: float = 0.9) -> StepResponse:
    """All figures of one step: start and end values, the low/high-fraction times
    after the step, and the excursion within the settle window."""
    if not 0 <= low < high <= 1:
        raise ValueError(f"the fractions must satisfy 0 <= low < high <= 1, got {low}, {high}")
    if not settle > 0:
        raise ValueError(f"the settle window must be positive, got {settle:.6g} s")
    t, y = _arrays(t, y)
    start = value_before(t, y, step_time, window)
    end = value_after(t, y, step_time, settle, window)
    change = end - start
    scale = max(np.max(np.abs(y)), np.finfo(float).tiny)
    if abs(change) <= 1e-12 * scale:
        raise ValueError(f"the signal does not change across the step at {step_time:.6g} s "
                         f"(start {start:.6g}, end {end:.6g})")
    rising = change > 0
    time_low = crossing_time(t, y, step_time, settle, start + low * change, rising)
    time_high = crossing_time(t, y, step_time, settle, start + high * change, rising)
    minimum, maximum = excursion(t, y, step_time, step_time + settle)
    return StepResponse(step_time, settle, start, end, time_low, time_high, low, high,
                        minimum, maximum)


def asymmetry(upstroke: StepResponse, destroke: StepResponse) -> float:
    """The upstroke/destroke asymmetry: ratio of their 10-90 % times (> 1 when the
    upstroke is slower, as section 13.3 expects: about 2-3)."""
    if destroke.rise_time <= 0:
        raise ValueError("the destroke has no positive 10-90 % time")
    return upstroke.rise_time / destroke.rise_time


__all__ = ["StepResponse", "asymmetry", "crossing_time", "excursion", "step_response",
           "value_after", "value_before", "window_mean"]
