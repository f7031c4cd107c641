"""Lifted branches of the same conditions are written as one if statement
(codegen/python.py), and compute the numbers of the separate conditional
expressions they replace."""
import ast
import itertools
import math
import re
import types
from pathlib import Path

import numpy as np
import pytest
import sympy

import hydronet
from hydronet.codegen import generate, python
from hydronet.codegen.c import translate
from hydronet.codegen.forward import Statement
from hydronet.codegen.printer import ScalarPrinter
from hydronet.solve import c_build

ROOT = Path(__file__).resolve().parents[2]
END_STOPS = ROOT / "circuits" / "examples" / "mechanical_end_stops.yaml"


def _namespace(source: str) -> dict:
    namespace: dict = {}
    exec(compile(source, "<generated>", "exec"), namespace)
    return namespace


def _function(source: str, name: str) -> ast.FunctionDef:
    return next(node for node in ast.parse(source).body
                if isinstance(node, ast.FunctionDef) and node.name == name)


def _assigned(statements) -> set:
    return {node.targets[0].id for node in statements
            if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name)}


@pytest.fixture(scope="module")
def sources():
    """The end stops' module with branches together, and as separate conditional
    expressions (the grouping switched off)."""
    model = hydronet.load(END_STOPS)
    reduced = model.reduce()
    together = generate(reduced, model.describe_file).source
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(python, "_branches_together", lambda segments: {})
        apart = generate(reduced, model.describe_file).source
    return together, apart


def test_a_value_and_its_derivatives_share_one_if_statement(sources):
    together, apart = sources
    jacobian = _function(together, "jacobian")
    tests = [ast.unparse(node.test) for node in ast.walk(jacobian) if isinstance(node, ast.If)]
    force = "branch_slider_stops_f_0"
    slope = "branch_d_slider_stops_f_d_slider_s_0"
    (statement,) = [node for node in ast.walk(jacobian) if isinstance(node, ast.If)
                    and {force, slope} <= _assigned(node.body)]
    assert {force, slope} <= _assigned(statement.orelse)
    assert tests.count(ast.unparse(statement.test)) == 1       # the condition is tested once
    # written apart, each is a conditional expression of that same condition
    apart_jacobian = _function(apart, "jacobian")
    expressions = {node.targets[0].id: node.value for node in ast.walk(apart_jacobian)
                   if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name)}
    for name in (force, slope):
        assert isinstance(expressions[name], ast.IfExp)
        assert ast.unparse(expressions[name].test) == ast.unparse(statement.test)
    assert not any(isinstance(node, ast.If) for node in ast.walk(apart_jacobian))


def _states():
    """The slider and the plate below, inside and beyond their stops (-10..10 mm,
    0..0.31 rad), moving either way, so that every arm runs."""
    return [np.array(x) for x in itertools.product((-0.02, 0.0, 0.0105), (-1.0, 1.0),
                                                   (-0.1, 0.1, 0.3128), (-2.0, 2.0))]


@pytest.fixture(scope="module")
def parameters():
    return np.array(hydronet.load(END_STOPS).compile(backend="scipy").parameter_vector())


def test_branches_together_compute_the_numbers_of_branches_apart(sources, parameters):
    together, apart = map(_namespace, sources)
    w = together["initial_work"](parameters)
    for t, x in enumerate(_states()):
        for name in ("derivatives", "jacobian", "outputs"):
            a = together[name](0.01 * t, x, parameters, w.copy())
            b = apart[name](0.01 * t, x, parameters, w.copy())
            assert np.array_equal(a.view(np.int64), b.view(np.int64)), (name, x)


@pytest.mark.skipif(c_build.c_compiler() is None, reason="no C compiler")
def test_the_c_translation_of_the_if_statement_gives_the_bits_of_the_python(
        sources, parameters, tmp_path):
    pytest.importorskip("numba", reason="the C functions are called through numba's types")
    together, _ = sources
    assert re.search(r"if \(.*\) \{\n\s+branch_slider_stops_f_0 = .*;\n"
                     r"\s+branch_d_slider_stops_f_d_slider_s_0 = ",
                     translate(together, 4)["jacobian"])
    library = c_build.build_library(together, 4, tmp_path / "build")
    functions = c_build.python_callables(c_build.load_functions(library)[:3], 4, 10)
    python = _namespace(together)
    w = python["initial_work"](parameters)
    for t, x in enumerate(_states()):
        for name, function in zip(("derivatives", "jacobian", "outputs"), functions):
            expected = python[name](0.01 * t, x, parameters, w.copy())
            got = function(0.01 * t, x.copy(), parameters, w.copy())
            assert np.array_equal(expected.view(np.int64), got.view(np.int64)), (name, x)


def test_several_pieces_and_no_default_keep_the_meaning_of_the_conditional_expressions():
    """elif for the middle pieces, and NaN where no condition holds, as the
    printer's conditional expression (codegen/printer.py) gives."""
    x = sympy.Symbol("x", real=True)
    first = sympy.Piecewise((sympy.exp(x), x < -1), (sympy.log(x), x > 2), (x**3, x > 1))
    second = sympy.Piecewise((-x, x < -1), (1 / x, x > 2), (sympy.sqrt(x), x > 1))
    targets = [sympy.Symbol(name, real=True) for name in ("first", "second")]
    names = {x: "x", targets[0]: "first", targets[1]: "second"}
    printer = ScalarPrinter(names)
    statements = [Statement(target, expression, plain=True)
                  for target, expression in zip(targets, (first, second))]
    assert python._branches_together(statements) == {0: statements}
    writer = types.SimpleNamespace(print=printer.doprint, names=names)
    lines = python.Generator.branches(writer, statements, "    ")
    assert [line.split()[0] for line in lines if not line.startswith("     ")] == \
        ["if", "elif", "elif", "else:"]
    namespace = {"math": math}
    exec("def together(x):\n" + "\n".join(lines) + "\n    return first, second\n"
         f"def apart(x):\n    return {printer.doprint(first)}, {printer.doprint(second)}\n",
         namespace)
    for value in (-3.0, -1.0, 0.5, 1.5, 2.0, 7.0):
        assert np.array_equal(np.array(namespace["together"](value)).view(np.int64),
                              np.array(namespace["apart"](value)).view(np.int64)), value
    assert math.isnan(namespace["together"](0.5)[0])
