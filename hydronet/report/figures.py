"""Measuring the figures of one run: ripple figures over the last whole revolutions
(hydronet.analysis.ripple), step figures (hydronet.analysis.steps, PUMP_MODEL.md
13.3) and active-control figures (hydronet.analysis.active_control, 13.4).
"""
from __future__ import annotations

import math

from ..analysis import ripple, steps
from ..errors import SchemaError, did_you_mean
from ..units import to_si
from .checks import ACTIVE_CONTROL_FIGURES, STEP_FIGURES, Check


def measure(result, check: Check, window: dict) -> float:
    """The figure of one check on one result, in the check's unit."""
    value = _figure_value(result, check, window)
    if check.denominator is not None:
        denominator = _figure_value(result, check.denominator, window)
        if denominator == 0:
            raise ValueError(f"the denominator of '{check.quantity}' is 0")
        value = value / denominator
    return check.in_unit(value)


def _step_figure(result, check: Check, window: dict) -> float:
    """A step figure in SI (hydronet.analysis.steps); averages over the case's window."""
    shaft_speed = to_si(window["shaft_speed"], "rad/s", name="shaft_speed")
    averaging = int(window.get("revolutions", 2)) * 2 * math.pi / shaft_speed
    t, values, step = result.t, result[check.variable], check.step_time
    if check.figure == "value_before":
        return steps.value_before(t, values, step, averaging)
    if check.figure == "value_after":
        return steps.value_after(t, values, step, check.settle, averaging)
    if check.figure in ("excursion_min", "excursion_max"):
        low, high = steps.excursion(t, values, step, step + check.settle)
        return low if check.figure == "excursion_min" else high
    response = steps.step_response(t, values, step, check.settle, averaging)
    return {"time_10": response.time_low, "time_90": response.time_high,
            "rise_time": response.rise_time}[check.figure]


def _figure_value(result, check: Check, window: dict) -> float:
    """The figure of one check (its numerator, or its denominator), in SI."""
    if check.variable not in result:
        raise SchemaError(f"check '{check.quantity}' measures '{check.variable}', which the "
                          "result does not have." + did_you_mean(check.variable, result.names),
                          location=check.location)
    if check.figure in STEP_FIGURES:
        return _step_figure(result, check, window)
    values = result[check.variable]
    shaft_speed = to_si(window["shaft_speed"], "rad/s", name="shaft_speed")
    pistons = int(window["pistons"])
    revolutions = int(window.get("revolutions", 2))
    if check.figure == "final":
        value = float(values[-1])
    elif check.figure in ACTIVE_CONTROL_FIGURES:
        value = _active_control_figure(result.t, values, check.figure, shaft_speed, pistons,
                                       revolutions, check.revolutions)
    else:
        metrics = ripple.ripple_metrics(result.t, values, shaft_speed, pistons, revolutions,
                                        orders=(check.order,) if check.order else ())
        value = {"mean": metrics.mean, "ptp": metrics.peak_to_peak,
                 "half_ptp": metrics.peak_to_peak / 2, "rms": metrics.rms,
                 "order": metrics.amplitudes.get(check.order)}.get(check.figure)
        if check.figure in ("min", "max"):
            window_values = values[result.t >= metrics.window.start_time]
            value = float(window_values.min() if check.figure == "min" else window_values.max())
    return value


def _active_control_figure(t, values, figure, shaft_speed, pistons, revolutions,
                           drift_revolutions=None) -> float:
    """A figure of one run of the active-control study, in SI (PUMP_MODEL.md 10.5, 13.4).

    upstroke_slope / destroke_slope: max d(x)/dt and max -d(x)/dt over the window
    (AC-2), slope_ratio their ratio; dominant_order: the shaft order of the largest
    oscillation of x, drift removed (AC-0: N for a signal locked to f_r); drift: the
    trend per revolution of the mean or of the peak-to-peak of x over the window's
    revolutions, or the last drift_revolutions (drift(x, N)), as a fraction of their
    peak-to-peak (ripple.periodic_steady: a periodic window has at most 0.02).
    """
    from ..analysis import active_control
    if figure in ("upstroke_slope", "destroke_slope", "slope_ratio"):
        slopes = active_control.swash_slopes(t, values, shaft_speed, revolutions)
        if figure == "upstroke_slope":
            return slopes.max_upstroke_slope
        return slopes.max_destroke_slope if figure == "destroke_slope" else slopes.ratio
    if figure == "dominant_order":
        return float(active_control.order_lock(t, values, shaft_speed, pistons,
                                               revolutions).dominant_order)
    span = drift_revolutions or revolutions
    if span < 2:
        raise ValueError("drift(name) fits a trend through revolutions: the window needs at "
                         "least 2, or write drift(name, N) with N >= 2")
    settled = ripple.periodic_steady(t, values, shaft_speed, span)
    return max(settled.relative_mean_drift, settled.relative_peak_to_peak_drift)
