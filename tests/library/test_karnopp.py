"""Karnopp stick-slip friction (../shared/PUMP_MODEL.md section 7, seed Eq. 17)
in the one-part bodies mechanical/translational/MassWithKarnoppFriction and
mechanical/rotational/InertiaWithKarnoppFriction.

References are independent of hydronet: the break-away instant F_s / ramp
rate, the kinetic law written out here and integrated with scipy, and the
closed-form slip velocity of a Coulomb + viscous block under a sinusoidal
force, whose stick and slip instants are computed by hand below. The RHS is
discontinuous, so the circuits set a small max_step (0.2 ms, 0.1 ms).
"""
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

import hydronet

EXAMPLES = Path(__file__).resolve().parents[2] / "circuits" / "examples"


def _simulate(name, **options):
    return hydronet.load(EXAMPLES / f"{name}.yaml").compile().simulate(**options)


def _switches(t, flag):
    """(times where the flag goes 1 -> 0, times where it goes 0 -> 1): the first
    sample after each switch."""
    on = flag > 0.5
    change = np.flatnonzero(on[1:] != on[:-1]) + 1
    released = [t[k] for k in change if not on[k]]
    stuck = [t[k] for k in change if on[k]]
    return np.array(released), np.array(stuck)


# ----------------------------------------------------------------- ramp
MASS, F_STATIC, F_COULOMB = 2.0, 50.0, 30.0          # kg, N, N
STRIBECK, VISCOUS, V_THRESHOLD = 20.0, 10.0, 1e-4    # s/m, N s/m, m/s
RAMP_RATE = 100.0                                    # N/s (Ramp: 200 over 2 s)


@pytest.fixture(scope="module")
def ramp():
    return _simulate("mechanical_karnopp_ramp")


def test_ramp_breaks_away_when_the_force_reaches_the_static_maximum(ramp):
    released, stuck = _switches(ramp.t, ramp["block.sticking"])
    assert len(released) == 1 and len(stuck) == 0, "one break-away, no re-stick under a rising force"
    expected = F_STATIC / RAMP_RATE                  # 0.5 s
    assert abs(released[0] - expected) <= 0.01 * expected  # 1 %, as issue 3 asks
    # The first sample after the switch is at most one max_step (0.2 ms) late.
    assert abs(released[0] - expected) <= 2e-4


def test_ramp_stuck_phase_holds_exactly_still(ramp):
    t, s, v = ramp.t, ramp["block.s"], ramp["block.v"]
    before = t < F_STATIC / RAMP_RATE - 1e-3
    assert before.sum() > 100
    # From rest the stick relaxation dv/dt = -v/tau_st has no source: no creep at all.
    assert np.max(np.abs(s[before])) <= 1e-15
    assert np.max(np.abs(v[before])) <= 1e-15
    # While stuck the contact takes the whole applied force F = 100 N/s * t.
    np.testing.assert_allclose(ramp["block.f_friction"][before], RAMP_RATE * t[before],
                               rtol=1e-12, atol=1e-9)


def _kinetic_friction(v):
    """Karnopp slip law of PUMP_MODEL.md section 7, written out independently."""
    return ((F_COULOMB + (F_STATIC - F_COULOMB) * np.exp(-STRIBECK * np.abs(v))) * np.sign(v)
            + VISCOUS * v)


def test_ramp_slides_with_the_kinetic_law(ramp):
    t, v, a = ramp.t, ramp["block.v"], ramp["block.a"]
    sliding = v >= V_THRESHOLD
    assert sliding.sum() > 100
    force = RAMP_RATE * t[sliding]                   # the ramp, by hand
    expected = (force - _kinetic_friction(v[sliding])) / MASS
    np.testing.assert_allclose(a[sliding], expected, rtol=0, atol=1e-9 * F_STATIC / MASS)
    # Fast enough that the Stribeck term has died out (exp(-20 s/m * v) < 1e-8 for
    # v > 1 m/s): dv/dt = (F - F_c - c v) / m, the plain Coulomb + viscous law.
    fast = v > 1.0
    assert fast.sum() > 50
    plain = (RAMP_RATE * t[fast] - F_COULOMB - VISCOUS * v[fast]) / MASS
    np.testing.assert_allclose(a[fast], plain, rtol=0, atol=1e-6)


