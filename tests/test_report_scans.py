"""Report cases with `scan:` and `reference:` (hydronet.report, PUMP_MODEL.md 13.4 study).

The test circuit is a 225 Hz sine (shaft order 9 at 1500 rpm) of run-time
amplitude A through a first-order lag of run-time time constant T. Its
amplitude at order 9 after the transient is known in closed form:
    A_9 = A |H(T)|,   |H(T)| = 1 / sqrt(1 + (w T)^2),   w = 2 pi 225 Hz,
so every figure over the scan (largest, smallest, at_largest, against the
reference run, against another case at the same point) has an exact value.
The runs are 0.1 s long; the window is the last 2 revolutions (0.08-0.1 s),
by when the lag's transient exp(-t / T) is below exp(-40) of its start.
"""
import csv
import math

import pytest

from hydronet.errors import SchemaError
from hydronet.report import load_report, run_report

OMEGA = 2 * math.pi * 225.0
CIRCUIT = """\
schema_version: 1
circuit: scanned_lag
doc: a 225 Hz sine of run-time amplitude through a first-order lag of run-time time constant
parameters:
  time_constant: {unit: s, default: 1 ms, min: 0, doc: T of the lag}
  amplitude: {unit: 1, default: 2, doc: A of the sine}
components:
  source: {type: control/Sine, amplitude: amplitude, frequency: 225 Hz, offset: 5}
  lag: {type: control/FirstOrder, time_constant: time_constant, initial_output: 5}
  sink: {type: control/SignalSink}
nodes:
  command: [source.output, lag.input]
  lagged: [lag.output, sink.input]
simulation: {t_end: 0.1 s, rtol: 1e-9, atol: 1e-9, max_step: 20 us}
"""
HEADER = ("schema_version: 1\nreport: scans\n"
          "window: {revolutions: 2, shaft_speed: 1500 rpm, pistons: 9}\ncases:\n")
# scan (T, A) = {0.5, 1, 1.5, 2} ms x {1, 2}; reference T = 0.25 ms, A = 2
SCANNED = """\
  lag:
    circuit: lag.yaml
    scan: {time_constant: "0.5..2 ms step 0.5", amplitude: [1, 2]}
    reference: {time_constant: 0.25 ms, amplitude: 2}
    checks:
"""
# scan T only (A = its default 2): case(fixed, F) from case 'lag' matches on T
FIXED = """\
  fixed:
    circuit: lag.yaml
    scan: {time_constant: [0.5 ms, 1 ms, 1.5 ms, 2 ms]}
    checks:
      - {quantity: fixed largest, value: "largest(order(lag.output, 9))"}
"""


def gain(time_constant):
    return 1 / math.sqrt(1 + (OMEGA * time_constant) ** 2)


def write(tmp_path, checks, cases=SCANNED, extra=""):
    (tmp_path / "lag.yaml").write_text(CIRCUIT)
    text = HEADER + cases + "".join(f"      - {check}\n" for check in checks) + extra
    (tmp_path / "scans.yaml").write_text(text)
    return tmp_path / "scans.yaml"


def rows_by_quantity(report):
    return {row.check.quantity: row for row in report.rows}


