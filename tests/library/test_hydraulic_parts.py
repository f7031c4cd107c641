"""The hydraulic parts of components/hydraulic/ against independent references:
closed forms, conservation laws and hand calculations written out here, from
../shared/PUMP_MODEL.md sections 1-3 and 10.4 (seed Eq. 2, 4 and 5)."""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import hydronet
from hydronet.errors import HydronetError

# PUMP_MODEL.md section 11.1 (the defaults of fluids/MixtureOil)
RHO_L0, P_0, B_0, Y, R_G, T_G = 860.0, 1.0e5, 1.6e9, 1.0e-5, 287.0, 320.0
DP_TRANSITION = 2e3   # Pa, the default regularisation of the orifices (section 2)

ORIFICE_LAW = "circuits/validation/hydraulic_orifice_law.yaml"
HELMHOLTZ = "circuits/validation/hydraulic_helmholtz.yaml"
PIPE_FRICTION = "circuits/validation/hydraulic_pipe_friction.yaml"
ACTUATOR = "circuits/validation/hydraulic_actuator_spring.yaml"
DISCHARGE = "circuits/examples/hydraulic_compressible_discharge.yaml"
LOAD_VALVE = "circuits/examples/hydraulic_load_valve.yaml"


def specific_volume(p, y=Y):
    """Seed Eq. 2: v(p) = R_G T_G y / p + (1 - y) / (rho_L0 [1 + (p - p_0)/B_0])."""
    return R_G * T_G * y / p + (1 - y) / (RHO_L0 * (1 + (p - P_0) / B_0))


def dp_drho(p, y=Y):
    """-v^2 / (dv/dp), dv/dp differentiated by hand from Eq. 2."""
    dv_dp = -R_G * T_G * y / p**2 - (1 - y) / (RHO_L0 * B_0 * (1 + (p - P_0) / B_0) ** 2)
    return -specific_volume(p, y) ** 2 / dv_dp


def throat_velocity(p_t, p_s, y=Y):
    """Seed Eq. 4 (log1p keeps the digits when p_t is close to p_s)."""
    liquid = B_0 / RHO_L0 * (1 - y) * math.log1p((p_t - p_s) / (B_0 - P_0 + p_s))
    gas = R_G * T_G * y * math.log1p((p_t - p_s) / p_s)
    return math.sqrt(2 * (liquid + gas))


# --------------------------------------------------------------------- orifices

@pytest.fixture(scope="module")
def orifice_stand():
    return hydronet.load(ORIFICE_LAW).compile()


def flows(compiled, p_a, p_b, **params):
    result = compiled.simulate(params={"upstream.p": p_a, "downstream.p": p_b, **params})
    return result["compressible.m_flow"][0], result["incompressible.m_flow"][0]


AREA, C_D = 10e-6, 0.7  # as in hydraulic_orifice_law.yaml


@pytest.mark.parametrize("dp", [0.5e5, 1e5, 10e5, 20e5])
def test_gas_free_compressible_orifice_is_the_incompressible_law(orifice_stand, dp):
    compressible, turbulent = flows(orifice_stand, P_0 + dp, P_0, **{"fluid.gas_mass_fraction": 0})
    # y = 0, dp/B_0 <= 1.25e-3, dp >= 25 dp_transition: m_flow = Cd A sqrt(2 rho dp) with
    # rho = rho_L0 at the throat (p_lo = p_0); the neglected terms are dp/(4 B_0)
    # (compressibility, 3e-4 at 20 bar) and (dp_transition/dp)^2/4 (regularisation,
    # 4e-4 at 0.5 bar), so 0.1 % holds
    reference = C_D * AREA * math.sqrt(2 * RHO_L0 * dp)
    assert compressible == pytest.approx(reference, rel=1e-3)
    assert turbulent == pytest.approx(reference, rel=1e-3)


def test_regularisation_changes_a_small_flow_by_less_than_one_percent(orifice_stand):
    # section 2: dp_cr = 0.02 bar "changes a 0.1 bar suction-port flow by less than 1 %"
    dp = 0.1e5
    compressible, turbulent = flows(orifice_stand, P_0 + dp, P_0, **{"fluid.gas_mass_fraction": 0})
    reference = C_D * AREA * math.sqrt(2 * RHO_L0 * dp)
    for flow in (compressible, turbulent):
        assert 0.99 * reference < flow < reference


