"""Tests of hydronet.analysis.steps against closed forms.

- A first-order lag y = A (1 - exp(-(t - t_s)/tau)) reaches 10 % and 90 % of
  its change at tau ln(10/9) and tau ln 10 after the step: a 10-90 % time of
  tau ln 9.
- A second-order step response (zeta = 0.5) has crossing times that are the
  roots of its closed form (found here with brentq on the formula, not on the
  samples) and an overshoot exp(-zeta pi / sqrt(1 - zeta^2)) at
  t_p = pi / omega_d.
- A ramp of duration D is at 10 % and 90 % at 0.1 D and 0.9 D exactly
  (linear interpolation is exact on it), and its window mean is its midpoint.
Tolerances are stated at each check, with the reason.
"""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from hydronet.analysis.steps import (
    asymmetry,
    crossing_time,
    excursion,
    step_response,
    value_after,
    value_before,
    window_mean,
)

STEP = 0.1  # s, time of the input step in every signal below
DT = 1e-5   # s, sampling interval (the seed circuits' output_interval)


def grid(end, step):
    """Sample times 0, step, ..., end (inclusive)."""
    return np.arange(0, end + step / 2, step)


def first_order(t, start, end, tau, step=STEP):
    y = np.full_like(t, start)
    after = t >= step
    y[after] = end + (start - end) * np.exp(-(t[after] - step) / tau)
    return y


def test_first_order_lag_rise_time_is_tau_ln9():
    tau = 5e-3
    t = grid(STEP + 0.2, DT)
    y = first_order(t, 2.0, 7.0, tau)
    response = step_response(t, y, STEP, settle=0.2, window=0.02)
    # start: exact (constant); end: exp(-40) of the change is left, far below 1e-12
    assert response.start == pytest.approx(2.0, abs=1e-12)
    assert response.end == pytest.approx(7.0, rel=1e-12)
    # crossing times by linear interpolation between samples DT = tau/500 apart: the chord
    # error of an exponential, over its slope, is below (DT/tau)^2 / 8 = 5e-7 of tau
    chord = (DT / tau) ** 2 / 8 * tau
    assert response.time_low == pytest.approx(tau * math.log(10 / 9), abs=chord)
    assert response.time_high == pytest.approx(tau * math.log(10), abs=chord)
    assert response.rise_time == pytest.approx(tau * math.log(9), abs=2 * chord)
    assert response.rising
    # excursion of a monotonic response: its start and (nearly) end values
    assert response.minimum == pytest.approx(2.0, abs=1e-12)
    assert response.maximum == pytest.approx(7.0, rel=1e-12)


def test_falling_first_order_lag_gives_a_positive_fall_time():
    tau = 2e-3
    t = grid(STEP + 0.1, DT)
    y = first_order(t, 12.7, 6.4, tau)
    response = step_response(t, y, STEP, settle=0.1, window=0.01)
    assert not response.rising
    chord = (DT / tau) ** 2 / 8 * tau  # as above: 3e-6 of tau at DT = tau/200
    assert response.rise_time == pytest.approx(tau * math.log(9), abs=2 * chord)


def test_asymmetry_of_two_lags_is_their_time_constant_ratio():
    # up with tau 10 ms, down with tau 5 ms: ratio 2 (both 10-90 % times are tau ln 9)
    t = grid(0.6, DT)
    up = first_order(t, 6.4, 12.7, 10e-3, step=0.1)
    signal = np.where(t < 0.35, up, first_order(t, 12.7, 6.4, 5e-3, step=0.35))
    upstroke = step_response(t, signal, 0.1, settle=0.25, window=0.04)
    destroke = step_response(t, signal, 0.35, settle=0.25, window=0.04)
    # the up response has at most 6.3 exp(-0.21/0.01) = 5e-9 of its change left in the
    # window [0.31, 0.35] s before the second step
    assert upstroke.end == pytest.approx(12.7, abs=1e-8)
    assert destroke.start == pytest.approx(12.7, abs=1e-8)
    # each 10-90 % time is within 2 (DT/tau)^2/8 tau of tau ln 9: 1.3e-5 relative at 5 ms
    assert asymmetry(upstroke, destroke) == pytest.approx(2.0, rel=3e-5)


def test_second_order_step_response_crossings_and_overshoot():
    zeta, omega = 0.5, 2 * math.pi * 20  # 20 Hz natural frequency
    omega_d = omega * math.sqrt(1 - zeta ** 2)
    phase = math.acos(zeta)

    def exact(tau):  # unit step response of omega^2 / (s^2 + 2 zeta omega s + omega^2)
        return 1 - np.exp(-zeta * omega * tau) / math.sqrt(1 - zeta ** 2) * np.sin(
            omega_d * tau + phase)

    t = grid(STEP + 0.5, DT)
    y = np.where(t >= STEP, exact(np.clip(t - STEP, 0, None)), 0.0)
    response = step_response(t, y, STEP, settle=0.5, window=0.05)
    t_peak = math.pi / omega_d
    t10 = brentq(lambda tau: exact(tau) - 0.1, 1e-9, t_peak)
    t90 = brentq(lambda tau: exact(tau) - 0.9, 1e-9, t_peak)
    # end: exp(-zeta omega 0.45 s) = 5e-13 of ringing is left in the last window
    assert response.end == pytest.approx(1.0, abs=1e-10)
    # chord error between samples 1e-5 s apart: below 1e-7 s here (the curvature is small
    # next to the slope at both levels)
    assert response.time_low == pytest.approx(t10, abs=1e-7)
    assert response.time_high == pytest.approx(t90, abs=1e-7)
    # overshoot: the sampled maximum misses the true peak by at most the curvature term
    # omega^2 (DT/2)^2 / 2 of the amplitude, 2e-7
    assert response.maximum == pytest.approx(1 + math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2)),
                                             abs=1e-6)
    assert response.minimum == pytest.approx(0.0, abs=1e-12)