STICK_RELAXATION = 1e-3                              # s


def test_ramp_velocity_matches_an_independent_integration(ramp):
    """scipy integrates m dv/dt = F(t) - friction(v) from the break-away instant
    (v = 0 at t = F_s / rate); in the velocity band the friction is F_s and the
    stick relaxation -v / tau_st acts (the part's documented band law)."""
    def rhs(time, state):
        v = state[0]
        if abs(v) < V_THRESHOLD:
            return [(RAMP_RATE * time - F_STATIC) / MASS - v / STICK_RELAXATION]
        return [(RAMP_RATE * time - _kinetic_friction(v)) / MASS]

    t_break = F_STATIC / RAMP_RATE
    reference = solve_ivp(rhs, (t_break, 1.0), [0.0], method="LSODA", rtol=1e-11, atol=1e-13,
                          max_step=1e-4, dense_output=True)
    late = ramp.t >= 0.6
    expected = reference.sol(ramp.t[late])[0]
    # 1e-5 relative (the end velocity is about 5 m/s): the two runs differ only in
    # where inside one step each crosses the switches at t_break and v = v_threshold
    # (measured: 2e-8).
    np.testing.assert_allclose(ramp["block.v"][late], expected, rtol=1e-5, atol=1e-9)


# ----------------------------------------------------------------- sine
SINE_MASS, SINE_FRICTION, SINE_VISCOUS = 2.0, 50.0, 5.0   # kg, N (static = kinetic), N s/m
AMPLITUDE, FREQUENCY = 62.5, 1.0                           # N, Hz
STICK_TIME = 1e-3                                          # s, stick relaxation
OMEGA = 2 * np.pi * FREQUENCY


def _slip_velocity(t, t_start):
    """Closed form of m v' + c v = F0 sin(w t) - F_s with v(t_start) = 0 (forward slip)."""
    m, c = SINE_MASS, SINE_VISCOUS
    denominator = c * c + (m * OMEGA) ** 2
    a_sin, b_cos = AMPLITUDE * c / denominator, -AMPLITUDE * m * OMEGA / denominator
    particular = lambda x: a_sin * np.sin(OMEGA * x) + b_cos * np.cos(OMEGA * x) - SINE_FRICTION / c
    return particular(t) - particular(t_start) * np.exp(-c * (t - t_start) / m)


def _hand_instants():
    """Break-away where F0 sin(w t) reaches +F_s; stick where the closed-form slip
    velocity returns to zero (checked: |F| < F_s there, so the block holds); then the
    backward half is the mirror image half a period later."""
    t_break = np.arcsin(SINE_FRICTION / AMPLITUDE) / OMEGA
    t_stick = brentq(lambda x: _slip_velocity(x, t_break), t_break + 0.05, t_break + 0.5)
    assert abs(AMPLITUDE * np.sin(OMEGA * t_stick)) < SINE_FRICTION
    half = 0.5 / FREQUENCY
    breaks = [t_break, t_break + half, t_break + 2 * half]
    sticks = [t_stick, t_stick + half, t_stick + 2 * half]
    return np.array(breaks), np.array(sticks)


@pytest.fixture(scope="module")
def sine():
    return _simulate("mechanical_karnopp_sine")


def test_sine_sticks_and_slips_at_the_hand_computed_instants(sine):
    breaks, sticks = _hand_instants()            # 0.1476, 0.6476, 1.1476 / 0.4413, 0.9413, 1.4413 s
    released, stuck = _switches(sine.t, sine["block.sticking"])
    assert len(released) == 3 and len(stuck) == 3, (released, stuck)
    # Break-away: the first sample after the instant, at most one max_step (0.2 ms) late.
    np.testing.assert_allclose(released, breaks, rtol=0, atol=3e-4)
    # Stick: the model sticks when |v| falls below the 0.1 mm/s band, about
    # v_threshold / |dv/dt| = 1e-4 / 14 = 7 us before v = 0, plus one step.
    np.testing.assert_allclose(stuck, sticks, rtol=0, atol=3e-4)


