"""The fluids of components/fluids/ against independent references.

The fluid functions are evaluated by compiling a tiny circuit with no state:
a probe part (written by the test into a temporary library folder) whose
variables are the fluid functions at parameter pressures. Its outputs are the
generated code's values; the references are written out below from
../shared/PUMP_MODEL.md section 1 (seed Eq. 1-2) and section 2 (seed Eq. 4).
"""
import math

import pytest

import hydronet
from hydronet.errors import HydronetError

# PUMP_MODEL.md section 11.1
RHO_L0 = 860.0       # kg/m^3
P_0 = 1.0e5          # Pa
B_0 = 1.6e9          # Pa
Y = 1.0e-5           # gas mass fraction
R_G = 287.0          # J/(kg K)
T_G = 320.0          # K
P_FLOOR = 2.0e3      # Pa

PROBE = """\
schema_version: 1
component: FluidProbe
doc: Test helper that evaluates the functions of the circuit's fluid at two pressures.
parameters:
  p: {unit: Pa, default: 1 bar, doc: pressure at which the properties are evaluated}
  p_low: {unit: Pa, default: 1 bar, doc: second (throat) pressure of the orifice functions}
variables:
  rho: {unit: kg/m^3}
  dp_drho: {unit: Pa*m^3/kg}
  bulk_modulus: {unit: Pa}
  gas_fraction: {unit: 1}
  velocity: {unit: m/s}
  mean_volume: {unit: m^3/kg}
equations:
  - rho == fluid.rho(p)
  - dp_drho == fluid.dp_drho(p)
  - bulk_modulus == fluid.effective_bulk_modulus(p)
  - gas_fraction == fluid.gas_volume_fraction(p)
  - velocity == fluid.orifice_velocity(p, p_low)
  - mean_volume == fluid.mean_specific_volume(p, p_low)
"""

LIQUID_PROBE = """\
schema_version: 1
component: LiquidProbe
doc: Test helper that evaluates the density of the circuit's fluid at a pressure.
parameters:
  p: {unit: Pa, default: 1 bar, doc: pressure at which the density is evaluated}
variables:
  rho: {unit: kg/m^3}
equations:
  - rho == fluid.rho(p)
"""


def _circuit(folder, fluid: str, probe: str) -> str:
    path = folder / f"probe_{abs(hash(fluid))}.yaml"
    path.write_text("schema_version: 1\ncircuit: fluid_probe\n"
                    f"fluid: {fluid}\n"
                    f"components:\n  probe: {{type: {probe}}}\n"
                    "simulation: {t_end: 1e-6 s}\n")
    return str(path)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fluid_probe")
    (folder / "FluidProbe.yaml").write_text(PROBE)
    (folder / "LiquidProbe.yaml").write_text(LIQUID_PROBE)
    return folder


@pytest.fixture(scope="module")
def mixture(folder):
    return hydronet.load(_circuit(folder, "{type: fluids/MixtureOil}", "FluidProbe")).compile()


@pytest.fixture(scope="module")
def pure_liquid_mixture(folder):
    return hydronet.load(_circuit(folder, "{type: fluids/MixtureOil, gas_mass_fraction: 0}",
                                  "FluidProbe")).compile()


def evaluate(compiled, p, p_low=1e5) -> dict:
    result = compiled.simulate(params={"probe.p": p, "probe.p_low": p_low})
    return {name: float(result[f"probe.{name}"][0]) for name in
            ("rho", "dp_drho", "bulk_modulus", "gas_fraction", "velocity", "mean_volume")}


# --- references written out from seed Eq. 2 (PUMP_MODEL.md section 1) -----------------

def specific_volume(p, y=Y):
    """v(p) = R_G T_G y / p + (1 - y) / (rho_L0 [1 + (p - p_0)/B_0])."""
    return R_G * T_G * y / p + (1 - y) / (RHO_L0 * (1 + (p - P_0) / B_0))


