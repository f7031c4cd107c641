"""The compiled backend (numba functions + the compiled BDF kernel): it follows
closed forms, reproduces the scipy reference backend's trajectories within
solver tolerance (and scipy's BDF step by step with scipy's Newton test),
caches its compilation, and fails the way the reference backend does.

Skipped as a whole where numba is not installed: hydronet then runs on scipy.
"""
import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("numba", reason="the compiled backend needs numba (pip install numba); "
                                    "without it hydronet runs everything on scipy")

import hydronet  # noqa: E402
from hydronet.errors import SimulationError  # noqa: E402
from hydronet.solve import backend_names, get_backend  # noqa: E402
from hydronet.solve import compiled_backend, compiled_bdf  # noqa: E402
from hydronet.solve.scipy_backend import ScipyBackend  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
ORIFICE = ROOT / "circuits" / "examples" / "orifice_discharge.yaml"
TAU = 0.5e-3 / (1.6e9 * 1e-11)   # V / (B G) of the orifice_discharge example: 31.25 ms

SERIES_ORIFICES = """schema_version: 1
circuit: series_orifices
doc: A 1 L volume at 100 bar drains through two square-root orifices in series.
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
components:
  volume: {type: hydraulic/Volume, V: 1 L, p0: 100 bar}
  first:  {type: testparts/SquareRootOrifice, K: 2e-6}
  second: {type: testparts/SquareRootOrifice, K: 1e-6}
  tank:   {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  inlet:  [volume.port, first.a]
  middle: [first.b, second.a]
  outlet: [second.b, tank.port]
simulation: {t_end: 2 s, method: BDF, rtol: 1e-8, atol: 1e-6}
"""


@pytest.fixture(scope="module")
def orifice():
    return hydronet.load(ORIFICE).compile(backend="compiled")


@pytest.fixture(scope="module")
def series(tmp_path_factory):
    path = tmp_path_factory.mktemp("series") / "series_orifices.yaml"
    path.write_text(SERIES_ORIFICES)
    model = hydronet.load(path, library_paths=[DATA])
    return model.compile(backend="compiled"), model.compile(backend="scipy")


def test_the_backend_is_registered_and_available():
    assert "compiled" in backend_names()
    assert get_backend("compiled") is compiled_backend.CompiledBackend


@pytest.mark.parametrize("newton", ["rate_memory", "scipy"])
def test_compiled_bdf_follows_the_closed_form(orifice, newton):
    orifice.backend.newton = newton
    try:
        result = orifice.simulate(rtol=1e-8, output_interval="1 ms")
    finally:
        orifice.backend.newton = "rate_memory"
    # p(t) = 1 bar + 99 bar exp(-t / tau) exactly (density at the upstream pressure
    # cancels): rtol 1e-8 with atol 1e-6 x nominal 1e5 = 0.1 Pa leaves room for
    # 1e-6 of 99 bar, as for the reference backend
    exact = 1e5 + 99e5 * np.exp(-result.t / TAU)
    assert np.allclose(result.t, np.arange(201) * 1e-3, rtol=0, atol=1e-15)
    assert np.max(np.abs(result["chamber.p"] - exact)) < 1e-6 * 99e5
    # the outputs (evaluated in one compiled loop) are the derivative's closed form too
    assert np.allclose(result["der(chamber.p)"], -(result["chamber.p"] - 1e5) / TAU, rtol=1e-9)
    statistics = result.statistics
    assert statistics.method == "BDF" and statistics.steps > 10
    assert statistics.rhs_evaluations > statistics.steps and statistics.jacobian_evaluations >= 1


