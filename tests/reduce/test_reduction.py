"""The reduce stage: aliases, matching, BLT order, loops, der() and high index.

Some tests build a FlatSystem by hand (the stage's input type), others load
small circuits from tests/data/.
"""
import math
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest
import sympy

import hydronet
from hydronet.errors import HighIndexWarning, Location, StructureError
from hydronet.lang.expressions import TIME, Der
from hydronet.network.flat import FlatEquation, FlatSystem, FlatVariable, Origin
from hydronet.reduce import Assignment, ImplicitBlock, reduce_system
from hydronet.reduce.derivatives import expand_derivatives
from hydronet.reduce.reduced import der_symbol

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
EXAMPLES = sorted((ROOT / "circuits" / "examples").glob("*.yaml"))


def symbol(name):
    return sympy.Symbol(name, real=True)


def hand_system(variables, equations):
    """A FlatSystem from {name: start or None} and [(residual, item, line)]."""
    flat = FlatSystem(name="hand", file="hand.yaml")
    for name, start in variables.items():
        origin = Origin("part", "test/Part", name, Location("Part.yaml", 3))
        flat.variables[name] = FlatVariable(name, "1", start, 1.0, "", "variable", origin)
    for residual, item, line in equations:
        origin = Origin("part", "test/Part", item, Location("Part.yaml", line), f"{item} text")
        flat.equations.append(FlatEquation(residual, origin))
    return flat


# ------------------------------------------------------------------- aliases
def test_aliases_of_a_connected_network_with_their_signs():
    compiled = hydronet.load(ROOT / "circuits/examples/orifice_discharge.yaml").compile()
    aliases = compiled.reduced.aliases
    assert aliases["orifice.a.p"] == (1, "chamber.p")
    assert aliases["chamber.port.p"] == (1, "chamber.p")
    assert aliases["chamber.port.m_flow"] == (-1, "orifice.m_flow")
    assert aliases["orifice.b.m_flow"] == (-1, "orifice.m_flow")
    assert compiled.reduced.statistics.aliases_removed == len(aliases)
    result = compiled.simulate(t_end=0.01)
    assert np.array_equal(result["chamber.port.m_flow"], -result["orifice.m_flow"])
    assert np.array_equal(result["outlet.p"], result["chamber.p"])


def test_contradictory_aliases_are_refused():
    a, b = symbol("a"), symbol("b")
    flat = hand_system({"a": None, "b": None}, [(a - b, "same", 5), (a + b, "opposite", 6)])
    with pytest.raises(StructureError, match="a = b and a = -b") as caught:
        reduce_system(flat)
    assert caught.value.location.line == 6


# ------------------------------------------------------------------ matching
def test_under_determined_report_names_the_free_variable_and_its_origin():
    x = symbol("x")
    flat = hand_system({"x": None, "y": None}, [(x - 1, "fix_x", 7)])
    with pytest.raises(StructureError) as caught:
        reduce_system(flat)
    message = str(caught.value)
    assert "under-determined" in message and "1 equations for 2 unknowns" in message
    assert "y (from part (test/Part) y at Part.yaml:3)" in message


def test_over_determined_report_lists_suspects_with_origins(tmp_path):
    path = tmp_path / "clash.yaml"
    path.write_text(textwrap.dedent("""
        schema_version: 1
        circuit: clash
        components:
          supply: {type: hydraulic/PressureSource, p: 100 bar}
          tank: {type: hydraulic/PressureSource, p: 1 bar}
        nodes:
          joined: [supply.port, tank.port]
        """).lstrip())
    with pytest.raises(StructureError) as caught:
        hydronet.load(path).compile()
    message = str(caught.value)
    assert "over-determined" in message
    assert "supply (hydraulic/PressureSource) imposed_pressure at" in message
    assert "tank (hydraulic/PressureSource) imposed_pressure at" in message
    assert "PressureSource.yaml:8 'port.p == p'" in message
    assert "nothing determines:\n    supply.port.m_flow" in message
    assert caught.value.instance == "supply"


# ----------------------------------------------------------------- BLT order
def assert_evaluation_order(reduced):
    known = {s.symbol for s in reduced.states} | {p.symbol for p in reduced.parameters}
    known.add(TIME)
    for step in reduced.steps:
        if isinstance(step, Assignment):
            missing = step.expression.free_symbols - known
            assert not missing, f"{step.target} reads {missing} before they are computed"
            known.add(step.target)
        else:
            inside = known | set(step.tearing)
            for assignment in step.inner:
                assert assignment.expression.free_symbols <= inside
                inside.add(assignment.target)
            for residual, _ in step.residuals:
                assert residual.free_symbols <= inside
            known = inside
    for state in reduced.states:
        assert state.derivative in known, f"nothing computes der({state.name})"


