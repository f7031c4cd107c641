"""Checks of a report case: the Check, and parsing its value, unit and tolerance.

A check's value is one figure of a run, `figure(variable, ...)`, or the ratio of two
(hydronet.report doc); a check of a study case carries an expression over the scan
instead (hydronet.report.study_grammar). Its tolerance is absolute, relative ('40%'),
'order of magnitude' or limits [low, high]; `Check.judge` says pass or fail.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..errors import Location, SchemaError, UnitError, did_you_mean
from ..units import parse_unit, registry, to_si
from .study_expressions import _STUDY_CALL, RunFigure, _walk

# active-control figures of one run (hydronet.analysis.active_control, 13.4)
ACTIVE_CONTROL_FIGURES = ("upstroke_slope", "destroke_slope", "slope_ratio", "dominant_order",
                          "drift")
FIGURES = ("mean", "ptp", "half_ptp", "rms", "min", "max", "final", "order",
           *ACTIVE_CONTROL_FIGURES)
# figure -> its time arguments after the variable (hydronet.analysis.steps)
STEP_FIGURES = {"value_before": ("step time",),
                **{name: ("step time", "settle window") for name in (
                    "value_after", "time_10", "time_90", "rise_time", "excursion_min",
                    "excursion_max")}}
_CALL = re.compile(r"^\s*(?P<figure>\w+)\((?P<arguments>[^()]*)\)\s*$")
_FIGURE_HELP = ("write mean(name), ptp(name), half_ptp(name), rms(name), min(name), max(name), "
                "final(name), order(name, k), upstroke_slope(name), destroke_slope(name), "
                "slope_ratio(name), dominant_order(name), drift(name[, REVOLUTIONS]), "
                "value_before(name, STEP), "
                "or value_after, time_10, time_90, rise_time, excursion_min, excursion_max "
                "(name, STEP, SETTLE), e.g. rise_time(swash_plate.phi, 0.15 s, 0.25 s); or "
                "FIGURE / FIGURE")


@dataclass
class Check:
    quantity: str
    figure: str
    variable: str
    order: int | None
    unit: str
    paper: float | None
    expected: float | None
    tolerance: float | None
    relative: bool
    location: Location
    step_time: float | None = None    # s, the input step of a step figure
    settle: float | None = None       # s, its settle window (all but value_before)
    revolutions: int | None = None    # drift(name, N): over the last N revolutions
    denominator: Check | None = None  # a ratio: this figure over the denominator's
    decades: bool = False             # tolerance 'order of magnitude': within 10**0.5
    bounds: tuple | None = None       # tolerance [low, high]: absolute limits, None is open
    expression: object = None         # a study case's check: its value over the scan
    case_name: str = ""               # ... the case it belongs to
    selection: dict | None = None     # ... its `at:` (axis index -> kept value indices)
    explanation: str = ""             # `explain:` why this parameter set misses the band

    def judge(self, measured: float) -> bool | None:
        if self.bounds is not None:
            low, high = self.bounds
            return (low is None or measured >= low) and (high is None or measured <= high)
        if self.expected is None or self.tolerance is None:
            return None
        if self.decades:
            if measured * self.expected <= 0:
                return False
            return abs(math.log10(measured / self.expected)) <= self.tolerance
        allowed = self.tolerance * abs(self.expected) if self.relative else self.tolerance
        return abs(measured - self.expected) <= allowed

    def in_unit(self, value: float) -> float:
        """A value in SI, in the check's unit."""
        return value / registry.Quantity(1, parse_unit(self.unit)).to_base_units().magnitude

    @property
    def tolerance_text(self) -> str:
        if self.bounds is not None:
            low, high = self.bounds
            return (f"{low:g} to {high:g}" if low is not None and high is not None
                    else f"≥ {low:g}" if low is not None else f"≤ {high:g}")
        if self.tolerance is None:
            return ""
        if self.decades:
            return f"×/÷{10 ** self.tolerance:.3g}"
        return f"±{self.tolerance * 100:g}%" if self.relative else f"±{self.tolerance:g}"

    @property
    def variables(self) -> list:
        """Every variable the value reads (two for a ratio of two variables)."""
        if self.expression is not None:
            return list(dict.fromkeys(node.variable for node, _ in _walk(self.expression)
                                      if isinstance(node, RunFigure)
                                      and node.figure != "parameter"))
        return [self.variable] + (self.denominator.variables if self.denominator else [])

    @property
    def last_time(self) -> float | None:
        """The latest time a step figure reads, or None (a figure of the last revolutions)."""
        times = [self.step_time + (self.settle or 0.0)] if self.step_time is not None else []
        if self.denominator is not None and self.denominator.last_time is not None:
            times.append(self.denominator.last_time)
        return max(times) if times else None