def test_scipy_newton_mode_reproduces_scipy_bdf_step_by_step(orifice):
    """The kernel is scipy's BDF; with scipy's Newton test it takes the same steps."""
    reference = hydronet.load(ORIFICE).compile(backend="scipy")
    p = reference.parameter_vector()
    x0 = reference.backend.initial_state(p)
    atol = 1e-6 * np.array(reference.generated.state_nominals)
    expected = reference.backend.integrate(p, x0, reference.backend.initial_work(p), 0.0, 0.2,
                                           "BDF", 1e-8, atol, None, None)
    orifice.backend.newton = "scipy"
    try:
        got = orifice.backend.integrate(p, x0, orifice.backend.initial_work(p), 0.0, 0.2, "BDF",
                                        1e-8, atol, None, None)
    finally:
        orifice.backend.newton = "rate_memory"
    (t_ref, x_ref, stats_ref, fail_ref), (t, x, stats, fail) = expected, got
    assert fail_ref is None and fail is None
    assert stats.steps == stats_ref.steps and len(t) == len(t_ref)
    assert stats.rhs_evaluations == stats_ref.rhs_evaluations
    assert stats.jacobian_evaluations == stats_ref.jacobian_evaluations
    # the same steps; rounding differs in the last bits (sums in another order, step
    # factors error ** (-1 / (k + 1))) and carries into the step times: measured 1.1e-9
    # relative, held to the solver's rtol of 1e-8
    assert np.allclose(t, t_ref, rtol=1e-8, atol=0)
    assert np.allclose(x, x_ref, rtol=1e-8, atol=0)


def test_nonlinear_loop_matches_the_reference_backend_and_the_hand_balance(series):
    compiled, reference = series
    fast = compiled.simulate(output_interval="20 ms")
    slow = reference.simulate(output_interval="20 ms")
    assert np.array_equal(fast.t, slow.t)
    # both integrate to rtol 1e-8 (atol 0.1 Pa) with different Newton tests: they may
    # differ by a few times the tolerance of the 100 bar state
    assert np.max(np.abs(fast["volume.p"] - slow["volume.p"])) < 20 * 1e-8 * 100e5
    # hand balance of the two orifices: K1^2 (p - p_m) = K2^2 (p_m - p_tank), so
    # p_m = (K1^2 p + K2^2 p_tank) / (K1^2 + K2^2), from Newton in the compiled code
    k1, k2 = 2e-6 ** 2, 1e-6 ** 2
    middle = (k1 * fast["volume.p"] + k2 * 1e5) / (k1 + k2)
    assert np.max(np.abs(fast["middle.p"] - middle)) < 1e-6 * 100e5
    assert fast["volume.p"][-1] < 0.5 * fast["volume.p"][0]   # it did drain


@pytest.mark.parametrize("method", ["Radau", "LSODA"])
def test_other_methods_run_scipy_on_the_compiled_functions(series, method):
    compiled, reference = series
    fast = compiled.simulate(method=method, output_interval="50 ms")
    slow = reference.simulate(method=method, output_interval="50 ms")
    # the same scipy solver on the same arithmetic: the same steps, to rounding
    assert fast.statistics.steps == slow.statistics.steps
    assert np.allclose(fast["volume.p"], slow["volume.p"], rtol=1e-9, atol=0)


def test_parameter_changes_do_not_recompile(orifice):
    before = orifice.backend.functions
    count = len(compiled_backend._COMPILED)
    result = orifice.simulate(params={"chamber.V": "1 L"}, rtol=1e-8)
    exact = 1e5 + 99e5 * np.exp(-result.t / (2 * TAU))   # tau doubles with V
    assert np.max(np.abs(result["chamber.p"] - exact)) < 1e-6 * 99e5
    assert orifice.backend.functions is before and len(compiled_backend._COMPILED) == count


_COMPILE_IN_A_NEW_PROCESS = """
import sys, hydronet
model = hydronet.load(sys.argv[1], library_paths=[sys.argv[2]])
compiled = model.compile(backend="compiled")
assert compiled.simulate(t_end=0.01).success
print(compiled.backend.functions.technology, compiled.backend.functions.from_cache)
"""


