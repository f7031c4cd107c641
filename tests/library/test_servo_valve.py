"""The servo valve of components/valves/ (PUMP_MODEL.md section 9) against
closed forms: the second-order spool step and frequency response, and the
metering flows against the orifice law of section 2 evaluated here, with the
exact integral of seed Eq. 4 for the circuits' fluid (fluids/Liquid,
rho = rho0 exp((p - p0)/B)). Tolerances are stated at each assertion."""
from functools import lru_cache
from math import exp, pi, sqrt
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

import hydronet

EXAMPLES = Path(__file__).resolve().parents[2] / "circuits" / "examples"

# fluids/Liquid as the valve circuits declare it
RHO0, BULK, P_REF = 860.0, 1.6e9, 1e5
# section 11.6 / the circuit files
W, X_MAX, A_LK, C_D, DP_CR = 31.4e-3, 1.3e-3, 1e-8, 0.7, 2e3
BAR = 1e5


@lru_cache(maxsize=None)
def compiled(name):
    return hydronet.load(EXAMPLES / f"{name}.yaml").compile()


@lru_cache(maxsize=None)
def simulated(name):
    return compiled(name).simulate()


def rho(p):
    return RHO0 * np.exp((p - P_REF) / BULK)


def orifice_mass_flow(area, p1, p2):
    """Section 2 as written there: sgn(dp) C_d A rho(p_lo) c(p_hi, p_lo) phi(dp), with
    c = sqrt(2 * integral of dp / rho from p_lo to p_hi), done exactly for the liquid."""
    p_hi, p_lo = np.maximum(p1, p2), np.minimum(p1, p2)
    integral = BULK / RHO0 * (np.exp(-(p_lo - P_REF) / BULK) - np.exp(-(p_hi - P_REF) / BULK))
    c = np.sqrt(2 * integral)
    dp = p1 - p2
    phi = (dp**2 / (dp**2 + DP_CR**2)) ** 0.25
    return np.sign(dp) * C_D * area * rho(p_lo) * c * phi


def bernoulli_mass_flow(area, p1, p2):
    """The incompressible textbook law, C_d A sqrt(2 rho dp), rho at 1 bar."""
    return C_D * area * np.sqrt(2 * RHO0 * (p1 - p2))


def crossings(t, y, level=0.0):
    d = np.asarray(y) - level
    k = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0))
    return t[k] - d[k] * (t[k + 1] - t[k]) / (d[k + 1] - d[k])


# ------------------------------------------------------------------ spool
def test_spool_step_overshoot_and_peak_time_match_the_second_order_closed_form():
    result = simulated("valve_spool_step")
    t, s = result.t, result["spool.s"]
    zeta, omega = 0.7, 2 * pi * 150.0
    target = 0.5 * X_MAX
    overshoot = exp(-zeta * pi / sqrt(1 - zeta**2))
    peak_time = pi / (omega * sqrt(1 - zeta**2))
    assert overshoot == pytest.approx(0.0460, abs=1e-4)
    assert peak_time == pytest.approx(4.667e-3, abs=1e-6)
    k = int(np.argmax(s))
    # Peak time: 2 us output grid, so 2e-6 s; overshoot to 1e-6 of the step (rtol 1e-10).
    assert t[k] == pytest.approx(peak_time, abs=2e-6)
    assert (s[k] - target) / target == pytest.approx(overshoot, abs=1e-6)
    # The whole trajectory: s = x (1 - exp(-zeta w t) (cos w_d t + zeta / sqrt(1-zeta^2) sin w_d t))
    omega_d = omega * sqrt(1 - zeta**2)
    closed = target * (1 - np.exp(-zeta * omega * t) * (
        np.cos(omega_d * t) + zeta / sqrt(1 - zeta**2) * np.sin(omega_d * t)))
    assert np.max(np.abs(s - closed)) < 1e-6 * target
    # Below the stops the position output is the spool position itself.
    assert np.allclose(result["spool.position"], s, rtol=0, atol=1e-15)