@pytest.mark.parametrize("path", EXAMPLES + [DATA / "pump_bench.yaml",
                                             DATA / "nonlinear_loop.yaml"],
                         ids=lambda p: p.stem)
def test_steps_are_in_evaluation_order(path):
    assert_evaluation_order(hydronet.load(path).reduce())


def test_blt_blocks_of_a_chain_come_out_in_dependency_order():
    # z depends on y, y on x: given in the wrong order on purpose
    x, y, z = symbol("x"), symbol("y"), symbol("z")
    flat = hand_system({"x": None, "y": None, "z": None},
                       [(z - 2 * y - sympy.sin(x), "z_law", 9), (y - x**3, "y_law", 8),
                        (x - 2, "x_law", 7)])
    reduced = reduce_system(flat)
    assert [str(s.target) for s in reduced.steps] == ["x", "y", "z"]
    assert reduced.statistics.block_sizes == [1, 1, 1]


# ------------------------------------------------------------------- loops
def test_linear_algebraic_loop_is_solved_exactly():
    compiled = hydronet.load(DATA / "linear_loop.yaml").compile()
    statistics = compiled.reduced.statistics
    assert statistics.implicit_blocks == 1 and statistics.nonlinear_blocks == 0
    # one tearing variable, linear: replaced by its closed form, no Newton loop in the code
    assert not any(isinstance(s, ImplicitBlock) for s in compiled.reduced.steps)
    assert "for iteration" not in compiled.source
    result = compiled.simulate()
    G1, G2, p_high, p_low = 2e-7, 6e-7, 100e5, 1e5
    p_middle = (G1 * p_high + G2 * p_low) / (G1 + G2)          # hand solution: 25.75 bar
    assert result["middle.p"][-1] == pytest.approx(p_middle, rel=1e-14)
    assert result["first.m_flow"][-1] == pytest.approx(G1 * (p_high - p_middle), rel=1e-12)


def test_singular_linear_loop_is_a_structure_error(tmp_path):
    path = tmp_path / "singular.yaml"
    path.write_text(textwrap.dedent("""
        schema_version: 1
        circuit: singular
        components:
          bad: {type: testparts/DependentEquations}
        """).lstrip())
    with pytest.raises(StructureError) as caught:
        hydronet.load(path, library_paths=[DATA]).compile()
    message = str(caught.value)
    assert "linearly dependent" in message and caught.value.instance == "bad"
    assert "'x + y == 1'" in message and "'2 * x + 2 * y == 3'" in message
    assert caught.value.location.file.endswith("DependentEquations.yaml")


def test_nonlinear_algebraic_loop_is_solved_by_newton_in_generated_code():
    compiled = hydronet.load(DATA / "nonlinear_loop.yaml").compile()
    assert compiled.reduced.statistics.nonlinear_blocks == 1
    source = compiled.source
    assert "# nonlinear algebraic loop in" in source and "for iteration in range(50):" in source
    assert "raise ArithmeticError" in source
    K1, K2, p_high, p_low = 2e-5, 1e-5, 100e5, 1e5
    # K1 sqrt(p_h - p_m) = K2 sqrt(p_m - p_l)  =>  p_m = (K1^2 p_h + K2^2 p_l) / (K1^2 + K2^2)
    p_middle = (K1**2 * p_high + K2**2 * p_low) / (K1**2 + K2**2)   # 80.2 bar
    result = compiled.simulate()
    # Newton stops when the step is below 1e-12 of the value: 1e-10 leaves margin
    assert result["middle.p"][-1] == pytest.approx(p_middle, rel=1e-10)
    flow = K1 * math.sqrt(p_high - p_middle)
    assert result["first.m_flow"][-1] == pytest.approx(flow, rel=1e-10)
    assert result["second.m_flow"][-1] == pytest.approx(flow, rel=1e-10)
    # a run-time parameter changes the loop's solution without regeneration
    changed = compiled.simulate(params={"second.K": 4e-5})
    K2 = 4e-5
    p_middle = (K1**2 * p_high + K2**2 * p_low) / (K1**2 + K2**2)
    assert changed["middle.p"][-1] == pytest.approx(p_middle, rel=1e-10)


# ------------------------------------------------------------ der() and chain rule
def test_der_of_an_expression_uses_the_chain_rule():
    x, y = symbol("x"), symbol("y")
    flat = hand_system({"x": None, "y": None}, [
        (Der(x * y) - 1, "product", 3),
        (Der(sympy.sin(TIME) * x + y**2) - 2, "with_time", 4)])
    residuals, differentiated, _ = expand_derivatives(flat)
    dx, dy = der_symbol("x"), der_symbol("y")
    assert sorted(differentiated) == ["x", "y"]
    assert sympy.expand(residuals[0] - (y * dx + x * dy - 1)) == 0
    assert sympy.expand(residuals[1] - (sympy.cos(TIME) * x + sympy.sin(TIME) * dx
                                        + 2 * y * dy - 2)) == 0


