"""The delivery-side fluid inertia of PUMP_MODEL.md section 4:
components/hydraulic/DeliveryVolumeWithInertia.yaml (states p_1M and c_1M) and
the jet and port-pressure force of components/pumps/DeliveryPortPlateOrifice.yaml.

Each figure read from a small circuit is compared with an independent
reference written out here: the steady momentum balance solved by hand, the
closed-form V_1M - inertance - V_2M resonance, and conservation of mass.
"""
from pathlib import Path

import numpy as np
import pytest

import hydronet

ROOT = Path(__file__).resolve().parents[2]
VALIDATION = ROOT / "circuits" / "validation"

# fluids/Liquid of both circuits, written out: rho = rho0 exp((p - p0)/B), dp/drho = B/rho
BULK_MODULUS = 1.6e9
DENSITY = 860.0


def liquid_rho(p):
    return DENSITY * np.exp((p - 1e5) / BULK_MODULUS)


@pytest.fixture(scope="module")
def steady():
    return hydronet.load(VALIDATION / "delivery_inertia_steady.yaml").compile(backend="scipy")


@pytest.fixture(scope="module")
def resonance():
    return hydronet.load(VALIDATION / "delivery_inertia_resonance.yaml").compile(backend="scipy")


@pytest.mark.parametrize("force", [0.0, 20.0])
def test_steady_flow_matches_hand_solution(steady, force):
    """Q = 1.4 L/s in, p_2M = 10 bar, Omega_1M = 100 mm^2, a force F on the column.

    At steady state dc/dt = 0 and m_in = m_1M (so the drho/dt term is 0):
    the flow source gives m_in = rho(p_1M) Q, so c_1M = m_in / (rho(p_1M) Omega) = Q / Omega
    = 14 m/s exactly, and the momentum balance
        0 = F - rho(p_1M) Omega c|c| + Omega (p_1M - p_2M)
    gives p_1M = p_2M + rho(p_1M) c^2 - F / Omega, solved here by fixed-point iteration
    (the map contracts by c^2 / B ~ 1e-7).
    """
    result = steady.simulate(params={"push.f": force})
    area, flow, outlet_pressure = 100e-6, 1.4e-3, 10e5
    velocity = flow / area
    p1 = outlet_pressure
    for _ in range(20):
        p1 = outlet_pressure + liquid_rho(p1) * velocity**2 - force / area
    hand_drop = p1 - outlet_pressure  # +1.70 bar for F = 0, -0.30 bar for F = 20 N
    assert hand_drop == pytest.approx(liquid_rho(p1) * 196 - force * 1e4, rel=1e-12)
    # the last 5 ms: the start transient (a 2.2 kHz oscillation damped by the linearised
    # momentum flux at about rho Omega c / (2 rho V) = 70 1/s) has decayed by e^-10
    tail = result.t > result.t[-1] - 5e-3
    model_velocity = result["cavity.velocity"][tail].mean()
    model_drop = result["cavity.p"][tail].mean() - outlet_pressure
    # tolerance: 1e-6 relative on c (solver rtol 1e-8), 1e-3 of the pressure drop
    assert model_velocity == pytest.approx(velocity, rel=1e-6)
    assert model_drop == pytest.approx(hand_drop, rel=1e-3)
    # outlet flow is rho_1M Omega c_1M (the outlet_mass_flow equation) and equals the inflow
    assert result["cavity.m_flow"][-1] == pytest.approx(liquid_rho(p1) * flow, rel=1e-5)
    assert result["load.port.m_flow"][-1] == pytest.approx(liquid_rho(p1) * flow, rel=1e-5)