def orifice_velocity(p_t, p_s, y=Y):
    """Seed Eq. 4, with log1p so that the reference keeps its digits for p_t near p_s."""
    liquid = B_0 / RHO_L0 * (1 - y) * math.log1p((p_t - p_s) / (B_0 - P_0 + p_s))
    gas = R_G * T_G * y * math.log1p((p_t - p_s) / p_s)
    return math.sqrt(2 * (liquid + gas))


# PUMP_MODEL.md section 1, the table for y = 1e-5, T_G = 320 K:
# p [bar abs], rho [kg/m^3], B_eff [MPa], gas volume fraction [%]
TABLE = [(0.3, 837.9, 1.17, 2.57), (1, 853.3, 12.7, 0.78), (2, 856.7, 49.3, 0.39),
         (10, 859.8, 707, 0.079), (50, 862.5, 1527, 0.016), (150, 868.0, 1606, 0.005),
         (250, 873.4, 1622, 0.003)]


def _half_unit(printed: float) -> float:
    """Half a unit in the last digit printed in the table (its rounding error)."""
    text = repr(printed)
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0 ** (-decimals)


@pytest.mark.parametrize("bar, rho, bulk_mpa, gas_percent", TABLE)
def test_mixture_matches_the_table_of_section_1(mixture, bar, rho, bulk_mpa, gas_percent):
    values = evaluate(mixture, bar * 1e5)
    # tolerance: the table's own rounding, half a unit of its last printed digit
    # (plus 1e-9 relative for the float arithmetic); an integer entry such as
    # 707 MPa is taken to three significant digits, i.e. +-0.5 MPa
    assert abs(values["rho"] - rho) <= _half_unit(rho) + 1e-9 * rho
    assert abs(values["bulk_modulus"] / 1e6 - bulk_mpa) <= _half_unit(bulk_mpa) + 1e-9 * bulk_mpa
    assert abs(values["gas_fraction"] * 100 - gas_percent) <= _half_unit(gas_percent) + 1e-12


@pytest.mark.parametrize("p", [3e3, 0.3e5, 1e5, 2e5, 10e5, 50e5, 150e5, 250e5, 400e5])
def test_mixture_density_and_bulk_modulus_follow_seed_eq_2(mixture, p):
    values = evaluate(mixture, p)
    v = specific_volume(p)
    # dv/dp differentiated by hand from Eq. 2
    dv_dp = -R_G * T_G * Y / p**2 - (1 - Y) / (RHO_L0 * B_0 * (1 + (p - P_0) / B_0) ** 2)
    assert values["rho"] == pytest.approx(1 / v, rel=1e-12)
    assert values["dp_drho"] == pytest.approx(-v**2 / dv_dp, rel=1e-12)
    assert values["bulk_modulus"] == pytest.approx(-v / dv_dp, rel=1e-12)
    assert values["gas_fraction"] == pytest.approx(R_G * T_G * Y / p / v, rel=1e-12)
    # dp/drho is the inverse slope of rho(p): a central difference of the reference
    # rho(p) = 1/v(p) with h = 1e-4 p has a truncation error of order 1e-8 relative
    h = 1e-4 * p
    slope = (1 / specific_volume(p + h) - 1 / specific_volume(p - h)) / (2 * h)
    assert values["dp_drho"] == pytest.approx(1 / slope, rel=1e-6)


@pytest.mark.parametrize("p", [0.5e5, 1e5, 10e5, 100e5, 250e5])
def test_without_gas_the_mixture_is_the_pure_liquid(pure_liquid_mixture, folder, p):
    values = evaluate(pure_liquid_mixture, p)
    # y = 0 in Eq. 2: the linear liquid, rho = rho_L0 [1 + (p - p_0)/B_0], and
    # B_eff = -v/(dv/dp) = B_0 [1 + (p - p_0)/B_0] = B_0 + p - p_0, exactly
    assert values["rho"] == pytest.approx(RHO_L0 * (1 + (p - P_0) / B_0), rel=1e-13)
    assert values["bulk_modulus"] == pytest.approx(B_0 + p - P_0, rel=1e-13)
    assert values["gas_fraction"] == 0.0
    # fluids/Liquid (rho_L0 exp((p - p_0)/B)) has the same density to first order in
    # (p - p_0)/B: they differ by ((p - p_0)/B)^2 / 2 = 1.2e-4 at 250 bar
    liquid = hydronet.load(_circuit(folder, "{type: fluids/Liquid, density: 860 kg/m^3, "
                                            "bulk_modulus: 1.6 GPa}", "LiquidProbe")).compile()
    rho_liquid = liquid.simulate(params={"probe.p": p})["probe.rho"][0]
    assert values["rho"] == pytest.approx(rho_liquid, rel=0.6 * ((p - P_0) / B_0) ** 2 + 1e-14)


