"""Tables in the hydronet language: interp / interp_periodic end to end (parse,
flatten, generated np.interp and segment slopes, Jacobian), the table-driven
orifice hydraulic/TableOrifice against a hand calculation of the orifice law,
and the errors for bad tables."""
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy
from scipy.optimize import brentq

import hydronet
from hydronet.codegen.printer import ScalarPrinter
from hydronet.errors import HydronetError, SchemaError, UnitError
from hydronet.lang.tables import TableData, interp, interp_slope

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "circuits/examples/hydraulic_table_orifice.yaml"

# ------------------------------------------------------- a table read on a state
# The curve (0, 1) -> (1, 3) -> (3, -1): slope +2 on [0, 1), -2 on [1, 3), and
# clamped (value held, slope 0) outside [0, 3].
READER = """\
schema_version: 1
component: TableReader
doc: Reads a table at a position that moves at unit speed (a test part).
parameters:
  x0: {unit: 1, default: 0, doc: start position}
  period: {unit: 1, default: 4, doc: period of the wrapped reading}
tables:
  curve:
    unit: [1, 1]
    doc: the test curve
    points:
      - [0, 1]
      - [1, 3]
      - [3, -1]
variables:
  position: {unit: 1, start: x0, doc: the table input}
  clamped: {unit: 1, start: 0, doc: integral of the clamped reading}
  wrapped: {unit: 1, start: 0, doc: integral of the periodic reading}
equations:
  - "der(position) == 1"
  - "der(clamped) == interp(curve, position)"
  - "der(wrapped) == interp_periodic(curve, position, period)"
"""

CIRCUIT = """\
schema_version: 1
circuit: table_reader
components:
  reader: {{type: parts/TableReader{modifications}}}
simulation: {{t_end: 1 s}}
"""


def write_reader(tmp_path, modifications="", part=READER):
    (tmp_path / "parts").mkdir(exist_ok=True)
    (tmp_path / "parts" / "TableReader.yaml").write_text(part)
    circuit = tmp_path / "table_reader.yaml"
    circuit.write_text(CIRCUIT.format(modifications=modifications))
    return circuit


@pytest.fixture(scope="module")
def reader(tmp_path_factory):
    return hydronet.load(write_reader(tmp_path_factory.mktemp("reader"))).compile()


def read(compiled, position):
    """(interp, interp_periodic) from derivatives(), and their slopes from jacobian()."""
    backend = compiled.backend
    p = compiled.parameter_vector()
    order = compiled.generated.state_names
    x = np.zeros(len(order))
    x[order.index("reader.position")] = position
    w = backend.initial_work(p)
    dx = backend.derivatives(0.0, x, p, w)
    jacobian = backend.jacobian(0.0, x, p, w)
    column = order.index("reader.position")
    clamped, wrapped = order.index("reader.clamped"), order.index("reader.wrapped")
    return (dx[clamped], dx[wrapped], jacobian[clamped, column], jacobian[wrapped, column])


# hand values: (x, interp, slope) on the curve above, exact in binary floating point
HAND = [(0.0, 1.0, 2.0), (0.25, 1.5, 2.0), (0.5, 2.0, 2.0), (1.0, 3.0, -2.0),
        (2.0, 1.0, -2.0), (2.5, 0.0, -2.0),
        (-1.0, 1.0, 0.0), (-1e9, 1.0, 0.0), (3.0, -1.0, 0.0), (7.5, -1.0, 0.0)]


@pytest.mark.parametrize("x, value, slope", HAND)
def test_generated_interp_is_linear_and_clamped_with_segment_slopes(reader, x, value, slope):
    clamped, _, clamped_slope, _ = read(reader, x)
    assert clamped == pytest.approx(value, abs=1e-15)
    assert clamped_slope == pytest.approx(slope, abs=1e-15)


# period 4: x is wrapped into [0, 4); [3, 4) lies beyond the last point (held at -1)
@pytest.mark.parametrize("x, wrapped_x", [(0.5, 0.5), (4.5, 0.5), (-3.5, 0.5), (6.0, 2.0),
                                          (-0.5, 3.5), (401.25, 1.25)])