@pytest.mark.parametrize("p_a, p_b", [(11e5, 1e5), (150e5, 1e5), (1e5, 0.3e5), (100.1e5, 100e5)])
def test_compressible_orifice_is_seed_eq_4_with_throat_density(orifice_stand, p_a, p_b):
    compressible, _ = flows(orifice_stand, p_a, p_b)
    dp = p_a - p_b
    phi = (dp**2 / (dp**2 + DP_TRANSITION**2)) ** 0.25
    # section 2: m = sgn(dp) Cd A rho(p_lo) c(p_hi, p_lo) phi(dp), written out by hand
    reference = C_D * AREA / specific_volume(p_b) * throat_velocity(p_a, p_b) * phi
    assert compressible == pytest.approx(reference, rel=1e-9)


@pytest.mark.parametrize("p_high, p_low", [(11e5, 1e5), (2e5, 1.9e5), (1e5 + 500, 1e5)])
def test_orifices_are_antisymmetric_in_dp(orifice_stand, p_high, p_low):
    forward = flows(orifice_stand, p_high, p_low)
    backward = flows(orifice_stand, p_low, p_high)
    for name, ahead, back in zip(("compressible", "turbulent"), forward, backward):
        assert ahead > 0, name
        assert back == pytest.approx(-ahead, rel=1e-12), name


def test_regularisation_at_the_transition_pressure(orifice_stand):
    # phi(dp_cr) = (1/2)^(1/4): at dp = dp_transition the flow is 0.8409 of the
    # unregularised law of section 2
    p_b = 50e5
    compressible, _ = flows(orifice_stand, p_b + DP_TRANSITION, p_b)
    unregularised = C_D * AREA / specific_volume(p_b) * throat_velocity(p_b + DP_TRANSITION, p_b)
    assert compressible / unregularised == pytest.approx(0.5**0.25, rel=1e-9)


def test_orifice_slope_is_finite_at_zero_dp(orifice_stand):
    # for |dp| << dp_transition, phi c sgn(dp) -> sqrt(2 v) dp / sqrt(dp_transition): the
    # flow is linear in dp with the slope Cd A rho sqrt(2 v / dp_transition)
    p = 20e5
    slope = C_D * AREA / specific_volume(p) * math.sqrt(2 * specific_volume(p) / DP_TRANSITION)
    for dp in (-1.0, -1e-3, 1e-3, 1.0):
        compressible, _ = flows(orifice_stand, p + dp, p)
        # corrections: (dp/dp_transition)^2 / 4 and dp / p, below 1e-6 here
        assert compressible / dp == pytest.approx(slope, rel=1e-6), dp
    assert flows(orifice_stand, p, p) == (0.0, 0.0)


def test_generated_jacobian_is_finite_at_zero_dp():
    # The discharge example started at the tank pressure: dp = 0 across the orifice.
    # d(dp_chamber/dt)/dp_chamber = -(dp/drho) / V * dm_flow/d(dp), with the slope above.
    compiled = hydronet.load(DISCHARGE).compile()
    p_tank, volume, area = 1e5, 1e-3, 1e-6   # as in the circuit file
    parameters = compiled.parameter_vector({"chamber.p0": p_tank})
    backend = compiled.backend
    x = backend.initial_state(parameters)
    jacobian = backend.jacobian(0.0, x, parameters, backend.initial_work(parameters))
    v = specific_volume(p_tank)
    slope = C_D * area / v * math.sqrt(2 * v / DP_TRANSITION)
    assert np.all(np.isfinite(jacobian))
    assert jacobian[0, 0] == pytest.approx(-dp_drho(p_tank) / volume * slope, rel=1e-9)


def test_compressible_orifice_needs_a_fluid_with_the_orifice_functions(tmp_path):
    circuit = tmp_path / "liquid_orifice.yaml"
    circuit.write_text(
        "schema_version: 1\ncircuit: liquid_orifice\nfluid: {type: fluids/Liquid}\n"
        "components:\n"
        "  supply: {type: hydraulic/PressureSource, p: 10 bar}\n"
        "  orifice: {type: hydraulic/CompressibleOrifice, area: 1 mm^2}\n"
        "  tank: {type: hydraulic/Tank}\n"
        "nodes:\n  a: [supply.port, orifice.a]\n  b: [orifice.b, tank.port]\n"
        "simulation: {t_end: 1 s}\n")
    with pytest.raises(HydronetError) as error:
        hydronet.load(circuit)
    message = str(error.value)
    assert "mean_specific_volume" in message and "Liquid" in message


# -------------------------------------------------------------- variable orifice

