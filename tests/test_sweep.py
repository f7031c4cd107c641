"""Parameter sweeps: the same numbers as one-by-one runs, in case order, with
failures kept per case, over worker processes."""
import math

import pytest

import hydronet
from hydronet.cli import main
from hydronet.errors import LibraryError, ParameterError
from hydronet.sweep import grid, sweep

EXAMPLE = "circuits/examples/orifice_discharge.yaml"


def final_pressure(result):
    return result.final("chamber.p")


def test_grid_is_every_combination_last_axis_fastest():
    assert grid({"a": [1, 2], "b": ["x", "y", "z"]}) == [
        {"a": 1, "b": "x"}, {"a": 1, "b": "y"}, {"a": 1, "b": "z"},
        {"a": 2, "b": "x"}, {"a": 2, "b": "y"}, {"a": 2, "b": "z"}]


def test_sweep_over_two_processes_matches_serial_runs_and_the_closed_form():
    cases = grid({"orifice.G": [1e-11, 2e-11, 4e-11], "tank.p": ["1 bar", "20 bar"]})
    runs = sweep(EXAMPLE, cases, outputs=["chamber.p"], statistic=final_pressure,
                 workers=2, backend="scipy", t_end=0.05)
    compiled = hydronet.load(EXAMPLE).compile(backend="scipy")
    assert [run.index for run in runs] == list(range(len(cases)))
    for run, case in zip(runs, cases):
        serial = compiled.simulate(params=case, t_end=0.05)
        assert run.statistic == serial.final("chamber.p")
        assert run.values["chamber.p"][-1] == run.statistic
        # exact for the exponential-density liquid: p = p_tank + (p0 - p_tank) e^(-t B G / V)
        p_tank = 1e5 if case["tank.p"] == "1 bar" else 20e5
        exact = p_tank + (1e7 - p_tank) * math.exp(-0.05 * 1.6e9 * case["orifice.G"] / 0.5e-3)
        assert abs(run.statistic - exact) / exact < 1e-4


def test_a_failing_case_keeps_its_error_and_the_others_run():
    runs = sweep(EXAMPLE, [{"orifice.G": 1e-11}, {"orifice.G": -1.0}, {"chamber.V": "1 L"}],
                 statistic=final_pressure, workers=1, backend="scipy", t_end=0.01)
    assert runs[0].success and runs[2].success
    assert isinstance(runs[1].error, ParameterError) and "orifice.G" in str(runs[1].error)


def test_a_broken_circuit_is_reported_before_any_worker_starts(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((__import__("pathlib").Path(EXAMPLE)).read_text().replace(
        "hydraulic/Volume", "hydraulic/Volumee"))
    with pytest.raises(LibraryError, match="Did you mean 'hydraulic/Volume'"):
        sweep(bad, [{}, {}], workers=2, backend="scipy")


def test_cli_sweep_prints_one_row_per_case(capsys):
    status = main(["sweep", EXAMPLE, "--vary", "tank.p=1 bar,5 bar", "--output", "chamber.p",
                   "--t-end", "1 s", "--workers", "1", "--backend", "scipy"])
    assert status == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 3 and lines[0].startswith("tank.p")
    assert abs(float(lines[2].split()[2]) - 5e5) / 5e5 < 1e-3   # drained to 5 bar (32 tau)