def test_figures_over_a_scan_match_the_closed_form(tmp_path):
    path = write(tmp_path, [
        '{quantity: best, value: "largest(reduction(order(lag.output, 9)))", unit: "%", expected: 70, tolerance: [60, null]}',
        '{quantity: worst, value: "smallest(reduction(order(lag.output, 9)))", unit: "%"}',
        '{quantity: T at best, value: "at_largest(reduction(order(lag.output, 9)), parameter(time_constant))", unit: ms}',
        '{quantity: A at best, value: "at_largest(reduction(order(lag.output, 9)), parameter(amplitude))"}',
        '{quantity: T where smallest, value: "at_smallest(order(lag.output, 9), parameter(time_constant))", unit: ms}',
        '{quantity: one point, value: "order(lag.output, 9)", at: {time_constant: 1 ms, amplitude: 2}}',
        '{quantity: best at A 2, value: "largest(reduction(order(lag.output, 9)))", at: {amplitude: 2}, unit: "%"}',
        '{quantity: two T, value: "largest(order(lag.output, 9))", at: {time_constant: [1 ms, 1.5 ms]}}',
        '{quantity: reference, value: "reference(order(lag.output, 9))"}',
        '{quantity: ratio to reference, value: "smallest(order(lag.output, 9) / reference(order(lag.output, 9)))"}',
        '{quantity: mean change, value: "largest(change(mean(lag.output)))", expected: 0, tolerance: 1e-5}',
        '{quantity: against fixed, value: "smallest(order(lag.output, 9) / case(fixed, order(lag.output, 9)))"}',
        '{quantity: against fixed at most, value: "largest(order(lag.output, 9) / case(fixed, order(lag.output, 9)))"}',
        '{quantity: constant with a unit, value: "reference(mean(lag.output)) / 2.5 kg/m^3", unit: m^3/kg}',
        '{quantity: quotient of two scan figures, value: "largest(order(lag.output, 9)) / smallest(order(lag.output, 9))"}',
        '{quantity: lesser, value: "largest(lesser(parameter(amplitude), parameter(time_constant) / 1 ms))"}',
        '{quantity: greater, value: "smallest(greater(parameter(amplitude), parameter(time_constant) / 1 ms))"}',
        '{quantity: same everywhere, value: "largest(dominant_order(lag.output))"}',
    ], extra=FIXED)
    report = run_report(path, workers=1, backend="scipy", output=tmp_path / "out")
    rows = rows_by_quantity(report)
    reference = 2 * gain(0.25e-3)
    # the resampling interpolates linearly between the solver's steps (max 20 us): a
    # sine loses (w h)^2 / 12 = 6.7e-5 of its amplitude that way; the solver (rtol
    # 1e-9) adds far less. So amplitudes are within 2e-4 of the closed form (relative)
    tolerance = 2e-4
    best = 1 - 1 * gain(2e-3) / reference                # T = 2 ms, A = 1: 77.3 %
    worst = 1 - 2 * gain(0.5e-3) / reference             # T = 0.5 ms, A = 2: 13.8 %
    assert rows["best"].measured == pytest.approx(100 * best, rel=tolerance)
    assert rows["best"].verdict is True
    assert rows["best"].note == "at time_constant = 2 ms, amplitude = 1"
    assert rows["worst"].measured == pytest.approx(100 * worst, rel=tolerance)
    assert rows["worst"].verdict is None   # no tolerance: reported, not judged
    assert rows["T at best"].measured == pytest.approx(2.0, rel=1e-12)
    assert rows["A at best"].measured == pytest.approx(1.0, rel=1e-12)
    assert rows["T where smallest"].measured == pytest.approx(2.0, rel=1e-12)
    assert rows["one point"].measured == pytest.approx(2 * gain(1e-3), rel=tolerance)
    assert rows["one point"].note == ""
    best_at_two = 1 - 2 * gain(2e-3) / reference
    assert rows["best at A 2"].measured == pytest.approx(100 * best_at_two, rel=tolerance)
    assert rows["best at A 2"].note == "at time_constant = 2 ms"   # A is fixed by at:
    assert rows["two T"].measured == pytest.approx(2 * gain(1e-3), rel=tolerance)
    assert rows["reference"].measured == pytest.approx(reference, rel=tolerance)
    assert rows["ratio to reference"].measured == pytest.approx(1 - best, rel=tolerance)
    # every run's mean is the offset 5; the interpolation and the solver leave < 1e-5
    assert abs(rows["mean change"].measured) < 1e-5 and rows["mean change"].verdict is True
    # the fixed case runs A = 2: the ratio at the same T is A / 2 (the lag cancels)
    assert rows["against fixed"].measured == pytest.approx(0.5, rel=tolerance)
    assert rows["against fixed at most"].measured == pytest.approx(1.0, rel=tolerance)
    assert rows["constant with a unit"].measured == pytest.approx(5.0 / 2.5, rel=1e-6)
    assert rows["quotient of two scan figures"].measured == pytest.approx(
        2 * gain(0.5e-3) / gain(2e-3), rel=tolerance)
    assert rows["fixed largest"].measured == pytest.approx(2 * gain(0.5e-3), rel=tolerance)
    # min(A, T / 1 ms) over (T, A) in {0.5, 1, 1.5, 2} x {1, 2}: largest 2 at (2 ms, 2);
    # max(A, T / 1 ms): smallest 1, first at (0.5 ms, 1)
    assert rows["lesser"].measured == pytest.approx(2.0, rel=1e-12)
    assert rows["lesser"].note == "at time_constant = 2 ms, amplitude = 2"
    assert rows["greater"].measured == pytest.approx(1.0, rel=1e-12)
    assert rows["greater"].note == "at time_constant = 0.5 ms, amplitude = 1"
    assert rows["same everywhere"].measured == 9
    assert rows["same everywhere"].note == "the same at all 8 points"
    # the scan table: the reference first, then the 8 points in grid order (A fastest)
    with open(tmp_path / "out" / "lag_scan.csv") as handle:
        lines = list(csv.reader(handle))
    assert lines[0][:3] == ["run", "time_constant", "amplitude"]
    assert [line[:3] for line in lines[1:4]] == [
        ["reference", "0.25 ms", "2"], ["scan", "0.5 ms", "1"], ["scan", "0.5 ms", "2"]]
    assert len(lines) == 1 + 1 + 8