def test_load_valve_settles_where_the_valve_passes_the_pump_flow():
    result = hydronet.load(LOAD_VALVE).compile().simulate()
    q_pump, area, p_tank = 90e-3 / 60, 22.7e-6 - 11.8e-6, 1e5   # as in the circuit file

    def imbalance(p):
        # mass delivered by the pump at the hose pressure minus the valve flow of section 2
        dp = p - p_tank
        phi = (dp**2 / (dp**2 + DP_TRANSITION**2)) ** 0.25
        return q_pump / specific_volume(p) - (C_D * area / specific_volume(p_tank)
                                              * throat_velocity(p, p_tank) * phi)

    p_steady = brentq(imbalance, 2e5, 1000e5, xtol=1e-3, rtol=1e-14)
    # 0.15 s after the ramp ends, about 26 time constants of the hose: settled to
    # far below the 1e-6 tolerance
    assert result["hose.p"][-1] == pytest.approx(p_steady, rel=1e-6)
    assert result["delivery_pressure.input"][-1] == result["hose.p"][-1]
    assert result["load_valve.open_area"][-1] == pytest.approx(area, rel=1e-12)


def test_variable_orifice_area_is_clipped_at_zero():
    compiled = hydronet.load(LOAD_VALVE).compile()
    # a command that starts at 0 and goes negative: the valve stays shut
    closed = compiled.simulate(t_end=0.01, params={"opening.offset": 0, "opening.height": -1e-5,
                                                   "opening.start_time": 0})
    assert np.all(closed["load_valve.m_flow"] == 0.0)
    assert np.all(closed["load_valve.open_area"] == 0.0)
    # the hose then fills like a closed volume: its mass V rho(p) grows by the
    # pumped mass, the integral of rho(p) Q (trapezoid rule on the solver's steps)
    volume, q_pump = 0.4e-3, 90e-3 / 60
    rho = 1 / specific_volume(closed["hose.p"])
    pumped = np.sum(np.diff(closed.t) * (rho[1:] + rho[:-1]) / 2) * q_pump
    assert volume * (rho[-1] - rho[0]) == pytest.approx(pumped, rel=1e-4)
    # leakage_area stays open under a negative command
    leaking = compiled.simulate(t_end=0.01, params={"opening.offset": 0, "opening.height": -1e-5,
                                                    "opening.start_time": 0,
                                                    "load_valve.leakage_area": 1e-8})
    assert np.all(leaking["load_valve.open_area"] == 1e-8)
    assert leaking["load_valve.m_flow"][-1] > 0


# ------------------------------------------------------------------ inertia pipe

@pytest.fixture(scope="module")
def helmholtz():
    return hydronet.load(HELMHOLTZ).compile()


def _upward_zero_crossings(t, signal):
    k = np.flatnonzero((signal[:-1] < 0) & (signal[1:] >= 0))
    return t[k] - signal[k] * (t[k + 1] - t[k]) / (signal[k + 1] - signal[k])


