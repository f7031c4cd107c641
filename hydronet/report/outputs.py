"""The output folder of a report: each case's kept result (CASE.csv), a study case's
runs (CASE_scan.csv) and the PNG figures of hydronet.plots.
"""
from __future__ import annotations

from pathlib import Path

from ..units import to_si
from .cases import Case
from .studies import StudyRuns
from .table import Report


def _kept_result(result, case: Case):
    """A Result holding only the variables the checks and hydronet.plots read (all
    as outputs), small enough to send back from a worker process and to save."""
    import numpy as np

    from ..plots import signal_names
    from ..results import Result
    names = list(dict.fromkeys([name for check in case.checks for name in check.variables
                                if name in result] + signal_names(result)))
    columns = np.column_stack([result[name] for name in names]) if names else \
        np.empty((len(result.t), 0))
    return Result(t=result.t, states=np.empty((len(result.t), 0)), outputs=columns,
                  state_names=(), output_names=tuple(names), aliases={}, node_aliases={},
                  parameters=dict(result.parameters), statistics=result.statistics,
                  status=result.status, message=result.message)


def default_output_folder(path) -> Path:
    """./report_output/NAME: the report file's stem, or its folder's name for 'report.yaml'."""
    path = Path(path).resolve()
    return Path("report_output") / (path.parent.name if path.stem == "report" else path.stem)


def write_outputs(report: Report, folder) -> list:
    """Write each case's kept result (CASE.csv) and the figures (hydronet.plots) into
    `folder`; sets report.files and report.notes (skipped figures) and returns the files."""
    from ..plots import PlotCase, write_figures
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    files, cases = [], []
    for case in report.cases:
        if case.study:
            study = report.scans.get(case.name)
            if study is not None:
                files.append(write_scan_csv(study, folder / f"{case.name}_scan.csv"))
            if case.name not in report.results:
                continue
        result = report.results.get(case.name)
        if result is None:
            report.notes.append(f"{case.name}: no result (the simulation failed)")
            continue
        files.append(result.to_csv(folder / f"{case.name}.csv"))
        _, window = case.run_options(report.quick)
        cases.append(PlotCase(case.name, result,
                              to_si(window["shaft_speed"], "rad/s", name="shaft_speed"),
                              int(window["pistons"]), int(window.get("revolutions", 2)),
                              case.circuit, case.doc))
    figures = write_figures(cases, folder)
    report.files = files + figures.written
    report.notes.extend(figures.skipped)
    return report.files


def write_scan_csv(study: StudyRuns, path) -> Path:
    """One line per run of a study case (reference first): its scan parameters as
    written and every run figure its checks read, in SI (an error text where one failed)."""
    import csv
    figures = sorted({figure for values in [study.reference, *study.figures]
                      if isinstance(values, dict) for figure in values}, key=str)
    names = [axis.name for axis in study.case.axes]
    lines = []
    runs = ([("reference", None, study.reference)] if study.case.reference is not None else []) \
        + [("scan", point, values) for point, values in zip(study.points, study.figures)]
    for kind, point, values in runs:
        where = ([study.case.reference.get(name, "") for name in names] if point is None
                 else [axis.texts[k] for axis, k in zip(study.case.axes, point)])
        cells = [values if isinstance(values, str) else values.get(figure, "")
                 for figure in figures] if values is not None else [study.failure] * len(figures)
        lines.append([kind, *where, *cells])
    path = Path(path)
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["run", *names, *(f"{figure} [SI]" for figure in figures)])
        writer.writerows(lines)
    return path
