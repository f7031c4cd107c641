"""Reading a study case (PUMP_MODEL.md 13.4 study): `scan:` axes, the check
expressions over the scan (into hydronet.report.study_expressions nodes), `at:`
selections of scan points, and the cross-case checks of case(OTHER, F).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import Location, SchemaError, did_you_mean
from ..units import registry
from .checks import Check, _check, _figure, _split_outside_parentheses
from .study_expressions import (
    PAIR_FUNCTIONS,
    REFERENCE_FUNCTIONS,
    SCAN_REDUCERS,
    SCAN_SELECTORS,
    Constant,
    OtherCase,
    OverScan,
    Pair,
    Quotient,
    Relative,
    RunFigure,
    _reads_one_run,
    _walk,
)

_OUTER_CALL = re.compile(r"^(?P<function>\w+)\s*\((?P<arguments>.*)\)$", re.DOTALL)
_STUDY_HELP = ("over a scan write largest(F), smallest(F), at_largest(F, G) or at_smallest(F, "
               "G) (G where F is largest or smallest), with F and G figures of one run: "
               "mean(name), order(name, k), ..., reduction(FIGURE) = 1 - on / reference, "
               "change(FIGURE) = on - reference, reference(FIGURE), parameter(NAME), "
               "case(OTHER_CASE, F) at the same scan point, lesser(F, G), greater(F, G), "
               "a ratio F / G or F / QUANTITY; "
               "e.g. largest(reduction(order(delivery.p, 9)))")


@dataclass(frozen=True)
class ScanAxis:
    """One run-time parameter of a scan: its values as written (passed to the run) and in SI."""

    name: str
    texts: tuple
    values: tuple   # SI numbers, for matching points between cases and for `at:`


def _scan_axes(raw, location: Location) -> list:
    """`scan: {parameter: "0..345 deg step 15" or [values]}` -> ScanAxis list."""
    if not isinstance(raw, dict) or not raw:
        raise SchemaError("'scan' is a mapping of run-time parameters to their values",
                          location=location, fix='write scan: {active_control_phase: "0..345 deg '
                                                  'step 15", active_control_amplitude: [0.1, 0.5]}')
    axes = []
    for name, values in raw.items():
        where = raw.location(name) if hasattr(raw, "location") else location
        texts = _scan_range(values, name, where) if isinstance(values, str) else values
        if not isinstance(texts, list) or not texts:
            raise SchemaError(f"scan values of '{name}' must be a list or a range, got {values!r}",
                              location=where, fix='write [0.1, 0.2, 0.5] or "0..345 deg step 15"')
        si = tuple(_si_number(text, f"scan value of '{name}'", where) for text in texts)
        if len(set(si)) != len(si):
            raise SchemaError(f"scan values of '{name}' repeat a value", location=where)
        axes.append(ScanAxis(str(name), tuple(texts), si))
    return axes


def _scan_range(text: str, name: str, location: Location) -> list:
    """'START..STOP [UNIT] step STEP' (STOP included) -> the values as texts."""
    fix = f'write e.g. {name}: "0..345 deg step 15" (start, stop included, unit, step)'
    left, separator, step_text = text.rpartition(" step ")
    start_text, dots, rest = left.partition("..")
    stop_text, _, unit = rest.strip().partition(" ")
    try:
        start, stop, step = float(start_text), float(stop_text), float(step_text)
    except ValueError:
        raise SchemaError(f"scan range '{text}' of '{name}' is not START..STOP UNIT step STEP",
                          location=location, fix=fix) from None
    if not separator or not dots or step <= 0 or stop < start:
        raise SchemaError(f"scan range '{text}' of '{name}' needs a positive step and "
                          "STOP >= START", location=location, fix=fix)
    count = math.floor((stop - start) / step + 1e-9) + 1
    unit = unit.strip()
    return [f"{start + k * step:.12g}" + (f" {unit}" if unit else "") for k in range(count)]


def _si_number(value, what: str, location: Location) -> float:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    try:
        return float(registry.Quantity(str(value)).to_base_units().magnitude)
    except Exception:  # noqa: BLE001 (pint raises several types for bad text)
        raise SchemaError(f"{what} '{value}' is not a number or a quantity", location=location,
                          fix="write a number in SI or a quantity such as '15 deg'") from None


def _scan_points(axes: list) -> list:
    """Every combination of the axes' values (the last varies fastest), as index tuples."""
    import itertools
    return list(itertools.product(*(range(len(axis.texts)) for axis in axes)))