def _check(item, case_location, parse: bool = True) -> Check:
    location = item.location() if hasattr(item, "location") else case_location
    if not isinstance(item, dict):
        raise SchemaError(f"a check is a mapping {{quantity, value, ...}}, got {item!r}",
                          location=location, fix=_FIGURE_HELP)
    text = str(item.get("value", ""))
    study = _STUDY_CALL.search(text)
    if parse and (study or "at" in item):
        raise SchemaError(f"check value '{text}' reads "
                          + (f"{study.group(1)}(), a figure" if study else "'at:', a selection")
                          + " of a scan or a reference run, but its case has neither",
                          location=location,
                          fix="give the case scan: {PARAMETER: VALUES} and/or reference: "
                              "{PARAMETER: VALUE} (see hydronet.report)")
    parts = _split_outside_parentheses(text, "/") if parse else ["mean(placeholder)"]
    if len(parts) > 2:
        raise SchemaError(f"check value '{text}' divides more than two figures",
                          location=location, fix="write one figure, or FIGURE / FIGURE")
    figures = [_figure(part, text, location) for part in parts]
    unit = str(item.get("unit", ""))
    parse_unit(unit, location, "unit")
    tolerance, relative, decades, bounds = item.get("tolerance"), False, False, None
    if isinstance(tolerance, list):
        bounds, tolerance = _bounds(tolerance, location), None
    elif isinstance(tolerance, str) and tolerance.strip() == "order of magnitude":
        tolerance, decades = 0.5, True
    elif isinstance(tolerance, str) and tolerance.strip().endswith("%"):
        tolerance, relative = float(tolerance.strip()[:-1]) / 100, True
    elif tolerance is not None:
        try:
            tolerance = float(tolerance)
        except ValueError:
            raise SchemaError(f"tolerance '{tolerance}' is not a number", location=location,
                              fix="write a number in the check's unit, a percentage "
                                  "('40%') or 'order of magnitude'") from None
    quantity = str(item.get("quantity", text))
    denominator = Check(quantity, **figures[1], unit="", paper=None, expected=None,
                        tolerance=None, relative=False, location=location) \
        if len(figures) == 2 else None
    return Check(quantity, **figures[0], unit=unit, paper=_float(item.get("paper")),
                 expected=_float(item.get("expected")), tolerance=tolerance, relative=relative,
                 location=location, denominator=denominator, decades=decades, bounds=bounds,
                 explanation=" ".join(str(item.get("explain", "")).split()))


def _bounds(tolerance: list, location: Location) -> tuple:
    """A tolerance [low, high] (null for an open side) in the check's unit."""
    numbers = [value for value in tolerance
               if value is None or (isinstance(value, (int, float)) and not isinstance(value, bool))]
    if len(tolerance) != 2 or len(numbers) != 2 or numbers == [None, None] or (
            None not in numbers and numbers[0] > numbers[1]):
        raise SchemaError(f"tolerance {list(tolerance)} is not [low, high]", location=location,
                          fix="write the limits as two numbers in the check's unit, low first, "
                              "with null for an open side: [0.08, 0.3], [1, null]")
    return tuple(None if value is None else float(value) for value in numbers)


