"""The command line: the README's commands, and user errors without tracebacks."""
import subprocess
import sys

import pytest

from hydronet.cli import main

EXAMPLE = "circuits/examples/orifice_discharge.yaml"


def run(*args):
    return subprocess.run([sys.executable, "-m", "hydronet", *args], capture_output=True,
                          text=True, timeout=300)


def test_run_prints_a_summary_and_writes_csv(tmp_path):
    out = tmp_path / "out.csv"
    completed = run("run", EXAMPLE, "-o", str(out))
    assert completed.returncode == 0, completed.stderr
    assert "chamber.p" in completed.stdout and "success" in completed.stdout
    header = out.read_text().splitlines()[0].split(",")
    assert header[:2] == ["time", "chamber.p"]


def test_run_keeps_only_the_observables_asked_for(tmp_path):
    out = tmp_path / "out.csv"
    assert main(["run", EXAMPLE, "--t-end", "10 ms", "--observables", "orifice.m_flow, drain.p",
                 "-o", str(out)]) == 0
    # drain.p is a node name for orifice.b.p; states are always kept
    assert out.read_text().splitlines()[0].split(",") == ["time", "chamber.p", "orifice.m_flow",
                                                          "orifice.b.p"]


def test_set_overrides_a_parameter_with_units(capsys):
    assert main(["run", EXAMPLE, "--set", "tank.p=50 bar", "--t-end", "1 s"]) == 0
    text = capsys.readouterr().out
    end = float(text.split("end ")[1].split()[0])
    assert abs(end - 50e5) / 50e5 < 1e-3  # drained to the new tank pressure (1 s = 32 tau)


def test_check_reports_the_structure(capsys):
    assert main(["check", EXAMPLE]) == 0
    text = capsys.readouterr().out
    assert "1 states" in text and "aliases removed" in text and "chamber.V = 0.0005" in text


@pytest.mark.parametrize("stage, marker", [("flat", "equations:"), ("reduced", "evaluation order"),
                                           ("source", "def derivatives(t, x, p, w):")])
def test_codegen_prints_each_stage(capsys, stage, marker):
    assert main(["codegen", EXAMPLE, "--stage", stage]) == 0
    assert marker in capsys.readouterr().out


def test_components_lists_the_library(capsys):
    assert main(["components"]) == 0
    text = capsys.readouterr().out
    assert "hydraulic/Volume" in text and "V [m^3]" in text


@pytest.mark.parametrize("args, expected", [
    (["run", "no/such/file.yaml"], "does not exist"),
    (["run", EXAMPLE, "--set", "chamber.Vx=1"], "Did you mean 'chamber.V'"),
    (["run", EXAMPLE, "--set", "chamber.V=3 bar"], "has dimension"),
    (["run", EXAMPLE, "--set", "novalue"], "NAME=VALUE"),
    (["run", EXAMPLE, "--observables", "orifice.m_flw"], "Did you mean 'orifice.m_flow'"),
])
def test_user_errors_exit_2_without_traceback(args, expected):
    completed = run(*args)
    assert completed.returncode == 2
    assert expected in completed.stderr
    assert "Traceback" not in completed.stderr