def test_run_figures_of_the_active_control_study(tmp_path):
    path = write(tmp_path, [
        '{quantity: order, value: "dominant_order(lag.output)", at: {time_constant: 1 ms, amplitude: 2}, expected: 9, tolerance: 0}',
        '{quantity: up, value: "upstroke_slope(lag.output)", at: {time_constant: 1 ms, amplitude: 2}}',
        '{quantity: down, value: "destroke_slope(lag.output)", at: {time_constant: 1 ms, amplitude: 2}}',
        '{quantity: ratio, value: "slope_ratio(lag.output)", at: {time_constant: 1 ms, amplitude: 2}}',
        '{quantity: drift, value: "largest(drift(lag.output))", unit: "%", tolerance: [null, 2]}',
    ])
    rows = rows_by_quantity(run_report(path, workers=1, backend="scipy"))
    assert rows["order"].measured == 9 and rows["order"].verdict is True
    # a sine of amplitude A |H| rises and falls at most w A |H|; the finite difference on
    # the solver's steps (<= 20 us, w h = 0.028) is within (w h)^2 / 6 = 1.3e-4 of it
    slope = OMEGA * 2 * gain(1e-3)
    assert rows["up"].measured == pytest.approx(slope, rel=1e-3)
    assert rows["down"].measured == pytest.approx(slope, rel=1e-3)
    assert rows["ratio"].measured == pytest.approx(1.0, rel=2e-3)
    # settled: consecutive revolutions repeat (the transient is below exp(-40))
    assert rows["drift"].measured < 1e-2 and rows["drift"].verdict is True


def test_a_failed_scan_point_is_an_error_row_naming_it(tmp_path):
    path = write(tmp_path, [
        '{quantity: best, value: "largest(order(lag.output, 9))"}',
        '{quantity: other point, value: "order(lag.output, 9)", at: {time_constant: 1 ms}}',
    ], cases="""\
  lag:
    circuit: lag.yaml
    scan: {time_constant: [-1 ms, 1 ms]}
    checks:
""")
    report = run_report(path, workers=1, backend="scipy")
    rows = rows_by_quantity(report)
    assert rows["best"].measured is None and not report.passed
    assert "time_constant = -1 ms: the run failed" in rows["best"].note
    assert rows["other point"].measured == pytest.approx(2 * gain(1e-3), rel=2e-4)
    assert "ERROR" in report.table()