def test_the_numba_path_loads_its_machine_code_in_a_new_process(tmp_path):
    # numba names each function's module for its cache; the generated module must be
    # registered while its footer compiles, or a later process cannot load it back
    # (fix: "No module named '<dynamic>'" on the second process)
    import subprocess
    environment = {**os.environ, "HYDRONET_CACHE_DIR": str(tmp_path), "HYDRONET_NO_C": "1",
                   "PYTHONPATH": str(ROOT)}
    environment.pop("HYDRONET_NO_CACHE", None)
    runs = [subprocess.run([sys.executable, "-c", _COMPILE_IN_A_NEW_PROCESS,
                            str(DATA / "chain_rule_discharge.yaml"), str(DATA)],
                           capture_output=True, text=True, env=environment, timeout=600)
            for _ in range(2)]
    for run in runs:
        assert run.returncode == 0, run.stderr[-2000:]
    assert [run.stdout.split() for run in runs] == [["numba", "False"], ["numba", "True"]]


@pytest.mark.parametrize("technology", ["C", "numba"])
def test_a_second_compile_loads_machine_code_from_the_disk_cache(monkeypatch, tmp_path,
                                                                 technology):
    from hydronet.solve import c_build
    if technology == "C" and c_build.c_compiler() is None:
        pytest.skip("no C compiler")
    if technology == "numba":
        monkeypatch.setenv("HYDRONET_NO_C", "1")
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path))
    model = hydronet.load(DATA / "chain_rule_discharge.yaml", library_paths=[DATA])
    first = model.compile(backend="compiled")
    assert first.backend.functions.technology == technology
    key = compiled_backend.cache_key(first.generated)
    if technology == "numba":
        module_file = tmp_path / "numba" / key / f"model_{key}.py"
        # the cached text is the generated text, and the footer that wraps it for the kernel
        assert module_file.read_text().startswith(first.source + "\n\n# ---")
    else:
        assert (tmp_path / "c" / key / "model.so").is_file()
        assert "int derivatives(double t" in (tmp_path / "c" / key / "derivatives.c").read_text()
    assert not first.backend.functions.from_cache
    # forget everything this process holds, as a new process would
    monkeypatch.setattr(compiled_backend, "_COMPILED", {})
    if technology == "numba":
        monkeypatch.delitem(sys.modules, f"hydronet_compiled_{key}")
    second = model.compile(backend="compiled")
    assert second.backend.functions.from_cache
    assert second.backend.functions is not first.backend.functions
    a, b = first.simulate(), second.simulate()
    assert np.array_equal(a["chamber.p"], b["chamber.p"])


def test_a_model_without_states_runs(tmp_path):
    compiled = hydronet.load(DATA / "nonlinear_loop.yaml",
                             library_paths=[DATA]).compile(backend="compiled")
    result = compiled.simulate()
    k1, k2 = 2e-5 ** 2, 1e-5 ** 2    # the hand balance of nonlinear_loop.yaml
    assert np.allclose(result["middle.p"], (k1 * 100e5 + k2 * 1e5) / (k1 + k2), rtol=1e-9)


def test_a_math_domain_error_fails_as_on_the_reference_backend(tmp_path):
    path = tmp_path / "decay.yaml"
    path.write_text("schema_version: 1\ncircuit: decay\n"
                    "components:\n  part: {type: testparts/SquareRootDecay}\n"
                    "simulation: {t_end: 2 s}\n")
    compiled = hydronet.load(path, library_paths=[DATA]).compile(backend="compiled")
    # dx/dt = -(sqrt(x) + 1) from x = 1 reaches x = 0 at t* = 2 (1 - ln 2) = 0.6137 s,
    # after which sqrt gets a negative argument: numba returns NaN where Python raises,
    # and the backend reports Python's error at the point where it happened
    t_star = 2 * (1 - math.log(2))
    with pytest.raises(SimulationError) as caught:
        compiled.simulate(rtol=1e-10, atol=1e-12)
    error = caught.value
    assert "math domain error" in str(error)
    # the compiled BDF keeps halving its step towards x = 0 (scipy's answer to a NaN),
    # so it stops at t*, to the integration's accuracy in time (1e-7 s, as below)
    assert 0.5 < error.t_reached < t_star + 1e-7
    partial = error.partial
    assert partial.status == "failed" and partial.t[-1] == error.t_reached
    x = partial["part.x"]
    root = np.sqrt(x)
    t_exact = 2 * (1 - root) - 2 * np.log(2 / (1 + root))   # the implicit closed form
    assert np.max(np.abs(t_exact - partial.t)[x > 1e-3]) < 1e-7


