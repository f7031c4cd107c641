"""Units at the edges: pint reads what users write, hydronet keeps SI.

Conversion factors below are exact definitions (1 bar = 1e5 Pa, 1 L = 1e-3
m^3, 1 rev/min = 2 pi/60 rad/s, 1 deg = pi/180 rad), so they are compared to
1e-12 relative (float rounding only).
"""
import math
import textwrap

import pytest

import hydronet
from hydronet.errors import UnitError
from hydronet.units import check_si, looks_like_quantity, to_si


@pytest.mark.parametrize("text, unit, si", [
    ("150 bar", "Pa", 150e5),
    ("1 L", "m^3", 1e-3),
    ("84.7 cm^3", "m^3", 84.7e-6),
    ("30 L/min", "m^3/s", 30e-3 / 60),
    ("1500 rpm", "rad/s", 1500 * 2 * math.pi / 60),
    ("12.7 deg", "rad", 12.7 * math.pi / 180),
    ("1e-11 m^3/(s*Pa)", "m^3/(s*Pa)", 1e-11),
    ("1.6 GPa", "Pa", 1.6e9),
    ("10 kN/m", "N/m", 1e4),
    ("20 N*s/m", "N*s/m", 20.0),
    ("10 mm", "m", 0.01),
    ("0.2 s", "s", 0.2),
    ("2e-7", "kg/(s*Pa)", 2e-7),     # text without a unit is SI, like a number
    (3, "Pa", 3.0),
    (2.5e-3, "m^3", 2.5e-3),
])
def test_quantities_convert_to_si(text, unit, si):
    assert to_si(text, unit, name="value") == pytest.approx(si, rel=1e-12)


def test_declared_units_must_be_coherent_si():
    check_si("m^3/(s*Pa)", None, "G")
    check_si("N*m", None, "tau")
    with pytest.raises(UnitError) as caught:
        check_si("bar", None, "p")
    assert "not coherent SI" in str(caught.value) and "kg / m / s ** 2" in caught.value.fix
    with pytest.raises(UnitError):
        check_si("L/min", None, "Q")


@pytest.mark.parametrize("text", ["150 barr", "1 __import__", "1 m^99999", "3 m; rm -rf",
                                  "1 " + "m*" * 200 + "m"])
def test_unreadable_units_are_refused(text):
    with pytest.raises(UnitError):
        to_si(text, "Pa", name="p")


def test_wrong_dimension_names_expected_and_received():
    with pytest.raises(UnitError) as caught:
        to_si("100 bar", "m^3", name="V")
    message = str(caught.value)
    assert "'V' = '100 bar'" in message
    assert "[length] ** 3" in message                    # expected
    assert "[mass] / [length] / [time] ** 2" in message  # received


def test_looks_like_quantity():
    assert looks_like_quantity("150 bar") and looks_like_quantity("2e-5")
    assert not looks_like_quantity("V_piston * 2") and not looks_like_quantity("bar")


CIRCUIT = """
schema_version: 1
circuit: wrong_unit
components:
  chamber: {type: hydraulic/Volume, V: 1 L, p0: 100 bar}
  orifice:
    type: hydraulic/LaminarOrifice
    G: 5 bar
  tank:    {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  outlet: [chamber.port, orifice.a]
  drain:  [orifice.b, tank.port]
"""


def test_wrong_dimension_in_a_circuit_names_file_line_instance_parameter(tmp_path):
    path = tmp_path / "wrong_unit.yaml"
    path.write_text(textwrap.dedent(CIRCUIT).lstrip())
    with pytest.raises(UnitError) as caught:
        hydronet.load(path)
    error = caught.value
    assert error.location.file == str(path) and error.location.line == 7   # the 'G:' line
    assert error.instance == "orifice"
    message = str(error)
    assert f"{path}:7" in message and "in 'orifice'" in message
    assert "'G' = '5 bar'" in message
    assert "m^3/(s*Pa)" in message and "[length] ** 4 * [time] / [mass]" in message  # expected
    assert "[mass] / [length] / [time] ** 2" in message                              # received


def test_wrong_dimension_of_a_default_names_the_component_file(tmp_path):
    part = tmp_path / "parts" / "Bad.yaml"
    part.parent.mkdir()
    part.write_text(textwrap.dedent("""
        schema_version: 1
        component: Bad
        doc: test
        ports: {port: hydraulic}
        parameters:
          p_set: {unit: Pa, default: 3 m, doc: pressure}
        equations: ["port.p == p_set"]
        """).lstrip())
    circuit = tmp_path / "c.yaml"
    circuit.write_text(textwrap.dedent("""
        schema_version: 1
        circuit: c
        components:
          bad: {type: parts/Bad}
          plug: {type: hydraulic/Plug}
        nodes:
          n: [bad.port, plug.port]
        """).lstrip())
    with pytest.raises(UnitError) as caught:
        hydronet.load(circuit)
    assert caught.value.location.file == str(part) and caught.value.location.line == 6
    assert "'p_set' = '3 m'" in str(caught.value)
