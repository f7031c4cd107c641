"""The compiled backend's C path: the generated Python translated to C
(hydronet/codegen/c.py), built by the system compiler (hydronet/solve/c_build.py).

The translation must compute exactly what the Python text computes (same
operations in the same order, so equal bits), fall back to numba where it
does not know a construct or there is no compiler, and report a model that
raises in C as the Python text would.
"""
import ast
import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("numba", reason="the compiled backend needs numba")

import hydronet  # noqa: E402
from hydronet.codegen.c import Untranslatable, translate  # noqa: E402
from hydronet.solve import c_build, compiled_backend  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
CIRCUITS = [ROOT / "circuits" / "examples" / "orifice_discharge.yaml",
            ROOT / "circuits" / "validation" / "pump_fe_9.yaml",
            ROOT / "tests" / "data" / "pump_bench.yaml",      # loops over a count array
            ROOT / "tests" / "data" / "nonlinear_loop.yaml"]   # a Newton loop (for ... else)

needs_compiler = pytest.mark.skipif(c_build.c_compiler() is None, reason="no C compiler")


def _python_functions(generated):
    namespace = {}
    exec(compile(generated.source, "generated", "exec"), namespace)
    return namespace


@needs_compiler
@pytest.mark.parametrize("path", CIRCUITS, ids=lambda p: p.stem)
def test_c_functions_give_the_bits_of_the_python_text(path, tmp_path):
    generated = hydronet.load(path).compile(backend="scipy").generated
    n = len(generated.state_names)
    library = c_build.build_library(generated.source, n, tmp_path / "build")
    assert library is not None and library.exists()
    c_functions = c_build.python_callables(c_build.load_functions(library)[:3], n,
                                           len(generated.output_names))
    python = _python_functions(generated)
    p = python["derived_parameters"](np.array(generated.parameter_values, dtype=float))
    x0 = python["initial_state"](p)
    rng = np.random.default_rng(7)
    for t in (0.0, 1.7e-3, 0.0123):
        x = x0 * (1 + 0.02 * rng.standard_normal(n)) + 1e3 * rng.standard_normal(n)
        for name, c_function in zip(("derivatives", "jacobian", "outputs"), c_functions):
            w = python["initial_work"](p)
            expected = python[name](t, x.copy(), p, w.copy())
            got = c_function(t, x.copy(), p, w.copy())
            assert np.array_equal(expected, got, equal_nan=True), name


LOOKUPS = '''
import math
import numpy as np
TABLE_T_X = np.array([0.0, 1.0, 3.0])
TABLE_T_Y = np.array([0.0, 10.0, 30.0])
TABLE_T_SLOPE = np.array([0.0, 10.0, 10.0, 0.0])

def derivatives(t, x, p, w):
    """doc"""
    dx = np.empty(3)
    dx[0] = (x[0] - 1.5) % 1.0
    dx[1] = np.interp(x[1], TABLE_T_X, TABLE_T_Y)
    dx[2] = TABLE_T_SLOPE[np.searchsorted(TABLE_T_X, x[1], side='right')]
    return dx

def jacobian(t, x, p, w):
    jac = np.zeros((3, 3))
    jac[1, 2] = 2.0
    return jac

def outputs(t, x, p, w):
    y = np.empty(1)
    y[0] = x[0]
    return y
'''


@needs_compiler
@pytest.mark.parametrize("x0, x1", [(-2.7, -1.0), (0.2, 0.0), (1.5, 1.0), (3.9, 2.2), (7.0, 5.0)])
def test_python_modulo_and_table_lookups_keep_their_python_meaning(tmp_path, x0, x1):
    # Python's % takes the divisor's sign (C's fmod does not); np.interp clamps at
    # both ends; the slope table is 0 outside and right-continuous at breakpoints
    library = c_build.build_library(LOOKUPS, 3, tmp_path / "build")
    derivatives, jacobian, _ = c_build.python_callables(c_build.load_functions(library)[:3], 3, 1)
    namespace = {}
    exec(compile(LOOKUPS, "lookups", "exec"), namespace)
    x, p, w = np.array([x0, x1, 0.0]), np.zeros(1), np.zeros(1)
    assert np.array_equal(derivatives(0.0, x, p, w), namespace["derivatives"](0.0, x, p, w))
    assert np.array_equal(jacobian(0.0, x, p, w), namespace["jacobian"](0.0, x, p, w))
    assert 0.0 <= derivatives(0.0, x, p, w)[0] < 1.0