def test_generated_interp_periodic_wraps_the_input(reader, x, wrapped_x):
    _, wrapped, _, wrapped_slope = read(reader, x)
    expected = next((v for xx, v, _ in HAND if xx == wrapped_x), None)
    if expected is None:  # 1.25 and 3.5: by hand on the curve
        expected = {1.25: 2.5, 3.5: -1.0}[wrapped_x]
    expected_slope = {0.5: 2.0, 2.0: -2.0, 1.25: -2.0, 3.5: 0.0}[wrapped_x]
    assert wrapped == pytest.approx(expected, abs=1e-12)
    assert wrapped_slope == pytest.approx(expected_slope, abs=1e-12)


def test_reading_integrates_to_the_area_under_the_curve(reader):
    # from x0 = 0 over 3 s the position sweeps the whole curve: the integral is the
    # trapezoid areas (1 + 3)/2 * 1 + (3 - 1)/2 * 2 = 2 + 2 = 4 (tolerance: rtol 1e-8)
    result = reader.simulate(t_end=3.0, rtol=1e-10, atol=1e-12)
    assert result["reader.clamped"][-1] == pytest.approx(4.0, rel=1e-7)
    assert result["reader.wrapped"][-1] == pytest.approx(4.0, rel=1e-7)


def test_sympy_functions_evaluate_numbers_and_differentiate():
    table = TableData("curve", [0.0, 1.0, 3.0], [1.0, 3.0, -1.0])
    x = sympy.Symbol("x", real=True)
    assert float(interp(table, sympy.Float(0.5))) == 2.0
    assert float(interp(table, sympy.Float(-2.0))) == 1.0
    assert sympy.diff(interp(table, x**2), x) == 2 * x * interp_slope(table, x**2)
    assert sympy.diff(interp_slope(table, x), x) == 0
    assert float(interp_slope(table, sympy.Float(2.0))) == -2.0
    assert float(interp_slope(table, sympy.Float(3.0))) == 0.0   # at and beyond the end
    # the printed slope: one array lookup with x printed once
    tables = {}
    text = ScalarPrinter({x: "x"}, tables).doprint(interp_slope(table, x))
    assert text == "TABLE_curve_SLOPE[np.searchsorted(TABLE_curve_X, x, side='right')]"
    namespace = {"np": np, "TABLE_curve_X": np.array(table.xs),
                 "TABLE_curve_SLOPE": np.array(table.slopes())}
    for value, slope in [(-1.0, 0.0), (0.0, 2.0), (0.999, 2.0), (1.0, -2.0), (2.9, -2.0),
                         (3.0, 0.0), (10.0, 0.0)]:
        assert eval(text, namespace, {"x": value}) == slope, value


def test_modification_replaces_the_points_with_quantities(tmp_path):
    # new points in the circuit, the x column in percent of 1: 50 % = 0.5
    circuit = write_reader(tmp_path, ", curve: [[0, 10], ['50 percent', 20], [1, 0]]")
    compiled = hydronet.load(circuit).compile()
    clamped, _, slope, _ = read(compiled, 0.25)
    assert clamped == pytest.approx(15.0, abs=1e-12)   # halfway from 10 to 20
    assert slope == pytest.approx(20.0, abs=1e-12)     # (20 - 10) / 0.5
    assert read(compiled, 0.75)[2] == pytest.approx(-40.0, abs=1e-12)


# ------------------------------------------------------------ the table orifice
# fluids/MixtureOil defaults (PUMP_MODEL.md section 11.1), gas-free in the example
RHO_L0, P_0, B_0 = 860.0, 1.0e5, 1.6e9
C_D, DP_TRANSITION = 0.7, 2e3       # the orifice defaults
P_SUPPLY, P_TANK = 200e5, 1e5       # as in the example circuit
MM2, DEG = 1e-6, math.pi / 180


