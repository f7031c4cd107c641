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


def test_an_explained_row_outside_its_band_is_shown_and_does_not_fail_the_report(tmp_path):
    text = open(REPORT).read().replace(
        "expected: 6, tolerance: 1%}",
        "expected: 6, tolerance: 1%, explain: 'the mean of this sine is 5 bar by design'}")
    (tmp_path / "lagged_sine.yaml").write_text(open("tests/data/report/lagged_sine.yaml").read())
    (tmp_path / "r.yaml").write_text(text)
    report = run_report(tmp_path / "r.yaml", workers=1, backend="scipy")
    row = rows_by_quantity(report)["deliberately wrong"]
    assert row.verdict is False and abs(row.measured - 5.0) < 1e-4   # still measured, outside
    assert report.passed
    table = report.table()
    assert "outside, explained [1]" in table
    assert "[1] lag, deliberately wrong: the mean of this sine is 5 bar by design" in table


# ------------------------------------------------------------------ step figures
# A load-opening-like profile (control/TimeTable: 1 -> 3 at 0.05 s over a 10 us ramp,
# back to 1 at 0.15 s) through two first-order lags of 4 ms and 2 ms. The response
# to a ramp of duration r from the start of the ramp, for t >= r, is
#   y = y0 + h [1 - (T / r)(exp(r / T) - 1) exp(-t / T)],
# so the fraction f of the change is reached at t_f = T ln((T / r)(exp(r / T) - 1) / (1 - f)),
# and the 10-90 % time is T ln 9 exactly (the ramp's delay cancels).
STEP_CIRCUIT = """
schema_version: 1
circuit: lagged_steps
doc: a step up and back down through two first-order lags
components:
  opening:
    type: control/TimeTable
    profile: [[0 s, 1], [0.05 s, 1], [0.05001 s, 3], [0.15 s, 3], [0.15001 s, 1]]
  slow: {type: control/FirstOrder, time_constant: 4 ms, initial_output: 1}
  fast: {type: control/FirstOrder, time_constant: 2 ms, initial_output: 1}
  slow_sink: {type: control/SignalSink}
  fast_sink: {type: control/SignalSink}
nodes:
  command: [opening.output, slow.input, fast.input]
  slow_response: [slow.output, slow_sink.input]
  fast_response: [fast.output, fast_sink.input]
simulation: {t_end: 0.25 s, rtol: 1e-10, atol: 1e-10, max_step: 20 us, output_interval: 5 us}
"""
RAMP = 1e-5  # s, the TimeTable's ramp


def crossing_after_ramp(time_constant, fraction):
    return time_constant * math.log(time_constant / RAMP * math.expm1(RAMP / time_constant)
                                    / (1 - fraction))


def step_report(tmp_path, checks, quick=""):
    (tmp_path / "lagged_steps.yaml").write_text(STEP_CIRCUIT)
    (tmp_path / "steps.yaml").write_text(
        "schema_version: 1\nreport: step figures\n"
        # averaging window: one 'revolution' of 10 ms (6000 rpm): the lags have 1.7e-10
        # of their change left in the window [0.14, 0.15] s
        "window: {revolutions: 1, shaft_speed: 6000 rpm, pistons: 1}\n"
        f"cases:\n  steps:\n    circuit: lagged_steps.yaml\n{quick}    checks:\n"
        + "".join(f"      - {check}\n" for check in checks))
    return tmp_path / "steps.yaml"


def test_step_figures_match_the_closed_form_of_a_lag(tmp_path):
    ln9 = math.log(9)
    path = step_report(tmp_path, [
        '{quantity: start, value: "value_before(slow.output, 0.05 s)", expected: 1, tolerance: 1e-9}',
        '{quantity: end, value: "value_after(slow.output, 50 ms, 0.1 s)", expected: 3, tolerance: 1e-6}',
        '{quantity: t10, value: "time_10(slow.output, 0.05 s, 0.1 s)", unit: ms}',
        '{quantity: t90, value: "time_90(slow.output, 0.05 s, 0.1 s)", unit: ms}',
        f'{{quantity: rise, value: "rise_time(slow.output, 0.05 s, 0.1 s)", unit: ms, expected: {4 * ln9}, tolerance: 0.01%}}',
        '{quantity: fall, value: "rise_time(slow.output, 0.15 s, 0.1 s)", unit: ms}',
        '{quantity: ratio, value: "rise_time(slow.output, 0.05 s, 0.1 s) / rise_time(fast.output, 0.05 s, 0.1 s)", expected: 2, tolerance: 0.01%}',
        '{quantity: peak, value: "excursion_max(slow.output, 0.05 s, 0.1 s)", expected: 5, tolerance: order of magnitude}',
        '{quantity: peak far off, value: "excursion_max(slow.output, 0.05 s, 0.1 s)", expected: 10, tolerance: order of magnitude}',
        '{quantity: trough, value: "excursion_min(slow.output, 0.15 s, 0.1 s)"}',
    ])
    report = run_report(path, workers=1, backend="scipy")
    rows = rows_by_quantity(report)
    # the solver (rtol 1e-10) and the 5 us chord of an exponential with T = 2..4 ms,
    # (5e-6/2e-3)^2 / 8 = 8e-7 of T, bound every time below 1e-8 s = 1e-5 ms
    assert rows["start"].measured == pytest.approx(1.0, abs=1e-9)
    assert rows["end"].measured == pytest.approx(3.0, abs=1e-8)
    assert rows["t10"].measured == pytest.approx(1e3 * crossing_after_ramp(4e-3, 0.1), abs=1e-5)
    assert rows["t90"].measured == pytest.approx(1e3 * crossing_after_ramp(4e-3, 0.9), abs=1e-5)
    assert rows["rise"].measured == pytest.approx(4 * ln9, abs=2e-5)
    assert rows["fall"].measured == pytest.approx(4 * ln9, abs=2e-5)
    assert rows["ratio"].measured == pytest.approx(2.0, rel=1e-5)
    assert rows["peak"].measured == pytest.approx(3.0, abs=1e-8)
    assert rows["trough"].measured == pytest.approx(1.0, abs=1e-8)
    # 3 against 5 is inside half a decade, against 10 it is not (log10(10/3) = 0.52)
    assert rows["peak"].verdict is True and rows["peak far off"].verdict is False
    assert [rows[q].verdict for q in ("start", "end", "rise", "ratio")] == [True] * 4
    assert "×/÷3.16" in report.table()


