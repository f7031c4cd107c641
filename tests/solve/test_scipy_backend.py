"""The reference backend: scipy's BDF, Radau and LSODA on the generated module,
its statistics, and what a failed run hands back."""
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import hydronet
from hydronet.errors import AlgebraicLoopError, HydronetError, SimulationError
from hydronet.results import UnknownVariableError
from hydronet.solve import backend_names, get_backend

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
ORIFICE = ROOT / "circuits" / "examples" / "orifice_discharge.yaml"
TAU = 0.5e-3 / (1.6e9 * 1e-11)   # V / (B G) of the orifice_discharge example: 31.25 ms


@pytest.fixture(scope="module")
def orifice():
    return hydronet.load(ORIFICE).compile()


def circuit_with(tmp_path, part, name="run"):
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"schema_version: 1\ncircuit: {name}\n"
                    f"components:\n  part: {{type: testparts/{part}}}\n"
                    "simulation: {t_end: 2 s}\n")
    return hydronet.load(path, library_paths=[DATA]).compile()


@pytest.mark.parametrize("method", ["BDF", "Radau", "LSODA"])
def test_every_method_follows_the_closed_form_and_reports_statistics(orifice, method):
    result = orifice.simulate(method=method, rtol=1e-8)
    exact = 1e5 + 99e5 * np.exp(-result.t / TAU)
    # rtol 1e-8 with atol 1e-6 x nominal 1e5 = 0.1 Pa: 1e-6 of 99 bar leaves room
    assert np.max(np.abs(result["chamber.p"] - exact)) < 1e-6 * 99e5
    statistics = result.statistics
    assert statistics.method == method
    assert statistics.steps > 10 and statistics.rhs_evaluations > statistics.steps
    # LSODA may stay on its non-stiff Adams method and never need the Jacobian
    assert statistics.jacobian_evaluations >= (0 if method == "LSODA" else 1)
    assert result.success and result.status == "success"
    assert method in result.summary()


def test_output_interval_gives_a_regular_grid(orifice):
    result = orifice.simulate(output_interval="5 ms")
    assert np.allclose(result.t, np.arange(41) * 5e-3, rtol=0, atol=1e-15)
    exact = 1e5 + 99e5 * np.exp(-result.t / TAU)
    assert np.max(np.abs(result["chamber.p"] - exact)) < 1e-6 * 99e5   # dense output


def test_output_grid_ends_at_t_end_when_rounding_overshoots(orifice):
    # 0.6 / 1e-5 = 60000 intervals; 1e-5 * 60000 is 0.6000000000000001 in floats,
    # a point the solver never reaches: it must be t_end itself, not dropped
    result = orifice.simulate(t_end=0.6, output_interval=1e-5)
    assert len(result.t) == 60001 and result.t[-1] == 0.6


def test_result_names_frames_and_csv(orifice, tmp_path):
    result = orifice.simulate(t_end=0.05)
    assert "chamber.p" in result and "outlet.p" in result and "der(chamber.p)" in result
    assert np.allclose(result["der(chamber.p)"], -(result["chamber.p"] - 1e5) / TAU, rtol=1e-9)
    with pytest.raises(UnknownVariableError, match="Did you mean 'chamber.p'"):
        result["chamber.pp"]
    path = result.to_csv(tmp_path / "out.csv")
    header = path.read_text().splitlines()[0].split(",")
    assert header[0] == "time" and "chamber.p" in header


def test_registry_knows_scipy_and_refuses_unknown_backends():
    assert "scipy" in backend_names()
    with pytest.raises(HydronetError, match="unknown backend 'scipyy'.*Did you mean 'scipy'"):
        get_backend("scipyy")


# ------------------------------------------------------------------- failures
def test_failing_model_raises_with_time_reached_worst_states_and_partial(tmp_path):
    compiled = circuit_with(tmp_path, "SquareRootDecay")
    # dx/dt = -(sqrt(x) + 1) from x = 1 reaches x = 0 at t* = 2 (1 - ln 2) = 0.6137 s
    t_star = 2 * (1 - math.log(2))
    with pytest.raises(SimulationError) as caught:
        compiled.simulate(rtol=1e-10, atol=1e-12)
    error = caught.value
    assert "math domain error" in str(error)
    assert 0.5 < error.t_reached <= t_star
    assert error.worst_states[0][0] == "part.x"
    partial = error.partial
    assert partial.status == "failed" and partial.t[-1] == error.t_reached
    assert partial["part.x"][0] == 1.0 and partial["part.x"][-1] >= 0
    # what was computed is right: the closed form is implicit, t(x) = 2 (1 - sqrt(x)) -
    # 2 ln(2 / (1 + sqrt(x))); at rtol 1e-10 the times agree to 1e-7 s except where
    # x -> 0 makes t(x) infinitely steep, so compare while x > 1e-3
    x = partial["part.x"]
    root = np.sqrt(x)
    t_exact = 2 * (1 - root) - 2 * np.log(2 / (1 + root))
    assert np.max(np.abs(t_exact - partial.t)[x > 1e-3]) < 1e-7
    assert f"t = {error.t_reached:.6g} s; part.x = " in str(error)
    again = pickle.loads(pickle.dumps(error))
    assert str(again) == str(error) and again.t_reached == error.t_reached


def test_nonlinear_loop_without_a_solution_is_an_algebraic_loop_error(tmp_path):
    compiled = circuit_with(tmp_path, "NoRealRoot")
    with pytest.raises(AlgebraicLoopError) as caught:
        compiled.simulate()
    error = caught.value
    assert isinstance(error, SimulationError) and isinstance(error, ArithmeticError)
    # y is only an observable, so the integration itself runs; its first evaluation fails
    assert error.partial is not None and np.isnan(error.partial["part.y"]).all()
    assert error.instance == "part"
    assert error.location.file.endswith("NoRealRoot.yaml") and error.location.line == 13
    assert "'y * y + c == 0'" in str(error) and "did not converge" in str(error)