def orifice_law(area, p_high, p_low):
    """Seed Eq. 3-4 with y = 0, written out by hand: v(p) = 1/(rho_L0 (1 + (p - p0)/B0)),
    the integral of v dp from p_low to p_high is (B0/rho_L0) ln((B0 + p_high - p0) /
    (B0 + p_low - p0)), c = sqrt(2 * integral), and with the regularisation of
    section 2 m_flow = rho(p_low) C_d area c sqrt(dp) / (dp^2 + dp_cr^2)^(1/4)."""
    dp = p_high - p_low
    integral = B_0 / RHO_L0 * math.log((B_0 + p_high - P_0) / (B_0 + p_low - P_0))
    rho_low = RHO_L0 * (1 + (p_low - P_0) / B_0)
    return rho_low * C_D * area * math.sqrt(2 * integral / dp) * dp \
        / (dp**2 + DP_TRANSITION**2) ** 0.25


@pytest.fixture(scope="module")
def kidney():
    return hydronet.load(EXAMPLE).compile()


def observe(compiled, chamber_pressure, angle):
    backend = compiled.backend
    p = compiled.parameter_vector()
    states = compiled.generated.state_names
    x = np.zeros(len(states))
    x[states.index("chamber.p")] = chamber_pressure
    x[states.index("shaft.phi")] = angle
    y = backend.outputs(0.0, x, p, backend.initial_work(p))
    names = compiled.generated.output_names
    return {name: y[k] for k, name in enumerate(names)}


# (angle, area by hand from the table 0/30/150/180/360 deg -> 0/20/20/0/0 mm^2, period 360)
KIDNEY = [(0.0, 0.0), (15.0, 10.0), (30.0, 20.0), (90.0, 20.0), (165.0, 10.0),
          (170.0, 20.0 / 3), (270.0, 0.0), (375.0, 10.0), (525.0, 10.0), (-195.0, 10.0)]


@pytest.mark.parametrize("angle_deg, area_mm2", KIDNEY)
def test_table_orifice_is_the_orifice_law_at_the_tabulated_area(kidney, angle_deg, area_mm2):
    p_chamber = 150e5
    values = observe(kidney, p_chamber, angle_deg * DEG)
    assert values["kidney.open_area"] == pytest.approx(area_mm2 * MM2, rel=1e-12, abs=1e-20)
    # the generated orifice against the hand formula: rounding only (rtol 1e-12)
    expected = orifice_law(area_mm2 * MM2, p_chamber, P_TANK)
    assert values["kidney.m_flow"] == pytest.approx(expected, rel=1e-12, abs=1e-18)


def test_open_kidney_divides_the_supply_pressure_and_closed_one_holds_it(kidney):
    # Open (30..150 deg of each 20 ms revolution) the chamber settles where the inlet
    # orifice (20 mm^2) passes what the kidney (20 mm^2) lets out; the chamber time
    # constant is tens of microseconds, so at 126 deg (7 ms) it is settled to 1e-6.
    result = kidney.simulate()
    open_pressure = brentq(lambda p: orifice_law(20 * MM2, P_SUPPLY, p)
                           - orifice_law(20 * MM2, p, P_TANK), 2e5, 199e5, xtol=1e-6)
    assert 0.99 < open_pressure / ((P_SUPPLY + P_TANK) / 2) < 1.01  # about half, as expected
    for t in (0.007, 0.027):                   # 126 deg in the first and second revolution
        k = int(np.argmin(np.abs(result.t - t)))
        assert result["chamber.p"][k] == pytest.approx(open_pressure, rel=1e-5)
    for t in (0.015, 0.035):                   # 270 deg: the kidney is shut
        k = int(np.argmin(np.abs(result.t - t)))
        assert result["chamber.p"][k] == pytest.approx(P_SUPPLY, rel=1e-6)


