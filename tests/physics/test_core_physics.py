"""The core pipeline against independent references: closed forms and a
conservation law. Each tolerance is stated next to its check, with why.

Fluid: fluids/Liquid, rho(p) = rho0 exp((p - p0) / B), so dp/drho = B / rho
exactly (rho0 = 860 kg/m^3, p0 = 1 bar, B = 1.6 GPa in these circuits).
"""
import math
from pathlib import Path

import numpy as np
import pytest

import hydronet

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "circuits" / "examples"
BULK_MODULUS = 1.6e9
RHO0, P_REFERENCE = 860.0, 1e5


def density(p):
    return RHO0 * np.exp((p - P_REFERENCE) / BULK_MODULUS)


def test_orifice_discharge_is_exactly_exponential():
    """A 0.5 L chamber at 100 bar drains through a laminar orifice (G = 1e-11
    m^3/(s Pa)) into a 1 bar tank.

    Volume:  dp/dt = (dp/drho) m_in / V = (B / rho(p)) m_in / V.
    Orifice: m = rho(max(p, p_tank)) G (p - p_tank) = rho(p) G (p - p_tank) from the
             chamber while p > p_tank, so m_in = -rho(p) G (p - p_tank).
    Hence    dp/dt = -(B G / V) (p - p_tank): the density cancels exactly and
             p(t) = p_tank + (p0 - p_tank) exp(-t / tau), tau = V / (B G) = 31.25 ms.
    """
    result = hydronet.load(EXAMPLES / "orifice_discharge.yaml").compile().simulate()
    tau = 0.5e-3 / (BULK_MODULUS * 1e-11)
    exact = 1e5 + (100e5 - 1e5) * np.exp(-result.t / tau)
    error = np.max(np.abs(result["chamber.p"] - exact)) / 99e5
    # measured 6.5e-8 of the initial difference with rtol 1e-8 (the file's setting);
    # 1e-6 allows solver variation while a wrong rate or sign would be off by far more
    assert error < 1e-6, f"max error {error:.2e} of 99 bar"
    assert result.t[-1] == pytest.approx(0.2)


def test_two_volumes_conserve_mass_and_equalise():
    """1 L at 100 bar and 2 L at 1 bar exchange oil through a laminar orifice.

    No mass leaves the pair: M = rho(p_high) V_high + rho(p_low) V_low is constant
    (each Volume's equation is V drho/dt = m_in, the orifice's in and out flows are
    equal and opposite). At the end both pressures equal p_eq, where
    rho(p_eq) (V_high + V_low) = M, i.e. p_eq = p0 + B ln(M / (rho0 (V_high + V_low))).
    Near equilibrium the difference decays at the rate B G (1/V_high + 1/V_low) = 24 /s.
    """
    compiled = hydronet.load(EXAMPLES / "two_volumes.yaml").compile()
    result = compiled.simulate(t_end=1.0, output_interval=1e-3)
    V_high, V_low = 1e-3, 2e-3
    mass = density(result["high.p"]) * V_high + density(result["low.p"]) * V_low
    drift = np.max(np.abs(mass - mass[0])) / mass[0]
    # mass is a nonlinear function of the states, so BDF keeps it only to its
    # tolerance (rtol 1e-8): measured 1.4e-11; 1e-8 is "to solver tolerance"
    assert drift < 1e-8, f"relative mass drift {drift:.2e}"
    p_equilibrium = P_REFERENCE + BULK_MODULUS * math.log(mass[0] / (RHO0 * (V_high + V_low)))
    # after 24 time constants the difference is 99 bar e^-24 = 4e-4 Pa; the absolute
    # tolerance is 1e-6 x nominal 1e5 = 0.1 Pa per state, so 1 Pa is a safe bound
    assert abs(result["high.p"][-1] - p_equilibrium) < 1.0
    assert abs(result["low.p"][-1] - p_equilibrium) < 1.0
    assert p_equilibrium == pytest.approx(34.068e5, rel=1e-4)   # hand value, 34.07 bar
    difference = result["high.p"] - result["low.p"]
    late = (result.t >= 0.3) & (result.t <= 0.4)
    rate = -np.polyfit(result.t[late], np.log(difference[late]), 1)[0]
    # the density ratios rho(max)/rho(p) in the flows are 1 + O(dp/B) = 1 + 1e-6 there
    assert rate == pytest.approx(BULK_MODULUS * 1e-11 * (1 / V_high + 1 / V_low), rel=1e-3)


def peaks(t, s):
    """Times and values of the local maxima of s, refined by a parabola through
    each sampled maximum and its two neighbours."""
    h = t[1] - t[0]
    times, values = [], []
    for k in range(1, len(s) - 1):
        if s[k] > s[k - 1] and s[k] >= s[k + 1] and s[k] > 0:
            left, middle, right = s[k - 1], s[k], s[k + 1]
            offset = 0.5 * (left - right) / (left - 2 * middle + right)
            times.append(t[k] + offset * h)
            values.append(middle - 0.25 * (left - right) * offset)
    return np.array(times), np.array(values)


def test_spring_mass_damper_rings_at_the_damped_frequency_and_decrement():
    """m s'' + d s' + k s = 0 (spring to the left wall, damper to the right one,
    released at s0 = 10 mm from rest): omega0 = sqrt(k/m) = 100 rad/s, zeta =
    d / (2 sqrt(k m)) = 0.1, so

        s(t) = s0 exp(-zeta omega0 t) (cos(omega_d t) + zeta omega0 / omega_d sin(omega_d t)),
        omega_d = omega0 sqrt(1 - zeta^2) = 99.499 rad/s,
        delta = ln(s_n / s_n+1) = 2 pi zeta / sqrt(1 - zeta^2) = 0.63148 per period,

    and successive maxima are exactly one damped period 2 pi / omega_d apart.
    """
    result = hydronet.load(EXAMPLES / "spring_mass_damper.yaml").compile().simulate(
        output_interval=1e-4)
    m, k, d, s0 = 1.0, 1e4, 20.0, 0.01
    omega0 = math.sqrt(k / m)
    zeta = d / (2 * math.sqrt(k * m))
    omega_d = omega0 * math.sqrt(1 - zeta**2)
    delta = 2 * math.pi * zeta / math.sqrt(1 - zeta**2)

    t, s = result.t, result["body.s"]
    exact = s0 * np.exp(-zeta * omega0 * t) * (np.cos(omega_d * t)
                                                + zeta * omega0 / omega_d * np.sin(omega_d * t))
    # rtol 1e-8: measured 3.2e-7 of s0 over 8 periods; 1e-5 of s0 bounds it with margin
    assert np.max(np.abs(s - exact)) < 1e-5 * s0
    times, values = peaks(t, s)
    assert len(times) >= 5
    measured_frequency = 2 * math.pi / np.diff(times)
    # peak times from a parabola on a 0.1 ms grid: measured within 1e-6; allow 1e-5
    assert measured_frequency == pytest.approx(np.full(len(times) - 1, omega_d), rel=1e-5)
    measured_decrement = np.log(values[:-1] / values[1:])
    # peak values: measured within 1e-5 relative even on the smallest peaks; allow 1e-4
    assert measured_decrement == pytest.approx(np.full(len(values) - 1, delta), rel=1e-4)
    # the velocity is the derivative of the position (Mass kinematics)
    assert np.allclose(result["body.v"], result["der(body.s)"], rtol=0, atol=1e-12)