def test_infinite_derivatives_at_the_start_stop_the_run_with_a_simulation_error(tmp_path):
    path = tmp_path / "empty_volume.yaml"
    path.write_text("schema_version: 1\ncircuit: empty_volume\n"
                    "components:\n"
                    "  chamber: {type: hydraulic/Volume, V: 0, p0: 100 bar}\n"
                    "  orifice: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}\n"
                    "  tank: {type: hydraulic/PressureSource, p: 1 bar}\n"
                    "nodes:\n  outlet: [chamber.port, orifice.a]\n"
                    "  drain: [orifice.b, tank.port]\n"
                    "simulation: {t_end: 0.1 s}\n")
    # V = 0: dp/dt = B m_flow / (rho V) = -inf (numpy float64 arithmetic, as in the
    # Python text, where p[k] are numpy numbers: x / 0.0 is inf, not an exception)
    compiled = hydronet.load(path).compile(backend="compiled")
    with pytest.raises(SimulationError) as caught:
        compiled.simulate()
    error = caught.value
    assert "infinite or NaN at the start" in error.what
    assert error.t_reached == 0.0 and error.partial["chamber.p"][0] == 100e5


def test_the_dense_lu_of_the_kernel_solves_like_numpy():
    rng = np.random.default_rng(7)
    for n in (1, 2, 5, 11, 30):
        a = rng.normal(size=(n, n)) + np.diag(rng.uniform(-3, 3, n))
        b = rng.normal(size=n)
        lu, pivots = a.copy(), np.empty(n, dtype=np.int64)
        assert compiled_bdf._lu_factor(lu, pivots)
        x = b.copy()
        compiled_bdf._lu_solve(lu, pivots, x)
        # a backward-stable solve: the residual is rounding-sized
        assert np.linalg.norm(a @ x - b) <= 1e-12 * np.linalg.norm(a) * np.linalg.norm(x) * n
    singular = np.zeros((3, 3))
    assert not compiled_bdf._lu_factor(singular, np.empty(3, dtype=np.int64))


def test_the_sparse_lu_on_the_jacobian_pattern_solves_like_numpy():
    rng = np.random.default_rng(3)
    n = 12
    # an arrow (a hub joined to every other state, as pump-fe-9's delivery volume)
    # plus a few random couplings, with the hub first so that the ordering matters
    entries = {(0, k) for k in range(n)} | {(k, 0) for k in range(n)}
    entries |= {(int(i), int(j)) for i, j in rng.integers(0, n, size=(6, 2))}
    order, lower_start, lower_rows, upper_start, upper_columns = \
        compiled_bdf.elimination_pattern(n, sorted(entries))
    assert order[-1] == 0 or len(lower_rows) < n * (n - 1) // 2   # the hub goes late
    jacobian = np.zeros((n, n))
    for i, j in entries:
        jacobian[i, j] = rng.normal()
    matrix = np.eye(n) - 0.3 * jacobian
    b = rng.normal(size=n)
    lu = matrix[np.ix_(order, order)].copy()
    assert compiled_bdf._sparse_factor(lu, lower_start, lower_rows, upper_start, upper_columns,
                                       np.ones(n))
    x = b[order].copy()
    compiled_bdf._sparse_solve(lu, lower_start, lower_rows, upper_start, upper_columns, x)
    solution = np.empty(n)
    solution[order] = x
    assert np.allclose(solution, np.linalg.solve(matrix, b), rtol=1e-10, atol=1e-12)
    # a zero pivot is refused (the kernel then uses the dense, pivoted LU)
    swap = np.array([[0.0, 1.0], [1.0, 0.0]])
    pattern = compiled_bdf.elimination_pattern(2, [(0, 1), (1, 0)])
    assert not compiled_bdf._sparse_factor(swap[np.ix_(pattern[0], pattern[0])].copy(),
                                           *pattern[1:], np.ones(2))