def test_inertia_pipe_between_two_volumes_rings_at_the_helmholtz_frequency(helmholtz):
    result = helmholtz.simulate(params={"pipe.viscosity": 0})
    bulk_modulus, rho_0, p_ref = 1.6e9, 860.0, 1e5        # fluids/Liquid in the circuit
    length, diameter, v_left, v_right = 1.0, 0.01, 0.4e-3, 0.1e-3
    area = math.pi * diameter**2 / 4
    p_mean = float(np.mean(result["left.p"]))
    # Helmholtz resonator, linearised about the mean pressure:
    #   (L/A) dm/dt = p_left - p_right,  V_i dp_i/dt = (dp/drho) (-/+ m)
    #   => omega^2 = (dp/drho) (A/L) (1/V_left + 1/V_right),  dp/drho = B / rho(p_mean)
    rho_mean = rho_0 * math.exp((p_mean - p_ref) / bulk_modulus)
    omega = math.sqrt(bulk_modulus / rho_mean * area / length * (1 / v_left + 1 / v_right))
    crossings = _upward_zero_crossings(result.t, result["pipe.m_flow"])
    assert len(crossings) >= 10
    period = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    assert 2 * math.pi / period == pytest.approx(omega, rel=0.01)
    # no friction: the amplitude stays (within 0.1 %), and no mass is lost
    peaks = np.abs(result["pipe.m_flow"])
    assert peaks[len(peaks) // 2:].max() == pytest.approx(peaks.max(), rel=1e-3)
    mass = (v_left * rho_0 * np.exp((result["left.p"] - p_ref) / bulk_modulus)
            + v_right * rho_0 * np.exp((result["right.p"] - p_ref) / bulk_modulus))
    assert np.ptp(mass) / mass[0] < 1e-9


def test_laminar_friction_damps_the_oscillation_at_the_poiseuille_rate(helmholtz):
    result = helmholtz.simulate()
    viscosity, diameter = 0.028, 0.01
    rho = 860.0 * math.exp((float(np.mean(result["left.p"])) - 1e5) / 1.6e9)  # at the mean pressure
    # (L/A) dm/dt = dp - 128 mu L m / (pi d^4 rho) is a damped oscillator with decay
    # rate sigma = (128 mu L / (pi d^4)) A / (2 rho L) = 16 mu / (rho d^2)
    sigma = 16 * viscosity / (rho * diameter**2)
    m_flow = result["pipe.m_flow"]
    inner = np.flatnonzero((m_flow[1:-1] > m_flow[:-2]) & (m_flow[1:-1] >= m_flow[2:])) + 1
    peaks_t, peaks = result.t[inner], m_flow[inner]
    assert len(peaks) >= 10
    decay = -np.polyfit(peaks_t, np.log(peaks), 1)[0]
    # tolerance 1 %: the peaks are read off the 2e-5 s output grid (230 points per
    # period), and rho varies slightly with the pressure swing
    assert decay == pytest.approx(sigma, rel=0.01)


def test_pipe_flow_settles_where_friction_balances_the_pressure_drop():
    result = hydronet.load(PIPE_FRICTION).compile().simulate()
    dp, length, diameter, viscosity, darcy = 19e5, 5.0, 0.01, 0.028, 0.03
    area = math.pi * diameter**2 / 4
    rho = 860.0 * math.exp((10.5e5 - 1e5) / 1.6e9)   # fluids/Liquid at the mean pressure
    # dp = a Q^2 + b Q, Darcy a = f (L/d) rho / (2 A^2), Hagen-Poiseuille b = 128 mu L / (pi d^4)
    a = darcy * length / diameter * rho / (2 * area**2)
    b = 128 * viscosity * length / (math.pi * diameter**4)
    volume_flow = (-b + math.sqrt(b * b + 4 * a * dp)) / (2 * a)
    assert result["hose.m_flow"][-1] == pytest.approx(rho * volume_flow, rel=1e-6)
    assert result["hose.dp_friction"][-1] == pytest.approx(dp, rel=1e-6)


# ------------------------------------------------------------- variable volume

def test_actuator_against_a_spring_reaches_the_static_equilibrium():
    result = hydronet.load(ACTUATOR).compile().simulate()
    area, dead_volume, p_case = 314.159e-6, 10e-6, 1e5     # as in the circuit file
    stiffness, preload, gap_conductance, p_supply = 100e3, 500.0, 1e-12, 50e5
    p, s = result["chamber.p"][-1], result["piston.s"][-1]
    assert abs(result["piston.v"][-1]) < 1e-9
    assert s > 0.005   # the pressure force pushes the piston in +s (the sign choice)
    # static equilibrium of the massless wall plus piston: (p - p_case) A = k s + preload
    assert (p - p_case) * area == pytest.approx(stiffness * s + preload, rel=1e-6)
    assert result["chamber.V"][-1] == pytest.approx(dead_volume + area * s, rel=1e-12)
    # steady state: the metered supply flow all leaks to the tank (mass conservation),
    # and the leak is the laminar law of section 10.4, rho(p) G (p - p_tank)
    leak = gap_conductance * (p - 1e5) / specific_volume(p)
    assert result["gap.m_flow"][-1] == pytest.approx(leak, rel=1e-12)
    assert result["meter.Q"][-1] / specific_volume(p_supply) == pytest.approx(leak, rel=1e-6)
    assert result["pressure_record.input"][-1] == p


# ------------------------------------------------------------ smooth Jacobians

@pytest.mark.parametrize("path", [ACTUATOR, HELMHOLTZ, PIPE_FRICTION, DISCHARGE, LOAD_VALVE])
def test_generated_jacobian_matches_central_differences_along_the_run(path):
    # The parts are written so that their laws are differentiable (regularised
    # orifices, the series branch of the mean specific volume): the exact Jacobian
    # of the generated code must agree with central differences of its
    # derivatives at states the run passes through. Tolerance 1e-5 of the largest
    # entry of each row (central differences with h = 1e-6 of the state's scale
    # are good to about 1e-8 here).
    compiled = hydronet.load(path).compile()
    result = compiled.simulate()
    backend = compiled.backend
    parameters = compiled.parameter_vector()
    work = backend.initial_work(parameters)
    scales = np.array(compiled.generated.state_nominals)
    for k in (0, len(result.t) // 7, len(result.t) // 2, len(result.t) - 1):
        t, x = result.t[k], result.states[k]
        exact = backend.jacobian(t, x, parameters, work)
        numeric = np.zeros_like(exact)
        for j in range(len(x)):
            h = 1e-6 * max(abs(x[j]), scales[j])
            up, down = x.copy(), x.copy()
            up[j] += h
            down[j] -= h
            numeric[:, j] = (backend.derivatives(t, up, parameters, work)
                             - backend.derivatives(t, down, parameters, work)) / (2 * h)
        row_scale = np.abs(numeric).max(axis=1, keepdims=True)
        assert np.all(np.abs(exact - numeric) <= 1e-5 * row_scale), f"t = {t:g} s"