def _balanced(text: str) -> bool:
    depth = 0
    for character in text:
        depth += {"(": 1, ")": -1}.get(character, 0)
        if depth < 0:
            return False
    return depth == 0


def _study_expression(text: str, value: str, location: Location):
    parts = _split_outside_parentheses(text, "/", after_call=True)
    if len(parts) > 2:
        raise SchemaError(f"check value '{value}' divides more than two figures",
                          location=location, fix="write one figure, or FIGURE / FIGURE")
    terms = [_study_term(part, value, location) for part in parts]
    return Quotient(*terms) if len(terms) == 2 else terms[0]


def _study_term(text: str, value: str, location: Location):
    text = text.strip()
    match = _OUTER_CALL.match(text)
    if not match or not _balanced(match.group("arguments")):
        if text and not any(character.isalpha() for character in text.split()[0]):
            return Constant(_si_number(text, f"in check value '{value}', the constant", location))
        raise SchemaError(f"check value '{value}': '{text}' is not a figure",
                          location=location, fix=_STUDY_HELP)
    function = match.group("function")
    arguments = [part.strip() for part in _split_outside_parentheses(match.group("arguments"), ",")]

    def wants(count: int, form: str):
        if len(arguments) != count or not all(arguments):
            raise SchemaError(f"{function}() takes {count} argument(s): {form}; "
                              f"'{text}' gives {len(arguments)}", location=location,
                              fix=_STUDY_HELP)
    if function in SCAN_REDUCERS:
        wants(1, f"{function}(FIGURE)")
        return OverScan(function, _study_expression(arguments[0], value, location))
    if function in SCAN_SELECTORS:
        wants(2, f"{function}(FIGURE, FIGURE) (the second where the first is "
                 f"{function[3:]})")
        return OverScan(function, _study_expression(arguments[1], value, location),
                        _study_expression(arguments[0], value, location))
    if function in REFERENCE_FUNCTIONS:
        wants(1, f"{function}(FIGURE of one run)")
        inner = _study_expression(arguments[0], value, location)
        if not isinstance(inner, RunFigure):
            raise SchemaError(f"{function}() takes a figure of one run, e.g. {function}("
                              f"order(delivery.p, 9)); '{arguments[0]}' is not one",
                              location=location, fix=_STUDY_HELP)
        return Relative(function, inner)
    if function in PAIR_FUNCTIONS:
        wants(2, f"{function}(FIGURE, FIGURE)")
        return Pair(function, _study_expression(arguments[0], value, location),
                    _study_expression(arguments[1], value, location))
    if function == "case":
        wants(2, "case(OTHER_CASE, FIGURE)")
        return OtherCase(arguments[0], _study_expression(arguments[1], value, location))
    if function == "parameter":
        wants(1, "parameter(NAME), a run-time parameter of the circuit")
        if any(character.isspace() for character in arguments[0]):
            raise SchemaError(f"parameter({arguments[0]}): not a parameter name",
                              location=location)
        return RunFigure("parameter", arguments[0])
    return RunFigure(**_figure(text, value, location))


def _study_check(item, case_name: str, axes: list, has_reference: bool,
                 case_location: Location) -> Check:
    """A check of a study case: its value is an expression over the scan's runs."""
    check = _check(item, case_location, parse=False)
    location, text = check.location, str(item.get("value", ""))
    expression = _study_expression(text, text, location)
    for node, inside in _walk(expression):
        if isinstance(node, OverScan) and (OverScan in inside or OtherCase in inside
                                           or Pair in inside):
            raise SchemaError(f"check value '{text}': {node.kind}() cannot be nested in "
                              f"{'another one' if OverScan in inside else 'case() or a pair'}",
                              location=location, fix="write case(OTHER, F) inside largest(...)")
        if isinstance(node, Relative) and OtherCase not in inside and not has_reference:
            raise SchemaError(f"check value '{text}' uses {node.kind}(), but case "
                              f"'{case_name}' has no 'reference:' run", location=location,
                              fix="give the uncontrolled run's parameters, e.g. reference: "
                                  "{active_control_amplitude: 0}")
    check.expression, check.case_name = expression, case_name
    check.selection = _selection(item.get("at"), axes, case_name, location)
    points = sum(1 for _ in _selected(check.selection, axes))
    if _reads_one_run(expression) and points != 1:
        raise SchemaError(
            f"check value '{text}' reads one run, but case '{case_name}' selects {points} "
            "scan points for it", location=location,
            fix="take it over the scan with largest(...), smallest(...), at_largest(F, G) or "
                "at_smallest(F, G), or select one point with at: {parameter: value, ...}")
    first = next((node for node, _ in _walk(expression) if isinstance(node, RunFigure)
                  and node.figure != "parameter"), None)
    check.figure, check.variable = "scan", first.variable if first else ""
    return check