def test_properties_are_frozen_below_the_pressure_floor(mixture):
    at_floor = evaluate(mixture, P_FLOOR, P_FLOOR)
    for p in (P_FLOOR / 2, 0.0, -1e5):  # trial steps of a solver may go there
        below = evaluate(mixture, p, p)
        assert below == pytest.approx(at_floor, rel=1e-14), f"p = {p} Pa"
    assert at_floor["rho"] == pytest.approx(1 / specific_volume(P_FLOOR), rel=1e-12)


@pytest.mark.parametrize("p_t, p_s", [(1.01e5, 1e5), (1.1e5, 1e5), (2e5, 1e5), (11e5, 1e5),
                                      (150e5, 1e5), (250e5, 150e5), (1e5, 0.3e5),
                                      (0.3e5, 0.05e5), (100.001e5, 100e5)])
def test_orifice_velocity_is_seed_eq_4(mixture, p_t, p_s):
    values = evaluate(mixture, p_t, p_s)
    reference = orifice_velocity(p_t, p_s)
    assert values["velocity"] == pytest.approx(reference, rel=1e-9)
    # the mean specific volume is the Eq. 4 bracket over 2 (p_t - p_s)
    assert values["mean_volume"] == pytest.approx(reference**2 / (2 * (p_t - p_s)), rel=1e-9)


def test_orifice_velocity_incompressible_limit(pure_liquid_mixture):
    # y = 0 and dp << B_0: c = sqrt(2 dp / rho_L0); the relative error of that
    # limit is about dp / (4 B_0), 1.6e-4 at 10 bar
    for dp in (0.1e5, 1e5, 10e5):
        values = evaluate(pure_liquid_mixture, P_0 + dp, P_0)
        assert values["velocity"] == pytest.approx(math.sqrt(2 * dp / RHO_L0), rel=1e-3)


def test_orifice_velocity_at_and_against_equal_pressures(mixture):
    equal = evaluate(mixture, 50e5, 50e5)
    assert equal["velocity"] == 0.0
    # with no pressure difference the mean specific volume is v(p) itself
    assert equal["mean_volume"] == pytest.approx(specific_volume(50e5), rel=1e-12)
    # Eq. 4 holds for p_t >= p_s; the function returns 0 for a reversed pair
    assert evaluate(mixture, 1e5, 50e5)["velocity"] == 0.0


@pytest.mark.parametrize("relative_difference", [0.5e-3, 0.999e-3, 1.001e-3, 2e-3])
def test_mean_specific_volume_is_continuous_across_its_series_switch(mixture, relative_difference):
    # inverse_log_mean switches from a cubic series to log(a/b)/(a - b) at
    # |a - b| = 1e-3 b; both sides must agree with the exact value (seed Eq. 4
    # bracket evaluated with log1p) to 1e-11
    for p_s in (0.3e5, 1e5, 100e5):
        p_t = p_s * (1 + relative_difference)
        reference = orifice_velocity(p_t, p_s) ** 2 / (2 * (p_t - p_s))
        assert evaluate(mixture, p_t, p_s)["mean_volume"] == pytest.approx(reference, rel=1e-11)


def test_fluid_parameter_out_of_range_is_a_clear_error(folder):
    with pytest.raises(HydronetError) as error:
        hydronet.load(_circuit(folder, "{type: fluids/MixtureOil, gas_mass_fraction: -0.1}",
                               "FluidProbe"))
    message = str(error.value)
    assert "gas_mass_fraction" in message and "minimum" in message