def test_ideal_spool_follows_the_command_algebraically():
    result = simulated("valve_spool_step")
    assert np.allclose(result["ideal_spool.position"], 0.5 * X_MAX, rtol=0, atol=1e-15)
    # valves/Spool with ideal = 1 (section 10.3): the same, with the states frozen.
    ideal = compiled("valve_spool_step").simulate(params={"spool.ideal": 1})
    assert np.allclose(ideal["spool.position"], 0.5 * X_MAX, rtol=0, atol=1e-15)
    assert np.all(ideal["spool.s"] == 0.0) and np.all(ideal["spool.v"] == 0.0)


def test_spool_position_is_clipped_at_the_stops():
    # A command of 1.5 drives the free spool towards 1.95 mm; the metering sees at most x_max.
    result = compiled("valve_spool_step").simulate(params={"command.height": 1.5})
    s, position = result["spool.s"], result["spool.position"]
    assert np.max(s) == pytest.approx(1.5 * X_MAX * (1 + 0.0460), rel=1e-3)
    assert np.allclose(position, np.clip(s, -X_MAX, X_MAX), rtol=0, atol=1e-15)
    assert np.max(position) == pytest.approx(X_MAX, rel=1e-15)
    assert np.allclose(result["ideal_spool.position"], X_MAX, rtol=1e-15, atol=0)


def test_spool_answers_the_ripple_frequency_command_as_section_11_6_says():
    """valve_active_command: u = sat(u_LS + u_AC) with u_LS = 0.2 and the 225 Hz
    square wave; the 150 Hz / 0.7 spool has the frequency response
    H = 1 / (1 - r^2 + 2 j zeta r), r = 225/150: |H| = 0.409, phase -120.8 deg."""
    result = simulated("valve_active_command")
    t = result.t
    f_r = 9 * 1500 / 60
    window = t >= 20e-3 - 1e-12  # 9 whole periods (40 ms), transient down by exp(-13)
    tt = t[window]
    assert tt[-1] - tt[0] == pytest.approx(9 / f_r, abs=1e-9)

    def fundamental(y):
        return 2 * np.trapezoid(y * np.exp(-2j * pi * f_r * tt), tt) / (tt[-1] - tt[0])

    command = result["saturation.output"][window]
    spool = result["valve.spool.s"][window] / X_MAX
    assert np.max(command) < 1 and np.min(command) > -1  # the saturation is not active
    assert np.mean(command) == pytest.approx(0.2, abs=1e-3)
    response = fundamental(spool) / fundamental(command)
    r, zeta = f_r / 150.0, 0.7
    expected = 1 / complex(1 - r**2, 2 * zeta * r)
    assert abs(expected) == pytest.approx(0.409, abs=1e-3)
    # 0.3 % in amplitude and 0.2 deg in phase: trapezoidal Fourier integral on a 10 us grid
    # (2.25 % of a period) over whole periods.
    assert abs(response) == pytest.approx(abs(expected), rel=3e-3)
    assert np.degrees(np.angle(response)) == pytest.approx(np.degrees(np.angle(expected)),
                                                             abs=0.2)
    assert np.degrees(np.angle(expected)) == pytest.approx(-120.8, abs=0.1)


# --------------------------------------------------------------- metering
def three_way_expected(position, p_supply, p_actuator, p_case):
    stroke = np.clip(position, -X_MAX, X_MAX)
    area_pa = W * np.maximum(stroke, 0) + A_LK
    area_at = W * np.maximum(-stroke, 0) + A_LK
    return (area_pa, area_at, orifice_mass_flow(area_pa, p_supply, p_actuator),
            orifice_mass_flow(area_at, p_actuator, p_case))