def _selection(raw, axes: list, case_name: str, location: Location) -> dict:
    """`at: {parameter: value or [values]}` -> {axis index: set of value indices}."""
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise SchemaError("'at' is a mapping of scan parameters to values", location=location,
                          fix="write at: {active_control_amplitude: 0.5}")
    names = [axis.name for axis in axes]
    selection = {}
    for name, wanted in raw.items():
        if name not in names:
            raise SchemaError(f"at: '{name}' is not a scan parameter of case '{case_name}'."
                              + did_you_mean(name, names), location=location,
                              fix=f"the case scans {', '.join(names) or 'nothing'}")
        axis = axes[names.index(name)]
        chosen = set()
        for item in wanted if isinstance(wanted, list) else [wanted]:
            number = _si_number(item, f"at: value of '{name}'", location)
            match = [k for k, v in enumerate(axis.values)
                     if math.isclose(v, number, rel_tol=1e-9, abs_tol=1e-12)]
            if not match:
                raise SchemaError(f"at: {name} = {item} is not a point of the scan",
                                  location=location,
                                  fix=f"choose from {', '.join(map(str, axis.texts))}")
            chosen.add(match[0])
        selection[names.index(name)] = chosen
    return selection


def _selected(selection: dict, axes: list):
    """The scan points (index tuples) a selection keeps."""
    for point in _scan_points(axes):
        if all(point[axis] in values for axis, values in selection.items()):
            yield point


def _point_text(axes: list, point: tuple, selection: dict | None = None) -> str:
    """'name = value, ...' of a scan point, leaving out the axes `at:` fixes to one value."""
    fixed = {axis for axis, values in (selection or {}).items() if len(values) == 1}
    return ", ".join(f"{axis.name} = {axis.texts[k]}"
                     for position, (axis, k) in enumerate(zip(axes, point))
                     if position not in fixed)


def _validate_studies(cases: list) -> None:
    """Cross-case checks: case(OTHER, F) names a study case whose scan points match."""
    studies = {case.name: case for case in cases if case.study}
    for case in studies.values():
        for check in case.checks:
            for node, inside in _walk(check.expression):
                if not isinstance(node, OtherCase):
                    continue
                other = studies.get(node.case)
                if other is None:
                    raise SchemaError(
                        f"check '{check.quantity}' of case '{case.name}' reads case "
                        f"'{node.case}', which is not a case with scan: or reference:"
                        + did_you_mean(node.case, studies), location=check.location)
                if any(isinstance(n, OverScan) for n, _ in _walk(node.term)):
                    raise SchemaError(f"case({node.case}, ...) takes a figure of one run",
                                      location=check.location)
                if not other.reference and any(isinstance(n, Relative)
                                               for n, _ in _walk(node.term)):
                    raise SchemaError(f"case({node.case}, ...) uses a reference figure, but "
                                      f"case '{node.case}' has no 'reference:'",
                                      location=check.location)
                unmatched = sorted({axis.name for axis in other.axes}
                                   - {axis.name for axis in case.axes})
                if unmatched:
                    raise SchemaError(
                        f"check '{check.quantity}' of case '{case.name}' reads case "
                        f"'{node.case}', which also scans {', '.join(unmatched)}: case "
                        f"'{case.name}' does not say at which value", location=check.location,
                        fix=f"scan {', '.join(unmatched)} in case '{case.name}' too (one value "
                            "is enough)")
                for point in _selected(check.selection, case.axes):
                    if _matching_point(case, point, other) is None:
                        raise SchemaError(
                            f"check '{check.quantity}' of case '{case.name}' reads case "
                            f"'{node.case}' at {_point_text(case.axes, point) or 'its run'}, "
                            f"which case '{node.case}' does not run", location=check.location,
                            fix="scan the same values in both cases, or restrict the check "
                                "with at:")


def _matching_point(case, point: tuple, other):
    """The point of `other` whose every scan parameter has this point's value, or None."""
    mine = {axis.name: axis.values[k] for axis, k in zip(case.axes, point)}
    for candidate in _scan_points(other.axes):
        if all(axis.name in mine and math.isclose(mine[axis.name], axis.values[k],
                                                  rel_tol=1e-9, abs_tol=1e-12)
               for axis, k in zip(other.axes, candidate)):
            return candidate
    return None
