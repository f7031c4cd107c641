"""Running a report: the plain cases in worker processes, the study cases through
hydronet.sweep, one Row per check, and the output folder when one is given.
"""
from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor

from ..errors import HydronetError, Location, SchemaError, did_you_mean
from .cases import Case, load_report
from .figures import measure
from .outputs import _kept_result, write_outputs
from .studies import _needed_figures, measure_study, run_study
from .study_expressions import OtherCase, _walk
from .table import Report, Row


def _run_case(case: Case, quick: bool, backend):
    from ..model import load
    options, window = case.run_options(quick)
    rows = []
    try:
        result = load(case.circuit).compile(backend=backend).simulate(**options)
    except HydronetError as error:
        message = str(error).splitlines()[0]
        return [Row(case.name, check, None, None, message) for check in case.checks], None
    for check in case.checks:
        if quick and check.last_time is not None and check.last_time > result.t[-1]:
            rows.append(Row(case.name, check, None, None, f"reads t = {check.last_time:.4g} s, "
                            f"after the quick run's end ({result.t[-1]:.4g} s)", skipped=True))
            continue
        try:
            measured = measure(result, check, window)
        except (HydronetError, ValueError) as error:
            rows.append(Row(case.name, check, None, None, str(error).splitlines()[0]))
            continue
        rows.append(Row(case.name, check, measured, None if quick else check.judge(measured)))
    return rows, _kept_result(result, case)


def _run_studies(all_cases: list, every_case: list, report: Report, *, quick, backend,
                 workers) -> dict:
    """Run every study case (and the study cases their checks read) through
    hydronet.sweep, one after the other, each on all `workers` cores. A quick report
    skips them with a note: a scan is tens of runs of the full settle time."""
    studies = {}
    chosen = [case for case in all_cases if case.study]
    if not chosen:
        return studies
    if quick:
        for case in chosen:
            report.notes.append(
                f"{case.name}: a study case ({case.runs} runs: "
                f"{' x '.join(f'{len(a.texts)} {a.name}' for a in case.axes) or 'one run'}"
                f"{' + reference' if case.reference is not None else ''}) is not run in a "
                "quick report; run the full report (e.g. --case " + case.name + ")")
        return studies
    needed = _needed_figures(every_case)
    by_name = {case.name: case for case in every_case}
    wanted = [case.name for case in chosen]
    # a selected case that reads another study case (case(OTHER, F)) runs it too
    for case in chosen:
        for check in case.checks:
            for node, _ in _walk(check.expression):
                if isinstance(node, OtherCase) and node.case not in wanted:
                    wanted.append(node.case)
    for name in wanted:
        case = by_name[name]
        studies[name] = run_study(case, needed[name], backend=backend, workers=workers)
        report.scans[name] = studies[name]
        if case.plot is not None and name in {c.name for c in all_cases}:
            kept = _plot_run(case, backend)
            if isinstance(kept, str):
                report.notes.append(f"{name}: the plot run failed: {kept}")
            else:
                report.results[name] = kept
    return studies


def _plot_run(case: Case, backend):
    """The kept Result of a study case's `plot:` run (the model comes from the cache)."""
    from ..model import load
    options, _ = case.run_options(quick=False)
    try:
        result = load(case.circuit).compile(backend=backend).simulate(params=case.plot,
                                                                      **options)
    except HydronetError as error:
        return str(error).splitlines()[0]
    return _kept_result(result, case)


def _study_rows(case: Case, studies: dict) -> list:
    rows = []
    for check in case.checks:
        try:
            measured, where = measure_study(check, studies)
        except (HydronetError, ValueError, ArithmeticError) as error:
            rows.append(Row(case.name, check, None, None, str(error).splitlines()[0]))
            continue
        rows.append(Row(case.name, check, measured, check.judge(measured), where))
    return rows


def run_report(path, *, quick: bool = False, cases=None, workers: int | None = None,
               backend=None, output=None) -> Report:
    title, all_cases = load_report(path)
    every_case = list(all_cases)
    if cases:
        unknown = [c for c in cases if c not in {case.name for case in all_cases}]
        if unknown:
            raise SchemaError(f"the report has no case '{unknown[0]}'."
                              + did_you_mean(unknown[0], [c.name for c in all_cases]),
                              location=Location(str(path)))
        all_cases = [case for case in all_cases if case.name in cases]
    report = Report(title, quick=quick)
    plain = [case for case in all_cases if not case.study]
    pool_size = max(1, min(workers or 2, len(plain) or 1))
    if pool_size == 1:
        results = [_run_case(case, quick, backend) for case in plain]
    else:
        with ProcessPoolExecutor(max_workers=pool_size) as pool:
            results = list(pool.map(_run_case, plain, [quick] * len(plain),
                                    [backend] * len(plain)))
    by_case = dict(zip((case.name for case in plain), results))
    studies = _run_studies(all_cases, every_case, report, quick=quick, backend=backend,
                           workers=workers)
    for case in all_cases:
        if case.study:
            if quick:
                continue
            report.rows.extend(_study_rows(case, studies))
            report.cases.append(case)
            continue
        rows, kept = by_case[case.name]
        report.rows.extend(row for row in rows if not row.skipped)
        skipped = [row for row in rows if row.skipped]
        if skipped:
            report.notes.append(
                f"{case.name}: {len(skipped)} check(s) not measured, they read times after the "
                f"quick run's end (up to t = {max(row.check.last_time for row in skipped):.4g} "
                f"s): " + "; ".join(f"'{row.check.quantity}'" for row in skipped))
        report.cases.append(case)
        if kept is not None:
            report.results[case.name] = kept
    if output is not None:
        write_outputs(report, output)
    return report
