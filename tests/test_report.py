"""Acceptance reports: figures measured over whole shaft revolutions and judged
against their tolerance. The test circuit is a 225 Hz sine (order 9 at
1500 rpm) through a first-order lag, whose amplitude ratio is known in closed
form: |H| = 1 / sqrt(1 + (2 pi f T)^2)."""
import math

import pytest

from hydronet.cli import main
from hydronet.errors import SchemaError
from hydronet.report import load_report, run_report

REPORT = "tests/data/report/report.yaml"
GAIN = 1 / math.sqrt(1 + (2 * math.pi * 225 * 1e-3) ** 2)


def rows_by_quantity(report):
    return {row.check.quantity: row for row in report.rows}


def test_figures_match_the_closed_form_and_are_judged():
    report = run_report(REPORT, workers=1, backend="scipy")
    rows = rows_by_quantity(report)
    amplitude = rows["lagged amplitude at f_r"]
    assert abs(amplitude.measured - 2 * GAIN) / (2 * GAIN) < 1e-3   # bar
    assert abs(rows["mean"].measured - 5.0) < 1e-4
    assert abs(rows["peak-to-peak"].measured - 4 * GAIN) / (4 * GAIN) < 1e-3
    assert [rows[q].verdict for q in ("lagged amplitude at f_r", "mean", "peak-to-peak")] == \
        [True, True, True]
    assert rows["deliberately wrong"].verdict is False and not report.passed
    assert "FAIL" in report.table() and "±0.5%" in report.table()


def test_quick_runs_are_measured_not_judged():
    report = run_report(REPORT, quick=True, workers=1, backend="scipy")
    assert all(row.verdict is None and row.measured is not None for row in report.rows)
    assert "not judged" in report.table()


def test_unknown_variable_and_bad_figure_are_reported(tmp_path):
    text = open(REPORT).read()
    (tmp_path / "lagged_sine.yaml").write_text(open("tests/data/report/lagged_sine.yaml").read())
    (tmp_path / "r.yaml").write_text(text.replace("mean(lagged)", "mean(lagd)", 1))
    report = run_report(tmp_path / "r.yaml", workers=1, backend="scipy")
    row = rows_by_quantity(report)["mean"]
    assert row.measured is None and "Did you mean 'lagged'" in row.note
    (tmp_path / "bad.yaml").write_text(text.replace("order(lag.output, 9)", "median(lag.output)"))
    with pytest.raises(SchemaError, match="not a figure"):
        load_report(tmp_path / "bad.yaml")


def test_cli_report_exits_1_on_a_failed_check(capsys):
    assert main(["report", REPORT, "--workers", "1", "--backend", "scipy"]) == 1
    assert "deliberately wrong" in capsys.readouterr().out
    assert main(["report", REPORT, "--quick", "--workers", "1", "--backend", "scipy"]) == 0