def test_sine_slip_velocity_follows_the_closed_form(sine):
    breaks, sticks = _hand_instants()
    t, v = sine.t, sine["block.v"]
    forward = (t > breaks[0] + 1e-3) & (t < sticks[0] - 1e-3)
    expected = _slip_velocity(t[forward], breaks[0])
    peak = expected.max()                        # 0.673 m/s
    assert np.max(np.abs(v[forward] - expected)) <= 1e-3 * peak
    backward = (t > breaks[1] + 1e-3) & (t < sticks[1] - 1e-3)
    mirrored = -_slip_velocity(t[backward] - 0.5 / FREQUENCY, breaks[0])
    assert np.max(np.abs(v[backward] - mirrored)) <= 1e-3 * peak


def test_sine_stuck_block_does_not_creep(sine):
    """Entering stick from slip at |v| < v_threshold, the block moves at most
    v_threshold * tau_st = 1e-4 m/s * 1 ms = 1e-7 m more; after 25 tau_st
    (25 ms) its speed is below v_threshold exp(-25) < 1.4e-15 m/s: no drift."""
    released, stuck = _switches(sine.t, sine["block.sticking"])
    t, s, v = sine.t, sine["block.s"], sine["block.v"]
    bound = 1e-4 * STICK_TIME
    for start, end in zip(stuck, released[1:]):
        interval = (t >= start) & (t < end)
        drift = np.ptp(s[interval])
        assert drift <= 1.05 * bound, f"stuck from {start:.4f} s to {end:.4f} s: moved {drift:.3g} m"
        settled = (t >= start + 25 * STICK_TIME) & (t < end)
        assert np.max(np.abs(v[settled])) <= 1e-12
    # The friction force equals the applied force while stuck (it holds the block).
    stuck_now = sine["block.sticking"] > 0.5
    np.testing.assert_allclose(sine["block.f_friction"][stuck_now],
                               AMPLITUDE * np.sin(OMEGA * t[stuck_now]), rtol=0, atol=1e-9)


# ------------------------------------------------ rotational: the swash plate
J, T_STATIC, T_COULOMB = 0.008, 30.0, 20.0            # PUMP_MODEL.md section 11.5
C_V, C_VISCOUS, W_THRESHOLD = 10.0, 2.0, 5e-3
TORQUE_RATE = 60.0                                    # N m / s (Ramp: 60 over 1 s)
ALPHA_MAX = np.radians(17.92)


@pytest.fixture(scope="module")
def plate():
    return _simulate("mechanical_swash_plate_friction")


def test_swash_plate_breaks_away_at_the_static_friction_torque(plate):
    released, _ = _switches(plate.t, plate["plate.sticking"])
    expected = T_STATIC / TORQUE_RATE                 # 0.5 s
    assert abs(released[0] - expected) <= 0.01 * expected
    before = plate.t < expected - 1e-3
    assert np.max(np.abs(plate["plate.phi"][before] - 0.1)) <= 1e-15
    assert np.max(np.abs(plate["plate.w"][before])) <= 1e-15


def test_swash_plate_slips_with_the_kinetic_law_until_it_meets_the_stop(plate):
    t, w, alpha, a = plate.t, plate["plate.w"], plate["plate.phi"], plate["plate.a"]
    slipping = (w >= W_THRESHOLD) & (alpha < ALPHA_MAX)
    assert slipping.sum() > 100
    torque = TORQUE_RATE * t[slipping]
    friction = (T_COULOMB + (T_STATIC - T_COULOMB) * np.exp(-C_V * w[slipping])
                + C_VISCOUS * w[slipping])
    np.testing.assert_allclose(a[slipping], (torque - friction) / J, rtol=0,
                               atol=1e-9 * T_STATIC / J)
    # It runs into the stop at alpha_max and sticks there: the bearing holds the
    # difference between the applied torque and the stop torque k_st (alpha -
    # alpha_max) as long as it is at most T_s,max, so at the end (48 N m applied)
    # the penetration lies between (48 - 30) / k_st and (48 + 30) / k_st.
    k_stop = 2e5
    assert plate["plate.sticking"][-1] == 1.0
    penetration = alpha[-1] - ALPHA_MAX
    applied = TORQUE_RATE * t[-1]
    assert (applied - T_STATIC) / k_stop <= penetration <= (applied + T_STATIC) / k_stop
    np.testing.assert_allclose(plate["stops.tau"][-1], k_stop * penetration, rtol=1e-12)