def test_steady_circuit_conserves_mass(steady):
    """int m_in dt - int m_out dt = rho(p_1M(t_end)) V - rho(p_1M(0)) V over the transient."""
    result = steady.simulate(params={"push.f": 0.0}, t_end=0.02, output_interval=2e-6)
    t = result.t
    inflow = np.trapezoid(-result["supply.port.m_flow"], t)
    outflow = np.trapezoid(result["cavity.m_flow"], t)
    stored = (liquid_rho(result["cavity.p"][-1]) - liquid_rho(result["cavity.p"][0])) * 10e-6
    # the stored change (1.7 bar in 10 cm^3, about 1e-6 kg) is tiny against the 0.024 kg
    # passed through, so compare the balance with the mass passed through: trapezoid over
    # 2 us samples of a 2.2 kHz transient, error about (omega h)^2 / 12 ~ 6e-5 of the
    # oscillating part; tolerance 1e-6 of the throughput
    assert abs(inflow - outflow - stored) < 1e-6 * inflow
    assert abs(stored) > 0  # the check is not vacuous: the cavity pressure did change


def _zero_crossings(t, x):
    """Times of the upward zero crossings of x, linearly interpolated."""
    k = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    return t[k] - x[k] * (t[k + 1] - t[k]) / (x[k + 1] - x[k])


def test_resonance_matches_closed_form(resonance):
    """V_1M = 40 cm^3, Omega_1M = 1000 mm^2 (L = V_1M/Omega_1M = 4 cm), V_2M = 400 cm^3,
    kicked 0.2 bar apart: f = (1/2 pi) sqrt(Omega (B/V1 + B/V2) / (rho L)), 5.666 kHz."""
    result = resonance.simulate()
    v1, v2, area = 40e-6, 400e-6, 1000e-6
    length = v1 / area
    mean_pressure = (150.2e5 * v1 + 150e5 * v2) / (v1 + v2)
    rho = liquid_rho(mean_pressure)
    closed_form = np.sqrt(area * (BULK_MODULUS / v1 + BULK_MODULUS / v2) / (rho * length)) / (2 * np.pi)
    assert closed_form == pytest.approx(5.666e3, rel=1e-3)  # the "about 5.7 kHz" of section 4
    signal = result["cavity.p"] - result["hose.p"]
    crossings = _zero_crossings(result.t, signal)
    assert len(crossings) >= 15
    measured = (len(crossings) - 1) / (crossings[-1] - crossings[0])
    # tolerance 2e-3: linearisation (the density differs by 1e-5 between the volumes, the
    # c|c| term at c ~ 0.03 m/s shifts the frequency by far less) and zero-crossing
    # interpolation on 1 us samples (about 1e-4)
    assert measured == pytest.approx(closed_form, rel=2e-3)
    # the amplitude barely decays: the only loss is the quadratic momentum flux
    first, last = np.ptp(signal[: 400]), np.ptp(signal[-400:])
    assert 0.9 < last / first <= 1.0 + 1e-6


def test_resonance_conserves_mass(resonance):
    """Closed system: the mass leaving V_1M (int m_1M dt) arrives in V_2M, and the total
    rho(p_1M) V_1M + rho(p_2M) V_2M stays constant."""
    result = resonance.simulate()
    t = result.t
    cavity = liquid_rho(result["cavity.p"]) * 40e-6
    hose = liquid_rho(result["hose.p"]) * 400e-6
    exchanged = np.max(np.abs(cavity - cavity[0]))  # about 5e-7 kg
    assert exchanged > 4e-7
    # total mass: solver rtol 1e-9 on pressures of 150 bar is 0.015 Pa, i.e. a mass
    # error of 1e-12 kg; tolerance 1e-4 of the exchanged mass
    assert np.max(np.abs((cavity + hose) - (cavity[0] + hose[0]))) < 1e-4 * exchanged
    # the flow m_1M integrates to the mass moved: trapezoid on 1 us samples of a 5.7 kHz
    # sine, error (omega h)^2 / 12 = 1e-4; tolerance 1e-3 of the exchanged mass
    moved = np.concatenate([[0.0], np.cumsum(np.diff(t) * (result["cavity.m_flow"][1:]
                                                            + result["cavity.m_flow"][:-1]) / 2)])
    assert np.max(np.abs((cavity[0] - cavity) - moved)) < 1e-3 * exchanged