def test_conservative_volume_matches_the_closed_form_exponential():
    # d(rho(p) V)/dt = rho'(p) V dp/dt = -rho(p) G (p - p_tank), rho' = rho/B, so
    # dp/dt = -B G (p - p_tank) / V as for hydraulic/Volume: p - p_tank decays
    # with tau = V / (B G) = 0.5e-3 / (1.6e9 * 1e-11) = 31.25 ms.
    compiled = hydronet.load(DATA / "chain_rule_discharge.yaml").compile()
    assert [s.name for s in compiled.reduced.states] == ["chamber.p"]
    result = compiled.simulate()
    tau = 0.5e-3 / (1.6e9 * 1e-11)
    exact = 1e5 + (100e5 - 1e5) * np.exp(-result.t / tau)
    # rtol 1e-8 run: 1e-6 of the initial pressure difference leaves a 10x margin
    assert np.max(np.abs(result["chamber.p"] - exact)) < 1e-6 * 99e5


def test_der_of_an_expression_containing_der_is_refused():
    # der(der(x)) of a variable is supported (tests/reduce/test_second_derivative.py);
    # der(der(x) * x) is not, and must not silently become der(x)**2.
    x = symbol("x")
    flat = hand_system({"x": None}, [(Der(Der(x) * x), "nested", 5)])
    with pytest.raises(StructureError, match="der\\(\\) of an expression that contains der"):
        reduce_system(flat)


# ---------------------------------------------------------------- high index
def test_joined_volumes_with_equal_starts_keep_one_state_and_warn():
    with pytest.warns(HighIndexWarning) as record:
        compiled = hydronet.load(DATA / "joined_volumes.yaml").compile()
    message = str(record[0].message)
    assert "first and second are joined directly" in message
    assert "node joined at" in message and "joined_volumes.yaml:13" in message
    assert [s.name for s in compiled.reduced.states] == ["first.p"]
    assert compiled.reduced.aliases["second.p"] == (1, "first.p")
    # the pair behaves as one volume V1 + V2: tau = (0.5 + 1.5) L / (B G) = 125 ms
    result = compiled.simulate()
    tau = 2e-3 / (1.6e9 * 1e-11)
    exact = 1e5 + 99e5 * np.exp(-result.t / tau)
    assert np.max(np.abs(result["second.p"] - exact)) < 1e-6 * 99e5


def test_joined_volumes_with_different_starts_are_a_structure_error(tmp_path):
    text = (DATA / "joined_volumes.yaml").read_text().replace(
        "V: 1.5 L, p0: 100 bar", "V: 1.5 L, p0: 20 bar")
    path = tmp_path / "joined_volumes.yaml"
    path.write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(StructureError) as caught:
            hydronet.load(path).compile()
    error = caught.value
    message = str(error)
    assert "first and second are joined directly" in message
    assert "first.p = 1e+07, second.p = 2e+06" in message
    assert error.location.file == str(path) and error.location.line == 13  # the node
    assert error.instance == "second"
    assert "resistance" in error.fix


def test_damper_on_fixed_wall_adds_no_state_and_no_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")       # no HighIndexWarning for a Mass with a Damper
        compiled = hydronet.load(ROOT / "circuits/examples/spring_mass_damper.yaml").compile()
    assert [s.name for s in compiled.reduced.states] == ["body.s", "body.v"]
    # the damper's fixed flange velocity is the derivative of the wall constraint: 0
    steps = {str(s.target): s for s in compiled.reduced.steps if isinstance(s, Assignment)}
    assert steps["der(damper.flange_b.s)"].expression == 0
    assert "d/dt of fixed_position" in steps["der(damper.flange_b.s)"].origin.item


def test_mass_fixed_directly_to_a_wall_is_a_high_index_error(tmp_path):
    path = tmp_path / "stuck.yaml"
    path.write_text(textwrap.dedent("""
        schema_version: 1
        circuit: stuck
        components:
          wall: {type: mechanical/translational/Fixed}
          body: {type: mechanical/translational/Mass, m: 1 kg}
          spring: {type: mechanical/translational/Spring, k: 1 N/m}
          other_wall: {type: mechanical/translational/Fixed}
        nodes:
          glued: [wall.flange, body.flange_a]
          tied: [body.flange_b, spring.flange_a]
          anchored: [spring.flange_b, other_wall.flange]
        """).lstrip())
    with pytest.raises(StructureError, match="high-index") as caught:
        hydronet.load(path).compile()
    assert "body.s" in str(caught.value)