def test_a_massless_friction_body_is_refused_with_a_clear_error():
    with pytest.raises(hydronet.errors.ParameterError) as caught:
        hydronet.load(EXAMPLES / "mechanical_karnopp_ramp.yaml", overrides={"block.m": 0})
    message = str(caught.value)
    assert "block.m" in message and "minimum" in message


# ------------------------- the swash plate with stops, bias spring and actuator
R_ACT, F_S0, K_S, K_STOP = 0.070, 500.0, 25e3, 2e5        # PUMP_MODEL.md section 11.5
FORCE_START, FORCE_RATE = 0.2, 6000.0                     # s, N/s (3 kN over 0.5 s)


@pytest.fixture(scope="module")
def actuated():
    return _simulate("mechanical_swash_plate_actuator")


def test_actuated_swash_plate_runs_through_stick_slip_against_damped_stops(actuated):
    """The stop damping makes the applied torque depend on the speed. Printed
    literally, the two band rows of the section 7 table trap the velocity on
    |T_tot(w)| = T_s,max and the step size collapses; the part's band relaxation
    must carry the run to the end."""
    assert actuated.success and actuated.t[-1] == pytest.approx(1.0)
    released, stuck = _switches(actuated.t, actuated["plate.sticking"])
    assert len(stuck) >= 1 and len(released) >= 1


def test_actuated_swash_plate_breaks_away_when_the_lever_torque_exceeds_the_friction(actuated):
    """Stuck on the upper stop (angle, spring force and stop torque frozen), the
    applied torque falls only by the actuator torque F(t) r_act / cos^2(alpha),
    F = 6 kN/s (t - 0.2 s): break-away when it reaches -T_s,max, by hand."""
    t = actuated.t
    before = np.searchsorted(t, FORCE_START - 1e-3)
    assert actuated["plate.sticking"][before] == 1.0
    alpha = actuated["plate.phi"][before]
    assert alpha > ALPHA_MAX                                   # pressed into the upper stop
    held = actuated["plate.tau_applied"][before]              # -27.6 N m: stop beats the spring
    force = (held + T_STATIC) * np.cos(alpha) ** 2 / R_ACT    # N, so that T = -T_s,max
    expected = FORCE_START + force / FORCE_RATE               # 0.2051 s
    released, _ = _switches(t, actuated["plate.sticking"])
    first = released[released > FORCE_START][0]
    assert abs(first - expected) <= 2e-4                       # one max_step (0.1 ms) + margin


def test_actuated_swash_plate_comes_to_rest_on_the_lower_stop(actuated):
    """At the end, under 3 kN: the plate has stopped below alpha = 0, and the
    torques of section 6 written out here (bias spring, actuator, stop) leave a
    net torque the bearing can hold, |T_tot| <= T_s,max."""
    alpha, w = actuated["plate.phi"][-1], actuated["plate.w"][-1]
    assert alpha < 0 and abs(w) <= 1e-9
    x_act = R_ACT * (np.tan(ALPHA_MAX) - np.tan(alpha))
    lever = R_ACT / np.cos(alpha) ** 2
    spring_torque = (F_S0 + K_S * x_act) * lever
    actuator_torque = 3000.0 * lever
    stop_torque = -K_STOP * alpha                              # pushes the plate back up
    net = spring_torque - actuator_torque + stop_torque
    assert net == pytest.approx(actuated["plate.tau_applied"][-1], rel=1e-9)
    assert abs(net) <= T_STATIC * (1 + 1e-6)