def _split_outside_parentheses(text: str, separator: str, after_call: bool = False) -> list:
    """`text` split at each `separator` outside parentheses; with `after_call`, only at
    one that follows a closing parenthesis, so that a constant's unit keeps its slash:
    'mean(x) / 868 kg/m^3' -> ['mean(x) ', ' 868 kg/m^3']."""
    parts, depth, current = [], 0, ""
    for character in text:
        depth += {"(": 1, ")": -1}.get(character, 0)
        if character == separator and depth == 0 and (
                not after_call or current.rstrip().endswith(")")):
            parts.append(current)
            current = ""
        else:
            current += character
    return parts + [current]


def _figure(text: str, value: str, location: Location) -> dict:
    """figure, variable, order, step_time and settle of one 'figure(name, ...)'."""
    match = _CALL.match(text)
    figure = match.group("figure") if match else None
    if figure not in FIGURES and figure not in STEP_FIGURES:
        raise SchemaError(f"check value '{value}' is not a figure"
                          + (did_you_mean(figure, [*FIGURES, *STEP_FIGURES]) if figure else ""),
                          location=location, fix=_FIGURE_HELP)
    arguments = [argument.strip() for argument in match.group("arguments").split(",")]
    name, rest = arguments[0], arguments[1:]
    if not name or any(character.isspace() for character in name):
        raise SchemaError(f"check value '{value}': '{name}' is not a variable name",
                          location=location, fix=_FIGURE_HELP)
    result = {"figure": figure, "variable": name, "order": None}
    if figure == "drift":
        if len(rest) > 1 or (rest and not (rest[0].isdigit() and int(rest[0]) >= 2)):
            raise SchemaError(f"check value '{value}': drift(name) takes a variable and "
                              "optionally a number of revolutions, at least 2",
                              location=location,
                              fix="e.g. drift(delivery.p) over the window's revolutions, or "
                                  "drift(delivery.p, 4) over the last 4")
        result["revolutions"] = int(rest[0]) if rest else None
        return result
    if figure in FIGURES:
        if (figure == "order") != (len(rest) == 1) or len(rest) > 1 or (
                rest and not rest[0].isdigit()):
            raise SchemaError("order(name, k) takes a variable and a shaft order, drift(name, N) "
                              "a variable and a number of revolutions; the other figures take a "
                              "variable only", location=location)
        result["order"] = int(rest[0]) if rest else None
        return result
    wanted = STEP_FIGURES[figure]
    if len(rest) != len(wanted):
        raise SchemaError(f"{figure}(name, {', '.join(w.upper().replace(' ', '_') for w in wanted)})"
                          f" takes a variable and {len(wanted)} time(s) ({', '.join(wanted)}); "
                          f"'{text.strip()}' gives {len(rest)}", location=location,
                          fix="e.g. " + (f"{figure}(swash_plate.phi, 0.15 s)" if len(wanted) == 1
                                         else f"{figure}(swash_plate.phi, 0.15 s, 0.25 s)"))
    times = []
    for argument, what in zip(rest, wanted):
        try:
            seconds = to_si(argument, "s", location=location, name=f"{what} of {figure}")
        except UnitError as error:
            raise SchemaError(f"check value '{value}': {error.what}", location=location,
                              fix=f"give the {what} as a time, e.g. '0.15 s' or '150 ms'") \
                from None
        if seconds < 0 or (what == "settle window" and seconds == 0):
            raise SchemaError(f"the {what} of {figure} must be "
                              f"{'positive' if what == 'settle window' else 'zero or later'}, "
                              f"got {argument}", location=location)
        times.append(seconds)
    result["step_time"] = times[0]
    result["settle"] = times[1] if len(times) > 1 else None
    return result


def _float(value):
    return None if value is None else float(value)