def test_table_orifice_jacobian_matches_central_differences(kidney):
    backend = kidney.backend
    p = kidney.parameter_vector()
    states = kidney.generated.state_names
    # inside the opening ramp, the flat part and the closing ramp of two revolutions
    # (pressure, angle, whether the area changes with the angle there)
    for pressure, angle, ramp in [(150e5, 15 * DEG, True), (120e5, 90 * DEG, False),
                                  (80e5, 525 * DEG, True), (180e5, 170 * DEG, True)]:
        x = np.zeros(len(states))
        x[states.index("chamber.p")] = pressure
        x[states.index("shaft.phi")] = angle
        w = backend.initial_work(p)
        jacobian = backend.jacobian(0.0, x, p, w)
        differences = np.empty_like(jacobian)
        steps = {"chamber.p": 1.0, "shaft.phi": 1e-6}   # Pa, rad
        for j, name in enumerate(states):
            step = steps[name]
            up, down = x.copy(), x.copy()
            up[j] += step
            down[j] -= step
            differences[:, j] = (backend.derivatives(0.0, up, p, w)
                                 - backend.derivatives(0.0, down, p, w)) / (2 * step)
        column = states.index("shaft.phi")
        row = states.index("chamber.p")
        # the area slope reaches the Jacobian on the ramps, and is 0 on the flat part
        assert (jacobian[row, column] != 0.0) == ramp
        # central differences inside a segment: the area is linear in the angle, so the
        # only error is rounding; 1e-6 relative per entry
        assert jacobian == pytest.approx(differences, rel=1e-6, abs=1e-9)


SCRIPT = """
import sys, hydronet
print(hydronet.load(sys.argv[1]).compile().generated.source_hash)
"""


def test_generated_source_with_tables_is_byte_identical(kidney):
    source = kidney.source
    assert "TABLE_kidney_area_table_X = np.array([0.0, 0.5235987755982988, " in source
    assert "np.interp(" in source and "TABLE_kidney_area_table_SLOPE[np.searchsorted(" in source
    hashes = set()
    for seed in ("0", "777"):
        run = subprocess.run([sys.executable, "-c", SCRIPT, str(EXAMPLE)], capture_output=True,
                             text=True, env=dict(os.environ, PYTHONHASHSEED=seed), cwd=ROOT,
                             check=True)
        hashes.add(run.stdout.strip().splitlines()[-1])
    assert hashes == {kidney.generated.source_hash}


# ----------------------------------------------------------------------- errors
def expect_error(tmp_path, part, kind, *fragments, modifications=""):
    circuit = write_reader(tmp_path, modifications, part)
    with pytest.raises(kind) as caught:
        hydronet.load(circuit).compile()
    message = str(caught.value)
    for fragment in fragments:
        assert fragment in message, message
    return message


def test_breakpoints_must_increase(tmp_path):
    part = READER.replace("- [1, 3]", "- [0, 3]")
    message = expect_error(tmp_path, part, SchemaError, "must increase strictly",
                           "'curve'", "TableReader.yaml:13", "Fix: sort the rows")
    assert "row 2" in message


def test_a_cell_of_the_wrong_dimension_is_a_unit_error(tmp_path):
    part = READER.replace("unit: [1, 1]", "unit: [rad, m^2]").replace("- [1, 3]",
                                                                      "- [1, 3 bar]")
    expect_error(tmp_path, part, UnitError, "TableReader.yaml:13", "curve", "row 2 column 2")


def test_a_table_needs_two_rows_of_pairs(tmp_path):
    expect_error(tmp_path, READER, SchemaError, "at least two rows", "table_reader.yaml:4",
                 modifications=", curve: [[0, 1]]")
    expect_error(tmp_path, READER, SchemaError, "not a pair",
                 modifications=", curve: [[0, 1, 2], [1, 2, 3]]")
    expect_error(tmp_path, READER.replace("- [3, -1]", "- [3, 1.0e+999]"), SchemaError,
                 "row 3, column 2 of table 'curve'", "not finite", "TableReader.yaml:14")


def test_unknown_table_in_interp_suggests_the_declared_one(tmp_path):
    part = READER.replace("interp(curve, position)", "interp(curv, position)")
    expect_error(tmp_path, part, SchemaError, "no table 'curv'", "Did you mean 'curve'?",
                 "TableReader.yaml:", "Fix: declare it under 'tables:'")