MIN_MAX = '''
import math
import numpy as np

def derivatives(t, x, p, w):
    dx = np.empty(3)
    dx[0] = min(x[0], x[1])
    dx[1] = max(x[0], x[1])
    dx[2] = min(x[0], x[1], x[2])
    return dx

def jacobian(t, x, p, w):
    return np.zeros((3, 3))

def outputs(t, x, p, w):
    return np.empty(1)
'''


@needs_compiler
@pytest.mark.parametrize("x", [(1.0, 2.0, 0.5), (2.0, 1.0, 3.0), (math.nan, 1.0, 0.0),
                               (1.0, math.nan, 0.0), (0.0, -0.0, 0.0), (-0.0, 0.0, -0.0)])
def test_min_and_max_keep_their_python_meaning(tmp_path, x):
    # Python's min(a, b) is a unless b < a: min(nan, 1) is nan but min(1, nan) is 1, and
    # min(0.0, -0.0) is 0.0; C's fmin answers 1, 1 and either zero
    library = c_build.build_library(MIN_MAX, 3, tmp_path / "build")
    derivatives = c_build.python_callables(c_build.load_functions(library)[:3], 3, 1)[0]
    namespace = {}
    exec(compile(MIN_MAX, "min_max", "exec"), namespace)
    args = (0.0, np.array(x), np.zeros(1), np.zeros(1))
    got, expected = derivatives(*args), namespace["derivatives"](*args)
    assert np.array_equal(got, expected, equal_nan=True)
    assert np.array_equal(np.signbit(got), np.signbit(expected))


def test_an_unknown_construct_is_refused_so_numba_takes_over():
    source = "def derivatives(t, x, p, w):\n    q = np.linalg.solve(a, b)\n    return q\n"
    with pytest.raises(Untranslatable):
        translate(source, 1)
    ast.parse(source)  # the text itself is fine Python


@needs_compiler
def test_the_backend_uses_c_and_without_a_compiler_numba(tmp_path, monkeypatch):
    path = ROOT / "circuits" / "examples" / "orifice_discharge.yaml"
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(compiled_backend, "_COMPILED", {})
    with_c = hydronet.load(path).compile(backend="compiled")
    assert with_c.backend.functions.technology == "C"
    monkeypatch.setenv("HYDRONET_NO_C", "1")
    monkeypatch.setattr(compiled_backend, "_COMPILED", {})
    with_numba = hydronet.load(path).compile(backend="compiled")
    assert with_numba.backend.functions.technology == "numba"
    a, b = with_c.simulate(t_end=0.05), with_numba.simulate(t_end=0.05)
    # the same arithmetic under the same kernel: the same steps and values
    assert a.statistics.steps == b.statistics.steps
    assert np.allclose(a["chamber.p"], b["chamber.p"], rtol=1e-12, atol=0)


@needs_compiler
def test_a_compiler_that_fails_leaves_the_model_to_numba_with_a_warning(tmp_path, monkeypatch):
    path = ROOT / "circuits" / "examples" / "orifice_discharge.yaml"
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    monkeypatch.setenv("CC", "false")        # a "compiler" that always exits 1
    monkeypatch.setattr(compiled_backend, "_COMPILED", {})
    with pytest.warns(RuntimeWarning, match="could not compile"):
        compiled = hydronet.load(path).compile(backend="compiled")
    assert compiled.backend.functions.technology == "numba"
    assert compiled.simulate(t_end=0.01).success