def test_quick_report_skips_study_cases_with_a_note(tmp_path):
    path = write(tmp_path, ['{quantity: best, value: "largest(order(lag.output, 9))"}'])
    report = run_report(path, quick=True, workers=1, backend="scipy")
    assert report.rows == []
    assert len(report.notes) == 1
    assert report.notes[0].startswith("lag: a study case (9 runs: 4 time_constant x 2 "
                                      "amplitude + reference) is not run in a quick report")


def test_a_plain_case_still_takes_the_new_run_figures(tmp_path):
    (tmp_path / "lag.yaml").write_text(CIRCUIT)
    (tmp_path / "plain.yaml").write_text(
        HEADER + "  lag:\n    circuit: lag.yaml\n    checks:\n"
        '      - {quantity: order, value: "dominant_order(lag.output)", expected: 9, tolerance: 0}\n')
    row = run_report(tmp_path / "plain.yaml", workers=1, backend="scipy").rows[0]
    assert row.measured == 9 and row.verdict is True


@pytest.mark.parametrize("check, message", [
    ('{quantity: bad, value: "largest(order(lag.output, 9))", at: {time_constnt: 1 ms}}',
     "at: 'time_constnt' is not a scan parameter of case 'lag'. Did you mean 'time_constant'"),
    ('{quantity: bad, value: "largest(order(lag.output, 9))", at: {time_constant: 3 ms}}',
     "time_constant = 3 ms is not a point of the scan"),
    ('{quantity: bad, value: "order(lag.output, 9)"}',
     "reads one run, but case 'lag' selects 8 scan points"),
    ('{quantity: bad, value: "order(lag.output, 9)", at: {amplitude: 1}}',
     "reads one run, but case 'lag' selects 4 scan points"),
    ('{quantity: bad, value: "largest(smallest(order(lag.output, 9)))"}',
     "smallest\\(\\) cannot be nested in another one"),
    ('{quantity: bad, value: "largest(case(nowhere, order(lag.output, 9)))"}',
     "reads case 'nowhere', which is not a case with scan: or reference:"),
    ('{quantity: bad, value: "largest(reduction(mean(lag.output) / mean(lag.output)))"}',
     "reduction\\(\\) takes a figure of one run"),
    ('{quantity: bad, value: "at_largest(order(lag.output, 9))"}',
     "at_largest\\(\\) takes 2 argument"),
    ('{quantity: bad, value: "largest(lesser(largest(mean(lag.output)), mean(lag.output)))"}',
     "largest\\(\\) cannot be nested"),
    ('{quantity: bad, value: "largest(lesser(mean(lag.output)))"}',
     "lesser\\(\\) takes 2 argument"),
    ('{quantity: bad, value: "largest(medain(lag.output))"}',
     "Did you mean 'median'|is not a figure"),
    ('{quantity: bad, value: "largest(order(lag.output, 9)) / 2 bananas"}',
     "is not a number or a quantity"),
])
def test_bad_study_checks_are_schema_errors_at_their_line(tmp_path, check, message):
    path = write(tmp_path, ['{quantity: good, value: "largest(order(lag.output, 9))"}', check])
    with pytest.raises(SchemaError, match=message) as error:
        load_report(path)
    assert error.value.location.line == 11   # the bad check's line in scans.yaml