def test_the_sparse_lu_judges_its_pivots_in_the_units_of_the_error_test():
    # a spool position (m, error scale 1e-9 m) driving a pressure (Pa, scale 10 Pa):
    # I - c J has a pressure rate of 1e8 Pa per m of stroke under a unit pivot.
    # Raw, the pivot looks 1e8 times too small; in the units of the error test
    # (1e8 * 1e-9 / 10 = 0.01 against 1) it is a perfectly good one.
    matrix = np.array([[1.0, 0.0], [-1e8, 1.0]])
    order, *structure = compiled_bdf.elimination_pattern(2, [(1, 0)])
    assert list(order) == [0, 1]
    assert not compiled_bdf._sparse_factor(matrix.copy(), *structure, np.ones(2))
    lu = matrix.copy()
    assert compiled_bdf._sparse_factor(lu, *structure, np.array([1e-9, 10.0]))
    b = np.array([2e-6, 3e5])
    x = b.copy()
    compiled_bdf._sparse_solve(lu, *structure, x)
    assert np.allclose(x, np.linalg.solve(matrix, b), rtol=1e-14)   # x = (2e-6, 3e5 + 200)


def test_without_numba_the_backend_says_so_and_scipy_runs_everything(monkeypatch):
    import importlib.util

    from hydronet.errors import HydronetError
    real_find_spec = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *args: None if name == "numba" else real_find_spec(name, *args))
    assert not compiled_backend.numba_available()
    assert "compiled" not in backend_names() and "scipy" in backend_names()
    with pytest.raises(HydronetError, match="'compiled' is not installed"):
        hydronet.load(ORIFICE).compile(backend="compiled")
    result = hydronet.load(ORIFICE).compile(backend="scipy").simulate(rtol=1e-8)
    exact = 1e5 + 99e5 * np.exp(-result.t / TAU)
    assert np.max(np.abs(result["chamber.p"] - exact)) < 1e-6 * 99e5


def test_scipy_backend_is_still_the_reference_and_untouched(orifice):
    assert isinstance(orifice.backend, ScipyBackend)   # the compiled one extends it
    assert hydronet.load(ORIFICE).compile(backend="scipy").backend.name == "scipy"


def _agreement(path):
    """Largest difference of any state between the two backends, relative to its range,
    on a common grid of 201 points."""
    model = hydronet.load(path)
    reference = model.compile(backend="scipy")
    compiled = model.compile(backend="compiled")
    t_end = model.flat.simulation.t_end
    slow = reference.simulate(output_interval=t_end / 200)
    fast = compiled.simulate(output_interval=t_end / 200)
    assert np.array_equal(slow.t, fast.t)
    worst = 0.0
    for name in slow.state_names:
        scale = max(np.ptp(slow[name]), np.max(np.abs(slow[name])) * 1e-6, 1e-300)
        worst = max(worst, np.max(np.abs(fast[name] - slow[name])) / scale)
    return worst


# Circuits of the library's examples with what this backend must compile: stick-slip
# friction and end stops (conditionals), servo valves, a PID with anti-windup.
FEATURE_CIRCUITS = ["mechanical_karnopp_sine.yaml", "valve_servo_four_way.yaml",
                    "control_pid.yaml", "mechanical_end_stops.yaml"]


@pytest.mark.parametrize("name", FEATURE_CIRCUITS)
def test_library_examples_follow_the_reference_backend(name):
    path = ROOT / "circuits" / "examples" / name
    if not path.is_file():
        pytest.skip(f"{name} is not in circuits/examples any more")
    # two BDF codes (scipy's Newton test and CVODE's) on the same equations at the
    # circuit's own rtol (1e-8 .. 1e-9): measured 2e-10 .. 6e-8 of a state's range
    # (their global errors); a wrongly compiled expression would differ by order 1
    assert _agreement(path) < 1e-5