def test_ramp_crossings_and_window_mean_are_exact():
    duration, height = 0.02, 4.0
    t = grid(STEP + 0.1, STEP / 3001)  # a grid that hits the step but not the crossings
    y = height * np.clip((t - STEP) / duration, 0, 1)
    response = step_response(t, y, STEP, settle=0.1, window=0.05)
    # linear interpolation is exact on a linear signal: only rounding error remains
    assert response.time_low == pytest.approx(0.1 * duration, abs=1e-12)
    assert response.time_high == pytest.approx(0.9 * duration, abs=1e-12)
    assert response.rise_time == pytest.approx(0.8 * duration, abs=1e-12)
    # the trapezoid mean of the ramp over [STEP, STEP + duration / 2] (both ends on straight
    # pieces) is its midpoint value, height / 4
    assert window_mean(t, y, STEP, STEP + duration / 2) == pytest.approx(height / 4, abs=1e-12)


def test_start_and_end_values_average_a_ripple_over_whole_periods():
    # a 225 Hz ripple of 0.05 on a lag: means over whole ripple periods remove it exactly
    # (up to the trapezoid error of a sine at 1e-5 s steps, (omega DT)^2 / 12 ~ 2e-4 of
    # its amplitude per window end, well under 1e-6 absolute)
    t = grid(0.5, DT)
    period = 1 / 225
    lag = first_order(t, 6.4, 12.7, 10e-3)
    y = lag + 0.05 * np.sin(2 * math.pi * 225 * t)
    window = 18 * period  # two revolutions of a 9-piston pump at 1500 r/min
    assert value_before(t, y, STEP, window) == pytest.approx(6.4, abs=1e-6)
    assert value_after(t, y, STEP, 0.3, window) == pytest.approx(12.7, abs=1e-6)
    response = step_response(t, y, STEP, settle=0.3, window=window)
    # the ripple shifts a crossing by at most its amplitude over the slope of the lag at
    # the level less the ripple's largest slope: 0.05 / (567 - 71) s
    slope_low = 6.3 * 0.9 / 10e-3
    slope_ripple = 2 * math.pi * 225 * 0.05
    assert response.time_low == pytest.approx(10e-3 * math.log(10 / 9),
                                              abs=0.05 / (slope_low - slope_ripple))


def test_excursion_of_a_sine_in_a_window():
    t = grid(0.1, DT)
    y = 3 + 2 * np.sin(2 * math.pi * 50 * t)
    low, high = excursion(t, y, 0.0, 0.1)
    assert low == pytest.approx(1.0, abs=1e-5)   # the samples miss the peak by < 2e-5 rad
    assert high == pytest.approx(5.0, abs=1e-5)
    # a window inside a quarter period: its ends (interpolated), not the peak
    low, high = excursion(t, y, 0.0, 0.002)
    assert low == pytest.approx(3.0, abs=1e-12)
    assert high == pytest.approx(3 + 2 * math.sin(2 * math.pi * 50 * 0.002), abs=1e-6)


def test_crossing_between_the_step_and_the_first_sample():
    # samples at 0, 1, 2 ms; the step at 0.5 ms; already at 1 at the 1 ms sample: the
    # crossing is interpolated from the last sample before the step and clipped to the step
    t = np.array([0.0, 1e-3, 2e-3])
    y = np.array([0.0, 1.0, 1.0])
    assert crossing_time(t, y, 5e-4, 1.5e-3, 0.9, rising=True) == pytest.approx(4e-4)


def test_a_window_may_overrun_the_data_by_one_sample_interval():
    # a run whose output grid stops one interval short of t_end (0.59999 s for 0.6 s)
    t = grid(0.6, DT)[:-1]
    y = first_order(t, 0.0, 1.0, 5e-3)
    assert value_after(t, y, 0.4, 0.2, 0.05) == pytest.approx(1.0, abs=1e-12)
    assert excursion(t, y, 0.4, 0.6) == pytest.approx((1.0, 1.0), abs=1e-12)
    with pytest.raises(ValueError, match="outside the data"):
        value_after(t, y, 0.4, 0.2 + 2 * DT, 0.05)


@pytest.mark.parametrize("call, message", [
    (lambda t, y: value_before(t, y, 0.01, 0.05), "outside the data"),
    (lambda t, y: value_after(t, y, 0.1, 0.5, 0.05), "outside the data"),
    (lambda t, y: value_after(t, y, 0.1, 0.05, 0.1), "no longer than the settle window"),
    (lambda t, y: step_response(t, np.zeros_like(t), 0.1, 0.1, 0.05), "does not change"),
    (lambda t, y: crossing_time(t, y, 0.1, 0.1, 100.0, True), "does not reach"),
    (lambda t, y: step_response(t, y, 0.1, 0.1, 0.05, low=0.9, high=0.1), "fractions"),
])
def test_inputs_that_give_no_figure_raise_with_the_reason(call, message):
    t = grid(0.3, 1e-4)
    y = first_order(t, 0.0, 1.0, 5e-3)
    with pytest.raises(ValueError, match=message):
        call(t, y)