def test_three_way_flow_at_full_opening_matches_the_orifice_law():
    result = simulated("valve_three_way_flow")
    u = result["command.output"]
    full = u >= 1.0
    assert full.sum() > 80  # the last 1/12 of the ramp, on a 1 ms grid
    p_s, p_a, p_c = 150 * BAR, 115 * BAR, 1 * BAR
    m_pa = result["valve.m_flow_PA"][full]
    area = W * X_MAX + A_LK
    assert area == pytest.approx(40.83e-6, rel=1e-4)
    # Against the exact compressible law of section 2 (seed Eq. 4 integrated exactly for
    # this liquid): the valve evaluates the integral by Simpson's rule, relative error
    # (dp/B)^4 / 2880 < 3e-12 for drops up to 150 bar, so 1e-10.
    assert np.allclose(m_pa, orifice_mass_flow(area, p_s, p_a), rtol=1e-10, atol=0)
    # Against incompressible Bernoulli with the 1 bar density: 1 % (the oil at 115 bar is
    # 0.7 % denser; the throat density rho(p_lo) and the mean of 1/rho enter as sqrt).
    assert np.allclose(m_pa, bernoulli_mass_flow(area, p_s, p_a), rtol=1e-2, atol=0)
    # The section 11.6 figure: about 155 L/min per land at 35 bar.
    q_liters_per_minute = m_pa[0] / rho(p_a) * 60e3
    assert q_liters_per_minute == pytest.approx(155, rel=1e-2)
    # At full P->A opening the A->T edge only leaks through A_lk.
    m_at = result["valve.m_flow_AT"][full]
    assert np.allclose(m_at, orifice_mass_flow(A_LK, p_a, p_c), rtol=1e-10, atol=0)


def test_three_way_flow_map_over_the_whole_stroke():
    result = simulated("valve_three_way_flow")
    position = result["spool.position"]
    # clipped at |u| > 1
    assert np.max(position) == pytest.approx(X_MAX, rel=1e-15)
    assert np.min(position) == pytest.approx(-X_MAX, rel=1e-15)
    area_pa, area_at, m_pa, m_at = three_way_expected(position, 150 * BAR, 115 * BAR, 1 * BAR)
    assert np.allclose(result["valve.area_PA"], area_pa, rtol=1e-12, atol=0)
    assert np.allclose(result["valve.area_AT"], area_at, rtol=1e-12, atol=0)
    assert np.allclose(result["valve.m_flow_PA"], m_pa, rtol=1e-10, atol=0)
    assert np.allclose(result["valve.m_flow_AT"], m_at, rtol=1e-10, atol=0)
    # Port bookkeeping (mass conservation): P.m_flow + A.m_flow + T.m_flow = 0.
    total = result["valve.P.m_flow"] + result["valve.A.m_flow"] + result["valve.T.m_flow"]
    assert np.max(np.abs(total)) < 1e-15


def test_rated_three_way_valve_passes_its_rated_flow():
    result = simulated("valve_three_way_flow")
    rated_flow, rated_dp = 100e-3 / 60, 35 * BAR
    # w = (Q / (C_d sqrt(2 dp / rho)) - A_lk) / x_max, by hand:
    expected_w = (rated_flow / (C_D * sqrt(2 * rated_dp / RHO0)) - A_LK) / X_MAX
    assert result.parameters["rated_valve.area_gradient"] == pytest.approx(expected_w, rel=1e-12)
    assert expected_w == pytest.approx(20.3e-3, rel=1e-2)
    full = result["command.output"] >= 1.0
    q = result["rated_valve.m_flow_PA"][full] / rho(115 * BAR)
    # The rating assumes 860 kg/m^3; the oil at 115-150 bar is 0.7-0.9 % denser, which
    # changes the volume flow by about half that: 1 %.
    assert np.allclose(q, rated_flow, rtol=1e-2, atol=0)


def test_four_way_edges_with_overlap_and_underlap():
    result = simulated("valve_four_way_flow")
    s = np.clip(result["spool.position"], -X_MAX, X_MAX)
    p_p, p_a, p_b, p_t = 150 * BAR, 60 * BAR, 40 * BAR, 1 * BAR
    o_pa, o_bt, o_pb, o_at = 0.1e-3, -0.05e-3, 0.0, 0.2e-3
    areas = {"PA": W * np.maximum(s - o_pa, 0) + A_LK, "BT": W * np.maximum(s - o_bt, 0) + A_LK,
             "PB": W * np.maximum(-s - o_pb, 0) + A_LK, "AT": W * np.maximum(-s - o_at, 0) + A_LK}
    pressures = {"PA": (p_p, p_a), "BT": (p_b, p_t), "PB": (p_p, p_b), "AT": (p_a, p_t)}
    for edge, area in areas.items():
        assert np.allclose(result[f"valve.area_{edge}"], area, rtol=1e-12, atol=0), edge
        expected = orifice_mass_flow(area, *pressures[edge])
        # Simpson vs exact Eq. 4 for the liquid: 1e-10 relative (see the three-way test).
        assert np.allclose(result[f"valve.m_flow_{edge}"], expected, rtol=1e-10, atol=0), edge
    # Overlap: P->A only leaks until the spool has travelled 0.1 mm.
    closed = s <= o_pa
    assert np.allclose(result["valve.m_flow_PA"][closed],
                       orifice_mass_flow(A_LK, p_p, p_a), rtol=1e-10, atol=0)
    # Underlap: B->T is open by w 0.05 mm at centre.
    centre = np.argmin(np.abs(s))
    assert abs(s[centre]) < 1e-5 * X_MAX
    assert result["valve.area_BT"][centre] == pytest.approx(W * 0.05e-3 + A_LK, rel=1e-4)
    # Mass conservation over the four ports.
    total = sum(result[f"valve.{port}.m_flow"] for port in "PABT")
    assert np.max(np.abs(total)) < 1e-15


