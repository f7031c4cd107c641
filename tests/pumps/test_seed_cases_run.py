"""Every case of the seed bench runs (issue 4: a shortened run of every case in
CI), and the full validation and step cases meet their PUMP_MODEL.md section
13.2 / 13.3 bands (slow: the README's main job covers them too).

The quick report measures V1, V2, S1 and S2 over a short window and leaves the
A1 study out with a note (its scans are about 400 runs); the A1 circuits get
their own short runs in test_active_control_cases.py.
"""
import pytest

from hydronet.report import run_report
from hydronet.solve import backend_names

REPORT = "circuits/seed/report.yaml"
BACKEND = "compiled" if "compiled" in backend_names() else "scipy"


def test_quick_report_measures_every_row_of_the_validation_and_step_cases(tmp_path):
    report = run_report(REPORT, quick=True, backend=BACKEND, output=tmp_path)
    measured = [row for row in report.rows if row.case in ("V1", "V2", "S1", "S2")]
    assert {row.case for row in measured} == {"V1", "V2", "S1", "S2"}
    errors = [(row.case, row.check.quantity, row.note) for row in measured
              if row.measured is None and "quick" not in row.note]
    assert not errors
    # quick runs are measured, never judged
    assert all(row.verdict is None for row in report.rows)
    # V1's mean delivery pressure is regulated from the first revolutions on
    (mean_pressure,) = [row for row in measured if row.case == "V1"
                        and row.check.quantity.startswith("mean delivery pressure")]
    assert abs(mean_pressure.measured - 150.0) < 5.0


@pytest.mark.slow
def test_validation_and_step_cases_meet_their_bands(tmp_path):
    report = run_report(REPORT, cases=["V1", "V2", "S1", "S2"], backend=BACKEND, output=tmp_path)
    failed = [(row.case, row.check.quantity, row.measured) for row in report.rows
              if row.verdict is False or row.measured is None]
    assert not failed
