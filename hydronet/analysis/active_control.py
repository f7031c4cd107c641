"""Figures of the active ripple control (PUMP_MODEL.md §10.2, §10.5, §13.4 AC-0..AC-5).

One job: from a run with active control on and a reference run without it,
at the same operating point, say what the control did. The ripple figures
themselves (window of the last whole revolutions, shaft-order spectrum, swash
amplitude, reduction) come from :mod:`hydronet.analysis.ripple`; this module
adds what only the active-control study needs:

* the maximum upstroke and destroke slopes of the swash angle and their
  ratio (AC-2, seed Fig. 17): :func:`swash_slopes`;
* the f_r lock check (AC-0: the fundamental of u_AC and of the swash
  oscillation at exactly shaft order N): :func:`order_lock`;
* the phase conversion phi_p = psi - psi_p1 of §10.2: :func:`phase_shift`;
* the figures of one run (:func:`run_figures`, or :func:`figures_of_result`
  on a hydronet Result), the comparison of a controlled run with its
  reference (:func:`compare`: p_d ptp and fundamental reductions, swash half
  ptp and fundamental, phi_p, mean swash-angle rise and pump-flow rise of
  AC-5) and the best phase of a scan (:func:`best_phase`);
* :func:`active_control_statistic`, a top-level function of a Result for
  ``hydronet.sweep.sweep(..., statistic=...)``, so that a psi or U_AC scan
  sends back only these figures, not trajectories.

Conventions are those of :mod:`hydronet.analysis.ripple`: SI units (angles
in rad, slopes in rad/s, pressures in Pa, flows in m^3/s), shaft angle
theta_sh = shaft_speed t (piston 1 at BDC at t = 0), sine phases
``x ~ mean + A_k sin(k theta_sh + phase_k)``. Swash angle alpha grows with
displacement: an **upstroke** is d(alpha)/dt > 0 (actuator draining), a
**destroke** d(alpha)/dt < 0 (u_AC > 0, actuator pressurised, §9).
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .ripple import (
    PeriodicSteadyResult,
    RippleMetrics,
    ShaftWindow,
    SwashAmplitude,
    order_spectrum,
    periodic_steady,
    reduction,
    resample_on_shaft_angle,
    ripple_metrics,
    shaft_window,
    swash_amplitude,
)

__all__ = [
    "REFERENCE_DENSITY",
    "SEED_SIGNALS",
    "ControlComparison",
    "OrderLock",
    "RunFigures",
    "SwashSlopes",
    "active_control_statistic",
    "best_phase",
    "compare",
    "figures_of_result",
    "order_lock",
    "phase_shift",
    "run_figures",
    "swash_slopes",
]

# Names of the signals in the circuits/seed/A1_*.yaml cases (and V1.yaml).
SEED_SIGNALS = {
    "delivery_pressure": "delivery.p",                   # p_d = p_2M (A22)
    "swash_angle": "swash_plate.phi",                    # alpha
    "pump_mass_flow": "pump.delivery_passage.m_flow",    # pump outlet mass flow, kg/s
    "command": "active_control_gate.output",             # u_AC as applied (after the t_on switch)
    "shaft_speed": "pump.shaft_speed",                   # parameters of the run
    "pistons": "pump.pistons",
    "phase": "active_control_phase",                     # psi
    "amplitude": ("active_control_amplitude", "swash_oscillation_amplitude"),  # U_AC or Delta alpha
}
# Density that turns the pump's mass flow into a volumetric flow: rho at 150 bar
# of the section 11.1 oil (PUMP_MODEL.md section 1 table: 868.0 kg/m^3), the
# delivery-hose density of case V1/A1.
REFERENCE_DENSITY = 868.0


# --------------------------------------------------------------------------
# swash slopes (AC-2)
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class SwashSlopes:
    """Largest swash-angle rates over the window, rad/s, both >= 0.

    ``max_upstroke_slope`` = max d(alpha)/dt, ``max_destroke_slope`` =
    max(-d(alpha)/dt); ``ratio`` = upstroke / destroke (AC-2: < 1 in the real
    case, prototype 0.74-0.80; about 1 with the stiff spring).
    """

    max_upstroke_slope: float
    max_destroke_slope: float
    window: ShaftWindow

    @property
    def ratio(self) -> float:
        if self.max_destroke_slope == 0:
            raise ValueError("the swash angle never decreases in the window, so the "
                             "upstroke/destroke ratio is undefined: check the signal and window")
        return self.max_upstroke_slope / self.max_destroke_slope


def swash_slopes(t, swash_angle, shaft_speed, revolutions=2, *, t_end=None) -> SwashSlopes:
    """Max upstroke and destroke slopes of the swash angle over the last whole revolutions.

    The rate is the second-order finite difference of the raw samples
    (``numpy.gradient`` on the non-uniform time grid), which is exact on the
    straight parts of a piecewise-linear angle; store the solution densely
    (output_interval 1e-5 s at 225 Hz gives 440 samples per period).
    """
    window = shaft_window(t, shaft_speed, revolutions, t_end)
    part = window.indices
    time = np.asarray(t, dtype=float)[part]
    angle = np.asarray(swash_angle, dtype=float)[part]
    if time.size < 3:
        raise ValueError(f"only {time.size} samples in the window; at least 3 are needed for "
                         "a slope: store the solution more densely")
    if not np.all(np.isfinite(angle)):
        raise ValueError("the swash angle has non-finite values in the window: check that the "
                         "simulation succeeded")
    rate = np.gradient(angle, time)
    return SwashSlopes(max(float(rate.max()), 0.0), max(float(-rate.min()), 0.0), window)


# --------------------------------------------------------------------------
# f_r lock (AC-0)
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class OrderLock:
    """Where a signal's oscillation sits in the shaft-order spectrum.

    ``dominant_order`` is the non-zero shaft order of largest amplitude;
    ``locked`` is True when it is the expected order (N, the pump
    fundamental f_r = n N / 60). ``sideband`` = the larger of the amplitudes
    at orders N - 1 and N + 1 over the amplitude at N: about 0 for content
    locked to the shaft, larger for a frequency that is near but not at f_r
    or for a drifting mean.
    """

    expected_order: int
    dominant_order: int
    frequency: float            # Hz of the dominant order
    amplitude: float            # amplitude at the expected order
    dominant_amplitude: float   # amplitude at the dominant order
    sideband: float

    @property
    def locked(self) -> bool:
        return self.dominant_order == self.expected_order


def order_lock(t, signal, shaft_speed, pistons, revolutions=2, *, t_end=None,
               max_order=None, points_per_revolution=2048, detrend=True) -> OrderLock:
    """AC-0: is the signal's fundamental at exactly shaft order N (= pistons)?

    The spectrum is ripple.order_spectrum over the last whole revolutions, up
    to ``max_order`` (default 4 N: the square wave's 3rd harmonic at 3 N
    stays below its fundamental). With ``detrend`` (default) the drift of
    the mean is removed first: the straight line fitted to the means of the
    window's revolutions (zero for a periodic signal, the exact slope for a
    ramp), so that a mean that is still drifting (the swash angle sagging
    after active control is switched on) does not leak into the low orders
    and hide the oscillation. With one revolution there is no drift to fit.
    """
    pistons = int(pistons)
    if pistons < 1:
        raise ValueError(f"pistons must be >= 1, got {pistons}")
    max_order = 4 * pistons if max_order is None else int(max_order)
    if max_order < pistons + 1:
        raise ValueError(f"max_order = {max_order} must exceed the expected order {pistons}")
    values = np.asarray(signal, dtype=float)
    if detrend:
        values = values - _drift(t, values, shaft_speed, revolutions, t_end,
                                 points_per_revolution)
    spectrum = order_spectrum(t, values, shaft_speed, revolutions, max_order,
                              points_per_revolution=points_per_revolution, t_end=t_end)
    amplitude = spectrum.amplitude
    dominant = int(np.argmax(amplitude[1:]) + 1)
    at_order = float(amplitude[pistons])
    neighbours = max(float(amplitude[pistons - 1]) if pistons > 1 else 0.0,
                     float(amplitude[pistons + 1]))
    sideband = neighbours / at_order if at_order > 0 else math.inf
    return OrderLock(pistons, dominant, float(spectrum.frequency[dominant]), at_order,
                     float(amplitude[dominant]), sideband)


def _drift(t, values, shaft_speed, revolutions, t_end, points_per_revolution):
    """The line through the per-revolution means of the window, evaluated at t (0 if 1 rev)."""
    time = np.asarray(t, dtype=float)
    if int(revolutions) < 2:
        return np.zeros_like(time)
    samples = resample_on_shaft_angle(time, values, shaft_speed, revolutions,
                                      points_per_revolution, t_end=t_end)
    means = samples.values.reshape(int(revolutions), -1).mean(axis=1)
    period = 2.0 * math.pi / float(shaft_speed)
    start = float(samples.shaft_angle[0]) / float(shaft_speed)
    centres = start + period * (np.arange(int(revolutions)) + 0.5)
    slope = np.polyfit(centres - centres.mean(), means, 1)[0]
    return slope * (time - centres.mean())


# --------------------------------------------------------------------------
# phase conversion (section 10.2)
# --------------------------------------------------------------------------

def phase_shift(phase, pressure_fundamental_phase):
    """phi_p = psi - psi_p1 wrapped to [0, 2 pi): the command phase with respect to p_d.

    psi is the phase of u_AC = U_AC S(N theta_sh + psi); psi_p1 the phase of the
    uncontrolled p_d fundamental, p_d ~ p_bar + P_1 sin(N theta_sh + psi_p1)
    (RippleMetrics.fundamental_phase of the reference run). phi_p = 0 means the
    destroke command (u_AC > 0) coincides with the positive half-wave of the
    pressure fundamental (PUMP_MODEL.md §10.2). Scalars or arrays.
    """
    shift = np.mod(np.asarray(phase, dtype=float) - float(pressure_fundamental_phase),
                   2.0 * math.pi)
    shift = np.where(np.isclose(shift, 2.0 * math.pi, rtol=0.0, atol=1e-12), 0.0, shift)
    return float(shift) if shift.ndim == 0 else shift


# --------------------------------------------------------------------------
# one run
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class RunFigures:
    """The active-control figures of one run over the last whole revolutions (SI)."""

    shaft_speed: float
    pistons: int
    pressure: RippleMetrics          # p_d: mean, ptp, harmonics and phases
    swash: SwashAmplitude            # alpha: mean, half ptp, fundamental
    slopes: SwashSlopes              # AC-2
    swash_lock: OrderLock            # AC-0, the swash oscillation
    command_lock: OrderLock | None   # AC-0, u_AC (None when no command was given)
    command_peak: float | None       # max |u_AC| in the window (U_AC when switched on)
    pump_flow: float | None          # mean volumetric pump flow, m^3/s
    pressure_settled: PeriodicSteadyResult | None  # consecutive revolutions of p_d repeat?
    phase: float | None = None       # psi of the run, rad
    amplitude: float | None = None   # U_AC (or Delta alpha of the ideal-kinematic case)


def run_figures(t, delivery_pressure, swash_angle, shaft_speed, pistons, revolutions=2, *,
                command=None, pump_flow=None, phase=None, amplitude=None,
                t_end=None) -> RunFigures:
    """Figures of one run: p_d ripple, swash amplitude, slopes, f_r lock, mean flow."""
    options = {"t_end": t_end}
    pressure = ripple_metrics(t, delivery_pressure, shaft_speed, pistons, revolutions, **options)
    swash = swash_amplitude(t, swash_angle, shaft_speed, pistons, revolutions, **options)
    slopes = swash_slopes(t, swash_angle, shaft_speed, revolutions, **options)
    swash_lock = order_lock(t, swash_angle, shaft_speed, pistons, revolutions, **options)
    command_lock = command_peak = None
    if command is not None:
        command_lock = order_lock(t, command, shaft_speed, pistons, revolutions, **options)
        command_peak = float(np.max(np.abs(np.asarray(command, dtype=float)[pressure.window.indices])))
    flow = None
    if pump_flow is not None:
        flow = ripple_metrics(t, pump_flow, shaft_speed, pistons, revolutions, **options).mean
    settled = (periodic_steady(t, delivery_pressure, shaft_speed, revolutions, t_end=t_end)
               if revolutions >= 2 else None)
    return RunFigures(float(shaft_speed), int(pistons), pressure, swash, slopes, swash_lock,
                      command_lock, command_peak, flow, settled,
                      None if phase is None else float(phase),
                      None if amplitude is None else float(amplitude))


def figures_of_result(result, revolutions=2, *, t_end=None, density=REFERENCE_DENSITY,
                      signals=None) -> RunFigures:
    """run_figures on a hydronet Result of a circuits/seed case (V1, A1_*).

    Shaft speed, piston count, psi and U_AC (or Delta alpha) are read from the
    run's parameters; the signal names are SEED_SIGNALS unless ``signals``
    overrides some. The command is used when the result has it (not in V1 or
    the ideal-kinematic case); the pump flow is the pump's outlet mass flow
    over ``density``.
    """
    names = {**SEED_SIGNALS, **(signals or {})}
    parameters = result.parameters
    for key in ("shaft_speed", "pistons"):
        if names[key] not in parameters:
            raise ValueError(f"the result has no parameter '{names[key]}' ({key}); pass "
                             f"signals={{'{key}': NAME}} with the name of the pump's {key}")
    amplitude_names = names["amplitude"]
    if isinstance(amplitude_names, str):
        amplitude_names = (amplitude_names,)
    amplitude = next((parameters[n] for n in amplitude_names if n in parameters), None)
    command = result[names["command"]] if names["command"] in result else None  # noqa: SIM401 (Result has no get)
    flow = (result[names["pump_mass_flow"]] / float(density)
            if names["pump_mass_flow"] in result else None)
    return run_figures(result.t, result[names["delivery_pressure"]], result[names["swash_angle"]],
                       parameters[names["shaft_speed"]], round(parameters[names["pistons"]]),
                       revolutions, command=command, pump_flow=flow,
                       phase=parameters.get(names["phase"]), amplitude=amplitude, t_end=t_end)


def active_control_statistic(result) -> RunFigures:
    """figures_of_result over the last 2 revolutions: the statistic of a psi / U_AC sweep.

    ``hydronet.sweep.sweep(path, cases, statistic=active_control_statistic, ...)``.
    """
    return figures_of_result(result)


# --------------------------------------------------------------------------
# controlled run against the reference
# --------------------------------------------------------------------------

@dataclass(frozen=True)
class ControlComparison:
    """A controlled run against its uncontrolled reference at the same operating point."""

    on: RunFigures
    off: RunFigures

    @property
    def peak_to_peak_reduction(self) -> float:
        """1 - ptp_on / ptp_off of p_d (0.41 = 41 % smaller; negative = larger)."""
        return reduction(self.on.pressure.peak_to_peak, self.off.pressure.peak_to_peak)

    @property
    def fundamental_reduction(self) -> float:
        """1 - P1_on / P1_off of the p_d amplitude at f_r (A23: report both)."""
        return reduction(self.on.pressure.fundamental_amplitude,
                         self.off.pressure.fundamental_amplitude)

    @property
    def phase_shift(self) -> float | None:
        """phi_p = psi - psi_p1 (rad, [0, 2 pi)), psi_p1 from the reference p_d (§10.2)."""
        if self.on.phase is None:
            return None
        return phase_shift(self.on.phase, self.off.pressure.fundamental_phase)

    @property
    def mean_pressure_change(self) -> float:
        """Mean p_d on minus off, Pa (§13.4 "mean p_d held?")."""
        return self.on.pressure.mean - self.off.pressure.mean

    @property
    def mean_swash_angle_rise(self) -> float:
        """Mean swash angle on minus off, rad (AC-5: the prototype's stiff case rises 1.1-2.7 deg)."""
        return self.on.swash.mean - self.off.swash.mean

    @property
    def pump_flow_rise(self) -> float | None:
        """Mean pump flow on minus off, m^3/s (AC-5: 83.7 -> 91-100 L/min in the prototype)."""
        if self.on.pump_flow is None or self.off.pump_flow is None:
            return None
        return self.on.pump_flow - self.off.pump_flow


def compare(on: RunFigures, off: RunFigures) -> ControlComparison:
    """Controlled run against the reference; both must be at the same shaft speed and N."""
    if not math.isclose(on.shaft_speed, off.shaft_speed, rel_tol=1e-9) or on.pistons != off.pistons:
        raise ValueError(
            f"the runs are not at the same operating point: shaft speed {on.shaft_speed:g} vs "
            f"{off.shaft_speed:g} rad/s, {on.pistons} vs {off.pistons} pistons: compare a "
            "controlled run with the uncontrolled run of the same circuit and speed")
    return ControlComparison(on, off)


def best_phase(runs: Sequence[RunFigures], reference: RunFigures,
               criterion: str = "fundamental") -> tuple[int, ControlComparison]:
    """The scan point with the largest p_d reduction: (index into runs, its comparison).

    ``criterion`` is "fundamental" (the f_r amplitude) or "peak_to_peak"; the
    two optima need not coincide (§13.4).
    """
    if criterion not in ("fundamental", "peak_to_peak"):
        raise ValueError(f"criterion must be 'fundamental' or 'peak_to_peak', got {criterion!r}")
    if not runs:
        raise ValueError("best_phase needs at least one run of the scan")
    comparisons = [compare(run, reference) for run in runs]
    key = (lambda c: c.fundamental_reduction) if criterion == "fundamental" \
        else (lambda c: c.peak_to_peak_reduction)
    index = max(range(len(comparisons)), key=lambda k: key(comparisons[k]))
    return index, comparisons[index]