def test_a_table_is_not_a_value_and_interp_needs_a_table_name(tmp_path):
    part = READER.replace("der(position) == 1", "der(position) == curve")
    expect_error(tmp_path, part, SchemaError, "uses the table 'curve' as a value",
                 "interp(curve, x)")
    part = READER.replace("interp(curve, position)", "interp(2 * position, position)")
    expect_error(tmp_path, part, HydronetError, "must be the name of a table")
    part = READER.replace("interp(curve, position)", "interp(curve)")
    expect_error(tmp_path, part, HydronetError, "interp() takes 2 arguments")


def test_a_misspelt_table_modification_is_named(tmp_path):
    expect_error(tmp_path, READER, SchemaError, "'curev' is not a parameter of",
                 "Did you mean 'curve'?", modifications=", curev: [[0, 1], [1, 2]]")


def test_new_points_are_not_served_from_the_model_cache(tmp_path, monkeypatch):
    # the cache key hashes the flat system: it must change with the points
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path / "cache"))
    first = write_reader(tmp_path, ", curve: [[0, 1], [1, 3]]")
    assert read(hydronet.load(first).compile(), 0.5)[0] == pytest.approx(2.0, abs=1e-15)
    second = write_reader(tmp_path, ", curve: [[0, 1], [1, 5]]")
    assert read(hydronet.load(second).compile(), 0.5)[0] == pytest.approx(3.0, abs=1e-15)
    assert len(list((tmp_path / "cache" / "models").glob("*.generated.pickle"))) == 2


WRAPPER = """\
schema_version: 1
component: Wrapper
doc: A composite that passes its own table down to its part (a test part).
tables:
  outer_curve:
    unit: [1, 1]
    doc: the curve handed to the reader
    points: [[0, 0], [2, 8]]
components:
  reader: {type: parts/TableReader, curve: outer_curve}
"""


def test_a_composite_passes_its_table_down_by_name(tmp_path):
    write_reader(tmp_path)
    (tmp_path / "parts" / "Wrapper.yaml").write_text(WRAPPER)
    circuit = tmp_path / "wrapped.yaml"
    circuit.write_text("schema_version: 1\ncircuit: wrapped\ncomponents:\n"
                       "  box: {type: parts/Wrapper}\nsimulation: {t_end: 1 s}\n")
    compiled = hydronet.load(circuit).compile()
    backend, p = compiled.backend, compiled.parameter_vector()
    states = compiled.generated.state_names
    x = np.zeros(len(states))
    x[states.index("box.reader.position")] = 0.5
    dx = backend.derivatives(0.0, x, p, backend.initial_work(p))
    assert dx[states.index("box.reader.clamped")] == pytest.approx(2.0, abs=1e-15)  # 4 * 0.5
    (tmp_path / "parts" / "Wrapper.yaml").write_text(WRAPPER.replace("curve: outer_curve",
                                                                     "curve: outer_curv"))
    with pytest.raises(SchemaError, match="Did you mean 'outer_curve'"):
        hydronet.load(circuit)


@pytest.mark.slow   # a fresh numba compilation of the model takes about a minute
def test_numba_compiles_the_table_functions(kidney):
    # np.interp and np.searchsorted(side='right') on module-level arrays in nopython
    # mode: the compiled functions give the reference backend's numbers (rtol 1e-12)
    pytest.importorskip("numba")
    from hydronet.solve.compiled_backend import _compile
    functions = _compile(kidney.generated)
    p = kidney.parameter_vector()
    for angle in (15 * DEG, 165 * DEG, 525 * DEG):
        x = np.array([150e5, angle])
        w = kidney.backend.initial_work(p)
        assert functions.jacobian(0.0, x, p, w.copy()) == pytest.approx(
            kidney.backend.jacobian(0.0, x, p, w.copy()), rel=1e-12)
        assert functions.derivatives(0.0, x, p, w.copy()) == pytest.approx(
            kidney.backend.derivatives(0.0, x, p, w.copy()), rel=1e-12)


def test_a_literal_period_must_be_positive(tmp_path):
    part = READER.replace("interp_periodic(curve, position, period)",
                          "interp_periodic(curve, position, 0)")
    expect_error(tmp_path, part, SchemaError, "not positive", "TableReader.yaml:",
                 "Fix: give a positive period")