def test_rated_four_way_valve_passes_its_rated_flow_per_edge():
    result = simulated("valve_four_way_flow")
    rated_flow, rated_dp = 60e-3 / 60, 35 * BAR
    expected_w = (rated_flow / (C_D * sqrt(2 * rated_dp / RHO0)) - A_LK) / X_MAX
    assert result.parameters["rated_valve.area_gradient"] == pytest.approx(expected_w, rel=1e-12)
    full = result["command.output"] >= 1.0
    # At full opening P->A (dp 90 bar) passes the rated flow scaled by sqrt(90/35),
    # in the incompressible limit: 1 % for the density (see the three-way test).
    q = result["rated_valve.m_flow_PA"][full] / rho(60 * BAR)
    assert np.allclose(q, rated_flow * sqrt(90 / 35), rtol=1e-2, atol=0)


# ------------------------------------------------------- composite valves
def leakage_balance(p_supply, p_case, area_pa, area_at):
    """Chamber pressure where the P->A and A->T mass flows of section 2 are equal."""
    return brentq(lambda p: orifice_mass_flow(area_pa, p_supply, p)
                  - orifice_mass_flow(area_at, p, p_case), p_case + 1, p_supply - 1,
                  xtol=1e-6)


def test_three_way_servo_valve_holds_the_chamber_at_the_leakage_balance():
    result = simulated("valve_servo_three_way")
    p_chamber = result["chamber.p"][-1]
    exact = leakage_balance(150 * BAR, 1 * BAR, A_LK, A_LK)
    # The chamber time constant is 0.05 s, 1.2 s is 24 of them (30 bar * exp(-24) = 1e-4 Pa),
    # so 1e-7 relative is the solver's rtol 1e-8 with margin.
    assert p_chamber == pytest.approx(exact, rel=1e-7)
    # The incompressible hand value (p_P + p_T)/2 = 75.5 bar, within the 0.3 % that the
    # different throat densities (rho at 75.7 bar on P->A, at 1 bar on A->T) make.
    assert p_chamber == pytest.approx(75.5 * BAR, rel=3e-3)
    assert np.all(result["valve.spool.s"] == 0.0)  # zero command, spool at rest


def test_three_way_servo_valve_with_an_underlapped_drain_edge():
    # An A->T underlap of A_lk / w doubles the drain area: (p_P + 4 p_T)/5 = 30.8 bar.
    params = {"valve.overlap_AT": -A_LK / W}
    result = compiled("valve_servo_three_way").simulate(params=params)
    p_chamber = result["chamber.p"][-1]
    exact = leakage_balance(150 * BAR, 1 * BAR, A_LK, 2 * A_LK)
    assert p_chamber == pytest.approx(exact, rel=1e-7)
    assert p_chamber == pytest.approx((150 + 4 * 1) / 5 * BAR, rel=3e-3)


def test_four_way_servo_valve_centres_both_chambers():
    result = simulated("valve_servo_four_way")
    exact = leakage_balance(150 * BAR, 1 * BAR, A_LK, A_LK)
    for chamber in ("chamber_A", "chamber_B"):
        # From 30 bar and from 120 bar to the same balance: 1e-7 relative after 24 time
        # constants.
        assert result[f"{chamber}.p"][-1] == pytest.approx(exact, rel=1e-7), chamber