def test_jet_force_on_the_column_matches_hand_solution():
    """One fully open delivery port (pumps/DeliveryPortPlateOrifice) from p_ci = 152 bar into
    V_1M, which opens onto p_2M = 150 bar; the port pushes the column.

    Hand solution, fluids/MixtureOil with y = 0 written out (section 1 and 2):
    rho(p) = rho_L0 (1 + (p - p0)/B0), vbar = (B0/rho_L0) ln((B0 - p0 + p_c)/(B0 - p0 + p_1)) / dp,
    m = C_d Omega_c rho(p_1) sqrt(2 vbar) dp / (dp^2 + dp_cr^2)^(1/4)    (orifice, section 2)
    c_c = m / (rho(p_c) Omega_c),  F = Omega_c (p_c - p_1) + rho(p_c) Omega_c c_c^2   (section 4)
    c_1 = m / (rho(p_1) Omega_1),  0 = F - rho(p_1) Omega_1 c_1^2 + Omega_1 (p_1 - p_2)
    solved for p_1 by bisection.
    """
    result = hydronet.load(VALIDATION / "delivery_inertia_jet.yaml").compile(backend="scipy").simulate()
    rho_l0, p0, b0 = 860.0, 1e5, 1.6e9
    cd, dp_cr = 0.7, 2e3
    port_area = 2 * np.radians(13) * 8.7e-3 * 42e-3  # 2 theta_B w_B R = 165.8 mm^2
    outlet_area, p_c, p_2 = 1000e-6, 152e5, 150e5

    def rho(p):
        return rho_l0 * (1 + (p - p0) / b0)

    def state(p_1):
        dp = p_c - p_1
        vbar = b0 / rho_l0 * np.log((b0 - p0 + p_c) / (b0 - p0 + p_1)) / dp
        m = cd * port_area * rho(p_1) * np.sqrt(2 * vbar) * dp / (dp**2 + dp_cr**2) ** 0.25
        jet = m / (rho(p_c) * port_area)
        force = port_area * (p_c - p_1) + rho(p_c) * port_area * jet**2
        c_1 = m / (rho(p_1) * outlet_area)
        residual = force - rho(p_1) * outlet_area * c_1**2 + outlet_area * (p_1 - p_2)
        return residual, m, jet, force, c_1

    low, high = p_2 - 5e5, p_c - 1e3
    assert state(low)[0] < 0 < state(high)[0]
    for _ in range(80):
        middle = (low + high) / 2
        low, high = (middle, high) if state(middle)[0] < 0 else (low, middle)
    p_1 = (low + high) / 2
    _, m, jet, force, c_1 = state(p_1)
    assert 90 < force < 100 and 0.8e5 < p_2 - p_1 < 0.9e5  # 94 N; p_1M 0.86 bar below p_2M
    # tolerances: solver rtol 1e-9 at steady state; 1e-6 relative on the flows and the
    # force, 1e-4 of the 0.86 bar offset of p_1M
    assert result["port.open_area"][-1] == pytest.approx(port_area, rel=1e-9)
    assert result["port.m_flow"][-1] == pytest.approx(m, rel=1e-6)
    assert result["port.jet_velocity"][-1] == pytest.approx(jet, rel=1e-6)
    assert result["port.jet_force"][-1] == pytest.approx(force, rel=1e-6)
    # the sum arrives at the column flange of the volume (sign rule: force acting ON it)
    assert result["cavity.column.f"][-1] == pytest.approx(force, rel=1e-6)
    assert result["cavity.velocity"][-1] == pytest.approx(c_1, rel=1e-6)
    assert result["cavity.p"][-1] - p_2 == pytest.approx(p_1 - p_2, rel=1e-4)
