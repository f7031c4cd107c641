"""control/TimeTable: a signal read from a table against time, optionally
periodic, checked against the hand interpolation of its points, and a lag
behind it against the first-order closed form."""
import math

import numpy as np
import pytest

import hydronet

CIRCUIT = "circuits/examples/control_time_table.yaml"
POINTS = [(0.0, 0.23), (0.005, 0.48), (0.25, 0.48), (0.255, 0.23), (0.5, 0.23)]


def by_hand(t):
    """The schedule at time t: start 0.1 s, period 0.5 s, linear between points."""
    local = (t - 0.1) % 0.5
    xs, ys = zip(*POINTS)
    return float(np.interp(local, xs, ys))


@pytest.fixture(scope="module")
def result():
    return hydronet.load(CIRCUIT).compile().simulate()


@pytest.mark.parametrize("t", [0.1, 0.1025, 0.105, 0.2, 0.3525, 0.36, 0.6025, 0.604, 1.1])
def test_schedule_is_the_interpolated_table(result, t):
    k = int(np.argmin(abs(result.t - t)))
    assert abs(result.t[k] - t) < 1e-9
    assert result["opening"][k] == pytest.approx(by_hand(t), abs=1e-12)


def test_lag_behind_a_held_value_follows_the_closed_form(result):
    # After the up-ramp ends at 0.105 s the input holds 0.48 until 0.35 s, so
    # y(t) = 0.48 + (y(0.105) - 0.48) exp(-(t - 0.105) / 2 ms).
    k0 = int(np.argmin(abs(result.t - 0.105)))
    y0 = result["filtered"][k0]
    for t in (0.106, 0.11, 0.12):
        k = int(np.argmin(abs(result.t - t)))
        exact = 0.48 + (y0 - 0.48) * math.exp(-(result.t[k] - result.t[k0]) / 2e-3)
        assert result["filtered"][k] == pytest.approx(exact, abs=1e-6)


def test_a_profile_with_falling_times_is_refused(tmp_path):
    text = open(CIRCUIT).read().replace("[250 ms, 0.48]", "[2 ms, 0.48]")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(hydronet.HydronetError, match="must increase strictly"):
        hydronet.load(bad)
