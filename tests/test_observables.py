"""simulate(observables=...): a result that keeps only some computed variables.

Every computed variable is still computed (so a run whose observables cannot
be computed fails as before); the result keeps the named columns, and says
so when asked for one it left out."""
from pathlib import Path

import numpy as np
import pytest

import hydronet
from hydronet.errors import AlgebraicLoopError, ParameterError
from hydronet.results import UnknownVariableError
from hydronet.sweep import sweep

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "circuits" / "examples" / "orifice_discharge.yaml"
DATA = ROOT / "tests" / "data"


def _backends():
    from hydronet.solve.compiled_backend import numba_available
    return ["scipy", "compiled"] if numba_available() else ["scipy"]


@pytest.mark.parametrize("backend", _backends())
def test_kept_columns_are_the_bits_of_a_full_result(backend):
    compiled = hydronet.load(EXAMPLE).compile(backend=backend)
    full = compiled.simulate(t_end=0.02)
    # an alias (orifice.a.m_flow = -chamber.port.m_flow ...) and a node name ask for
    # the columns they stand for; a state needs none
    few = compiled.simulate(t_end=0.02, observables=["orifice.a.m_flow", "drain.p",
                                                     "chamber.p"])
    assert few.outputs.shape == (len(full.t), 2)
    for name in ("orifice.m_flow", "orifice.a.m_flow", "drain.p", "chamber.p"):
        assert np.array_equal(few[name], full[name]), name
    assert "orifice.dp" in full and "orifice.dp" not in few
    assert "orifice.dp" not in few.names and "orifice.m_flow" in few.names
    with pytest.raises(UnknownVariableError, match="'orifice.dp' was computed but not kept"):
        few["orifice.dp"]


def test_an_observable_that_cannot_be_computed_fails_the_run_even_when_not_kept():
    # part.y has no real value; it is not needed by the derivatives, only by the
    # observables, which are computed whichever are kept
    model = hydronet.load(DATA / "bad" / "no_real_root.yaml", library_paths=[DATA])
    with pytest.raises(AlgebraicLoopError, match="did not converge"):
        model.compile(backend="scipy").simulate(t_end=0.1, observables=[])


def test_an_unknown_observable_is_named_with_a_suggestion():
    compiled = hydronet.load(EXAMPLE).compile(backend="scipy")
    with pytest.raises(ParameterError, match="observables names 'orifice.m_flw'.*orifice.m_flow"):
        compiled.simulate(t_end=0.01, observables=["orifice.m_flw"])


def test_a_sweep_keeps_only_what_it_returns():
    runs = sweep(EXAMPLE, [{"orifice.G": 1e-11}, {"orifice.G": 2e-11}], outputs=["orifice.m_flow"],
                 t_end=0.01, backend="scipy", workers=1)
    compiled = hydronet.load(EXAMPLE).compile(backend="scipy")
    for run in runs:
        expected = compiled.simulate(t_end=0.01, params=run.parameters)["orifice.m_flow"]
        assert np.array_equal(run.values["orifice.m_flow"], expected)