def test_quick_run_leaves_out_the_checks_after_its_end(tmp_path):
    path = step_report(tmp_path, [
        '{quantity: start, value: "value_before(slow.output, 0.05 s)"}',
        '{quantity: rise, value: "rise_time(slow.output, 0.05 s, 0.1 s)", unit: ms}',
        '{quantity: ratio, value: "value_before(slow.output, 0.05 s) / value_after(fast.output, 0.15 s, 0.1 s)"}',
    ], quick="    quick: {t_end: 0.1 s}\n")
    report = run_report(path, quick=True, workers=1, backend="scipy")
    assert [row.check.quantity for row in report.rows] == ["start"]
    assert report.rows[0].measured == pytest.approx(1.0, abs=1e-9)
    assert len(report.notes) == 1
    assert report.notes[0].startswith("steps: 2 check(s) not measured")
    assert "'rise'" in report.notes[0] and "'ratio'" in report.notes[0]
    assert "up to t = 0.25 s" in report.notes[0]   # the ratio's denominator reads to 0.25 s


def test_a_step_figure_outside_the_full_run_is_an_error_row(tmp_path):
    path = step_report(tmp_path, [
        '{quantity: late, value: "rise_time(slow.output, 0.2 s, 0.1 s)", unit: ms}'])
    row = run_report(path, workers=1, backend="scipy").rows[0]
    assert row.measured is None and "outside the data" in row.note


@pytest.mark.parametrize("value, message", [
    ("rise_tme(slow.output, 0.05 s, 0.1 s)", "Did you mean 'rise_time'"),
    ("rise_time(slow.output, 0.05 s)", "takes a variable and 2 time"),
    ("value_before(slow.output, 0.05 s, 0.1 s)", "takes a variable and 1 time"),
    ("rise_time(slow.output, 0.05 s, 0 s)", "settle window of rise_time must be positive"),
    ("rise_time(slow.output, 0.05 bar, 0.1 s)", "has dimension"),
    ("mean(a) / mean(b) / mean(c)", "more than two figures"),
    ("mean(slow.output, 0.1 s)", "take a variable only"),
    ("rise_time(slow output, 0.05 s, 0.1 s)", "is not a variable name"),
    ("drift(slow.output, 1)", "optionally a number of revolutions, at least 2"),
    ("drift(slow.output, 4 s)", "optionally a number of revolutions, at least 2"),
])
def test_bad_step_figure_syntax_is_a_schema_error_at_the_check(tmp_path, value, message):
    path = step_report(tmp_path, ["{quantity: first, value: \"mean(slow.output)\"}",
                                  f"{{quantity: bad, value: \"{value}\"}}"])
    with pytest.raises(SchemaError, match=message) as error:
        load_report(path)
    assert error.value.location.line == 9   # the line of the bad check in steps.yaml


def test_limits_as_tolerance(tmp_path):
    path = step_report(tmp_path, [
        '{quantity: inside, value: "value_before(slow.output, 0.05 s)", tolerance: [0.5, 1.5]}',
        '{quantity: open above, value: "value_before(slow.output, 0.05 s)", tolerance: [1.2, null]}',
        '{quantity: open below, value: "value_before(slow.output, 0.05 s)", tolerance: [null, 1.5]}',
    ])
    rows = rows_by_quantity(run_report(path, workers=1, backend="scipy"))
    # the start value is 1 (the lag at rest)
    assert [rows[q].verdict for q in ("inside", "open above", "open below")] == \
        [True, False, True]
    assert rows["open above"].check.tolerance_text == "≥ 1.2"
    assert rows["inside"].check.tolerance_text == "0.5 to 1.5"
    bad = step_report(tmp_path, ['{quantity: x, value: "mean(slow.output)", tolerance: [2, 1]}'])
    with pytest.raises(SchemaError, match=r"is not \[low, high\]"):
        load_report(bad)
