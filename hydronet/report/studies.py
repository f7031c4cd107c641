"""Running and measuring study cases: every scan point and the reference run through
hydronet.sweep (one compiled model, all cores), then each check's value over the
scan (PUMP_MODEL.md 13.4 study).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..analysis import ripple
from ..errors import HydronetError, Location, did_you_mean
from .checks import Check
from .figures import _figure_value
from .study_expressions import (
    Constant,
    OtherCase,
    OverScan,
    Pair,
    Quotient,
    Relative,
    RunFigure,
    _walk,
)
from .study_grammar import _matching_point, _point_text, _scan_points, _selected


def _run_figures_of(node) -> set:
    return {n for n, _ in _walk(node) if isinstance(n, RunFigure)}


def _needed_figures(cases: list) -> dict:
    """Study case name -> the run figures its own and other cases' checks read of it."""
    needed = {case.name: set() for case in cases if case.study}
    for case in cases:
        if not case.study:
            continue
        for check in case.checks:
            for node, inside in _walk(check.expression):
                if isinstance(node, OtherCase):
                    needed[node.case] |= _run_figures_of(node.term)
                elif isinstance(node, RunFigure) and OtherCase not in inside:
                    needed[case.name].add(node)
    return needed


class ScanStatistic:
    """The sweep statistic of a study case: each needed run figure of a Result (SI), or
    the first line of the error that stopped it (a top-level class, so it pickles)."""

    def __init__(self, figures, window: dict):
        self.figures, self.window = tuple(sorted(figures, key=str)), dict(window)

    def __call__(self, result) -> dict:
        values = {}
        for figure in self.figures:
            try:
                values[figure] = _run_figure_value(result, figure, self.window)
            except (HydronetError, ValueError, ArithmeticError) as error:
                values[figure] = str(error).splitlines()[0] or type(error).__name__
        return values


def _run_figure_value(result, figure: RunFigure, window: dict) -> float:
    if figure.figure == "parameter":
        if figure.variable not in result.parameters:
            raise ValueError(f"the run has no parameter '{figure.variable}'."
                             + did_you_mean(figure.variable, result.parameters))
        return float(result.parameters[figure.variable])
    check = Check(str(figure), figure.figure, figure.variable, figure.order, "", None, None,
                  None, False, Location(), step_time=figure.step_time, settle=figure.settle,
                  revolutions=figure.revolutions)
    value = _figure_value(result, check, window)
    if value is None or not math.isfinite(value):
        raise ValueError(f"{figure} is {value}")
    return float(value)


@dataclass
class StudyRuns:
    """The figures of every scan point of a study case and of its reference run."""

    case: object
    points: list             # index tuples, in the order of `figures`
    figures: list            # per point: {RunFigure: SI value or error text}
    reference: dict | None   # the reference run's figures
    failure: str = ""        # the whole study could not run (e.g. the circuit has a mistake)

    def value(self, figure: RunFigure, point: tuple | None) -> float:
        values = self.reference if point is None else self.figures[self.points.index(point)]
        where = ("the reference run" if point is None
                 else _point_text(self.case.axes, point) or "the run")
        if self.failure:
            raise ValueError(self.failure)
        if values is None:
            raise ValueError(f"case '{self.case.name}' has no reference run")
        if isinstance(values, str):  # the run failed: its error text
            raise ValueError(f"{self.case.name} at {where}: the run failed: {values}")  # noqa: TRY004
        found = values[figure]
        if isinstance(found, str):   # the figure failed: its error text
            raise ValueError(f"{figure} at {where}: {found}")  # noqa: TRY004
        return found


def run_study(case, figures, *, backend=None, workers=None, quick=False) -> StudyRuns:
    """Run a study case's reference and scan points through hydronet.sweep."""
    from ..sweep import sweep
    options, window = case.run_options(quick)
    points = _scan_points(case.axes)
    parameters = [{axis.name: axis.texts[k] for axis, k in zip(case.axes, point)}
                  for point in points]
    if case.reference is not None:
        parameters = [dict(case.reference)] + parameters
    try:
        runs = sweep(case.circuit, parameters, statistic=ScanStatistic(figures, window),
                     backend=backend, workers=workers, **options)
    except HydronetError as error:
        return StudyRuns(case, points, [], None, str(error).splitlines()[0])
    outcome = [run.statistic if run.success else str(run.error).splitlines()[0]
               for run in runs]
    reference = outcome.pop(0) if case.reference is not None else None
    return StudyRuns(case, points, outcome, reference)


def _point_value(node, study: StudyRuns, point: tuple, studies: dict) -> float:
    if isinstance(node, Constant):
        return node.value
    if isinstance(node, RunFigure):
        return study.value(node, point)
    if isinstance(node, Quotient):
        denominator = _point_value(node.denominator, study, point, studies)
        if denominator == 0:
            raise ValueError("the denominator is 0" + (
                f" at {_point_text(study.case.axes, point)}" if study.case.axes else ""))
        return _point_value(node.numerator, study, point, studies) / denominator
    if isinstance(node, Relative):
        on, off = study.value(node.figure, point), study.value(node.figure, None)
        if node.kind == "reference":
            return off
        return on - off if node.kind == "change" else ripple.reduction(on, off)
    if isinstance(node, Pair):
        first = _point_value(node.first, study, point, studies)
        second = _point_value(node.second, study, point, studies)
        return min(first, second) if node.kind == "lesser" else max(first, second)
    if isinstance(node, OtherCase):
        other = studies[node.case]
        return _point_value(node.term, other, _matching_point(study.case, point, other.case),
                            studies)
    raise TypeError(f"not a figure of one run: {node!r}")


def _scan_value(node, study: StudyRuns, points: list, studies: dict,
                selection: dict | None = None) -> tuple:
    """(value in SI, where the selected point is) of a study check's expression."""
    if isinstance(node, Quotient):
        numerator, where = _scan_value(node.numerator, study, points, studies, selection)
        denominator, below = _scan_value(node.denominator, study, points, studies, selection)
        if denominator == 0:
            raise ValueError("the denominator is 0")
        return numerator / denominator, "; ".join(filter(None, (where, below)))
    if isinstance(node, OverScan):
        criterion = node.selector if node.selector is not None else node.value
        values = [_point_value(criterion, study, point, studies) for point in points]
        pick = max if node.kind in ("largest", "at_largest") else min
        best = pick(range(len(points)), key=values.__getitem__)
        value = values[best] if node.selector is None else _point_value(
            node.value, study, points[best], studies)
        if not study.case.axes or len(points) == 1:
            return value, ""
        if min(values) == max(values):
            return value, f"the same at all {len(points)} points"
        return value, "at " + _point_text(study.case.axes, points[best], selection)
    return _point_value(node, study, points[0], studies), ""


def measure_study(check: Check, studies: dict) -> tuple:
    """(value in the check's unit, where) of a study check over its case's runs."""
    study = studies[check.case_name]
    points = list(_selected(check.selection, study.case.axes))
    value, where = _scan_value(check.expression, study, points, studies, check.selection)
    return check.in_unit(value), where