PUMP_CIRCUITS = ("pump_fe_9.yaml", "delivery_inertia_pump_locked_swash.yaml",
                 "pump_locked_swash.yaml")


@pytest.mark.slow
# circuits/seed/ is left out: its cases run for up to 1.2 s of pump time (hours on the
# reference backend); the seed report and tests/pumps check them
@pytest.mark.parametrize("path", sorted(p for p in (ROOT / "circuits").glob("*/*.yaml")
                                        if p.name not in PUMP_CIRCUITS
                                        and p.parent.name != "seed"),
                         ids=lambda p: f"{p.parent.name}/{p.name}")
def test_every_circuit_of_the_repository_follows_the_reference_backend(path):
    # measured: at most 1.1e-4 of a state's range (delivery_inertia_steady at rtol
    # 1e-8: its velocity settles through a 0.04 m/s oscillation on 14 m/s, and the two
    # codes differ by 4.7e-6 m/s), most below 1e-6.
    # The pumps are checked on their ripple figures below instead: their chamber
    # pressures jump by 140 bar within microseconds, so the pointwise difference on
    # a coarse grid measures the timing of the jumps (pump_fe_9: 8.6e-5 of range;
    # the locked-swash pumps at rtol 1e-5: up to 3.3e-2 of the delivery cavity's range)
    assert _agreement(path) < 3e-4


@pytest.mark.slow
@pytest.mark.parametrize("name", PUMP_CIRCUITS[1:])
def test_the_locked_swash_pumps_have_the_reference_backends_ripple(name):
    # two BDF codes at the circuits' rtol 1e-5, over the last revolution (0.04 s at
    # 1500 rpm); measured, delivery cavity / hose: mean p within 2.1e-6 / 6.0e-7 and
    # ptp within 1.15 % / 0.30 % (with delivery inertia), mean within 3.4e-5 / 3.4e-5
    # and ptp within 0.02 % / 0.03 % (without). Limits: the 0.01 % on the
    # mean; 2 % on the ptp, set by peaks that last microseconds
    model = hydronet.load(ROOT / "circuits" / "validation" / name)
    slow = model.compile(backend="scipy").simulate()
    fast = model.compile(backend="compiled").simulate()
    assert np.array_equal(slow.t, fast.t)
    last = slow.t >= slow.t[-1] - 0.04
    for pressure in ("pump.delivery_cavity.p", "delivery_hose.p"):
        reference, ours = slow[pressure][last], fast[pressure][last]
        assert abs(ours.mean() / reference.mean() - 1) < 1e-4, pressure
        assert abs(np.ptp(ours) / np.ptp(reference) - 1) < 0.02, pressure


@pytest.mark.slow
def test_pump_fe_9_agrees_with_the_hand_written_numpy_baseline():
    sys.path.insert(0, str(ROOT / "benchmarks" / "baselines"))
    try:
        import pump_fe_9_numpy as baseline
    finally:
        sys.path.pop(0)
    compiled = hydronet.load(ROOT / "circuits" / "validation" / "pump_fe_9.yaml").compile(
        backend="compiled")
    result = compiled.simulate()          # 20001 points, dt = 1e-5 s, as the baseline
    reference = baseline.run()
    assert np.array_equal(result.t, reference["t"])
    ours = baseline.metrics(result.t, result["delivery_volume.p"])
    theirs = baseline.metrics(reference["t"], reference["p1"])
    # BENCHMARKS.md / issue 5: mean p1 within 0.01 %, ripple (ptp) within 0.1 %
    assert abs(ours["mean_p1"] / theirs["mean_p1"] - 1) < 1e-4
    assert abs(ours["ptp_p1"] / theirs["ptp_p1"] - 1) < 1e-3
    assert ours["f_dominant"] == theirs["f_dominant"] == 225.0