@pytest.mark.parametrize("case, message, line", [
    ('  lag:\n    circuit: lag.yaml\n    scan: {time_constant: "2..1 ms step 0.5"}\n',
     "needs a positive step and STOP >= START", 7),
    ('  lag:\n    circuit: lag.yaml\n    scan: {time_constant: "0.5 to 2 ms by 0.5"}\n',
     "is not START..STOP UNIT step STEP", 7),
    ('  lag:\n    circuit: lag.yaml\n    scan: {time_constant: []}\n',
     "must be a list or a range", 7),
    ('  lag:\n    circuit: lag.yaml\n    scan: {time_constant: [1 ms, 1 ms]}\n',
     "repeat a value", 7),
    ('  lag:\n    circuit: lag.yaml\n    scan: [1, 2]\n',
     "'scan' is a mapping of run-time parameters", 7),
    ('  lag:\n    circuit: lag.yaml\n    reference: 0\n',
     "'reference' is a mapping of run-time parameters", 7),
])
def test_bad_scans_are_schema_errors_at_their_line(tmp_path, case, message, line):
    path = write(tmp_path, [], cases=case + "    checks:\n")
    with pytest.raises(SchemaError, match=message) as error:
        load_report(path)
    assert error.value.location.line == line


def test_study_checks_need_a_reference_or_a_study_case(tmp_path):
    path = write(tmp_path, ['{quantity: bad, value: "largest(reduction(order(lag.output, 9)))"}'],
                 cases='  lag:\n    circuit: lag.yaml\n    scan: {time_constant: [1 ms, 2 ms]}\n'
                       '    checks:\n')
    with pytest.raises(SchemaError, match="uses reduction\\(\\), but case 'lag' has no "
                                          "'reference:' run"):
        load_report(path)
    plain = write(tmp_path, ['{quantity: bad, value: "largest(order(lag.output, 9))"}'],
                  cases="  lag:\n    circuit: lag.yaml\n    checks:\n")
    with pytest.raises(SchemaError, match="reads largest\\(\\), a figure of a scan or a "
                                          "reference run, but its case has neither") as error:
        load_report(plain)
    assert error.value.location.line == 8


def test_a_case_read_by_another_must_scan_no_more_than_it(tmp_path):
    # 'fixed' reads 'lag', which also scans amplitude: at which amplitude is not said
    path = write(tmp_path, [], extra=FIXED + '      - {quantity: bad, value: '
                 '"largest(case(lag, order(lag.output, 9)))"}\n')
    with pytest.raises(SchemaError, match="reads case 'lag', which also scans amplitude") \
            as error:
        load_report(path)
    assert error.value.location.line == 15
    # and a point the other case does not run
    missing = write(tmp_path, ['{quantity: bad, value: "largest(case(fixed, mean(lag.output)))"}'],
                    extra=FIXED.replace("[0.5 ms, 1 ms, 1.5 ms, 2 ms]", "[0.5 ms, 1 ms]"))
    with pytest.raises(SchemaError, match="at time_constant = 1.5 ms, amplitude = 1, which "
                                          "case 'fixed' does not run"):
        load_report(missing)


def test_the_plot_run_of_a_scan_is_kept_and_written(tmp_path):
    path = write(tmp_path, ['{quantity: best, value: "largest(order(lag.output, 9))"}'],
                 cases=SCANNED.replace("    checks:\n", "    plot: {time_constant: 2 ms, "
                                                         "amplitude: 1}\n    checks:\n"))
    report = run_report(path, workers=1, backend="scipy", output=tmp_path / "out")
    kept = report.results["lag"]
    assert kept.parameters["time_constant"] == pytest.approx(2e-3)
    assert kept.parameters["amplitude"] == pytest.approx(1.0)
    assert (tmp_path / "out" / "lag.csv").exists() and (tmp_path / "out" / "lag_scan.csv").exists()
    plain = write(tmp_path, [], cases="  lag:\n    circuit: lag.yaml\n    plot: {amplitude: 1}\n"
                                      "    checks:\n")
    with pytest.raises(SchemaError, match="'plot' chooses the run of a scan to keep"):
        load_report(plain)
