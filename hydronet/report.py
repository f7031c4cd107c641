"""Acceptance reports: run the cases of a study and judge each figure.

A report file lists cases (each a circuit file, how long to simulate it, and
a shorter ``quick`` variant for CI) and, for each case, checks: a figure
measured on the result, the paper's value, the value expected from the
specification and its tolerance. `run_report` simulates every case (one
process per core), measures every figure over the last whole shaft
revolutions (hydronet.analysis.ripple) and says pass or fail.

    schema_version: 1
    report: Seed test bench
    window: {revolutions: 2, shaft_speed: 1500 rpm, pistons: 9}
    cases:
      V1:
        circuit: V1.yaml
        simulate: {t_end: 0.3 s, max_step: 20 us}
        quick: {t_end: 0.05 s, revolutions: 1}
        checks:
          - {quantity: mean delivery pressure, value: mean(hose.p), unit: bar,
             paper: 150, expected: 150, tolerance: 0.5}
          - {quantity: delivery pressure ripple at f_r, value: "order(hose.p, 9)",
             unit: bar, expected: 2.24, tolerance: 40%}

Figures: mean, ptp, half_ptp, rms, min, max, final of a variable, and
order(variable, k), the amplitude of shaft order k. A tolerance is absolute in
the check's unit, or relative to the expected value when written with '%'.
A quick run is measured but not judged: its window is not at steady state.

Step-test figures (PUMP_MODEL.md section 13.3, hydronet.analysis.steps) name
the time of the input step and, for what follows it, the settle window
(times with a unit, or numbers in s); start and end values are means over the
case's window of whole revolutions:

    value_before(x, STEP)            mean of x over the window that ends at STEP
    value_after(x, STEP, SETTLE)     mean of x over the window that ends at STEP + SETTLE
    time_10(x, STEP, SETTLE)         time after STEP at which x has covered 10 % of
    time_90(x, STEP, SETTLE)           its change from value_before to value_after (90 %)
    rise_time(x, STEP, SETTLE)       time_90 - time_10, the 10-90 % rise (or fall) time
    excursion_min(x, STEP, SETTLE)   min and max of x in [STEP, STEP + SETTLE]
    excursion_max(x, STEP, SETTLE)

e.g. ``value: "rise_time(swash_plate.phi, 0.15 s, 0.25 s)"``. A value may
also be the ratio of two figures, ``"FIGURE / FIGURE"`` (unit 1): the
upstroke/destroke asymmetry is ``"rise_time(x, 0.15 s, 0.25 s) / rise_time(x,
0.4 s, 0.2 s)"``. The tolerance ``order of magnitude`` passes a measured value
within a factor sqrt(10) (half a decade) of the expected one, and a tolerance
``[low, high]`` one inside these limits (in the check's unit; null leaves a
side open: ``[1, null]``). A quick run does
not reach the steps: a check that reads times after its end is left out of the
table and named in the report's notes.

Active-control figures of one run (hydronet.analysis.active_control, PUMP_MODEL.md
13.4), usable in any case: upstroke_slope(x) and destroke_slope(x), the largest
d(x)/dt and -d(x)/dt over the window (AC-2), slope_ratio(x) = their ratio;
dominant_order(x), the shaft order of the largest oscillation of x with the drift of
its mean removed (AC-0: 9 for a signal at f_r of a 9-piston pump); drift(x), the
largest change of the mean or the peak-to-peak of x between consecutive revolutions
of the window as a fraction of its peak-to-peak (ripple.periodic_steady: a periodic
window has at most 0.02; needs 2 revolutions).

Scans and references (the study of section 13.4). A case may carry a parameter grid
and an uncontrolled reference run:

    A1_real:
      circuit: A1_real.yaml
      simulate: {t_end: 1.0 s}
      scan: {active_control_amplitude: [0.1, 0.5], active_control_phase: "0..345 deg step 15"}
      reference: {active_control_amplitude: 0}
      checks:
        - {quantity: best p_d fundamental reduction, unit: "%", tolerance: [40, null],
           value: "largest(reduction(order(delivery.p, 9)))"}
        - {quantity: swash 1/2 ptp at that psi, unit: deg, at: {active_control_amplitude: 0.5},
           value: "at_largest(reduction(order(delivery.p, 9)), half_ptp(swash_plate.phi))"}

`scan:` maps run-time parameters of the circuit to a list of values (numbers in SI
or quantities) or a range "START..STOP [UNIT] step STEP" (STOP included); the runs
are every combination (the last parameter varies fastest). `reference:` gives the
run-time parameters of one more run, the uncontrolled run at the same operating
point (the circuit's defaults otherwise; not combined with the scan). All runs go
through hydronet.sweep: one compiled model, `workers` processes (default: all
cores), no recompilation. A check of such a case reads, for each scan point, an
expression of figures of that run:

    FIGURE               any figure above (mean(x), order(x, k), slope_ratio(x), ...)
    reduction(FIGURE)    1 - FIGURE / FIGURE of the reference run (unit "%" gives percent)
    change(FIGURE)       FIGURE - FIGURE of the reference run
    reference(FIGURE)    FIGURE of the reference run
    parameter(NAME)      the run's value of a parameter (SI), e.g. the scanned one
    case(OTHER, F)       F of the study case OTHER at the same scan point (OTHER must
                         scan no parameter this case does not, and run every point read)
    lesser(F, G), greater(F, G)   the smaller / larger of two (e.g. of two margins)
    F / G, F / QUANTITY  a ratio; the slash follows a closing parenthesis, so that a
                         constant keeps the slash of its unit: mean(m) / 868 kg/m^3

and takes it over the scan points with

    largest(F), smallest(F)              the largest / smallest value
    at_largest(F, G), at_smallest(F, G)  G at the point where F is largest / smallest

(a ratio of two of these is allowed). `at: {parameter: value or [values], ...}`
keeps only those scan points; an expression that reads one run with no largest(...)
around it needs `at:` to leave exactly one point. The row's note names the point
chosen ("at active_control_phase = 345 deg"; the axes `at:` fixes are left out). A
run that fails turns the rows that read it into errors naming the point. A quick
report does not run study cases (a scan is tens of runs over the full settle time):
it names each in a note instead. With an output folder, a study case writes
CASE_scan.csv, one line per run (reference first) with every figure read (SI); with
`plot: {parameter: value, ...}` it runs that point once more, keeps its trajectory
(CASE.csv) and hands it to hydronet.plots (an A1 case is drawn against case V1).

Output: with an output folder (`run_report(..., output=DIR)`, `hydronet report
FILE --output DIR`; the command's default is ./report_output/NAME, NAME the
report file's stem, or its folder's name when the stem is 'report', e.g.
./report_output/seed for circuits/seed/report.yaml) every case's result is
written as CASE.csv (time and the variables its checks and figures read, SI,
Result.to_csv) and the PNG figures of hydronet.plots beside them. Only those
variables travel back from the worker processes (`_kept_result`).
"""
from __future__ import annotations

import math
import re
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .analysis import ripple, steps
from .errors import HydronetError, Location, SchemaError, UnitError, did_you_mean
from .lang.source import load_yaml
from .units import parse_unit, registry, to_si

FIGURES = ("mean", "ptp", "half_ptp", "rms", "min", "max", "final", "order",
           # active-control figures of one run (hydronet.analysis.active_control, 13.4)
           "upstroke_slope", "destroke_slope", "slope_ratio", "dominant_order", "drift")
# figure -> its time arguments after the variable (hydronet.analysis.steps)
STEP_FIGURES = {"value_before": ("step time",),
                **{name: ("step time", "settle window") for name in (
                    "value_after", "time_10", "time_90", "rise_time", "excursion_min",
                    "excursion_max")}}
_CALL = re.compile(r"^\s*(?P<figure>\w+)\((?P<arguments>[^()]*)\)\s*$")
_FIGURE_HELP = ("write mean(name), ptp(name), half_ptp(name), rms(name), min(name), max(name), "
                "final(name), order(name, k), upstroke_slope(name), destroke_slope(name), "
                "slope_ratio(name), dominant_order(name), drift(name), value_before(name, STEP), "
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
    denominator: Check | None = None  # a ratio: this figure over the denominator's
    decades: bool = False             # tolerance 'order of magnitude': within 10**0.5
    bounds: tuple | None = None       # tolerance [low, high]: absolute limits, None is open
    expression: object = None         # a study case's check: its value over the scan
    case_name: str = ""               # ... the case it belongs to
    selection: dict | None = None     # ... its `at:` (axis index -> kept value indices)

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


@dataclass
class Case:
    name: str
    circuit: Path
    simulate: dict
    quick: dict
    window: dict
    checks: list
    doc: str = ""
    axes: list = field(default_factory=list)   # ScanAxis of `scan:` (empty: no scan)
    reference: dict | None = None              # `reference:` run-time parameters
    plot: dict | None = None                   # `plot:` run-time parameters of the run kept

    @property
    def study(self) -> bool:
        """A scan, a reference run, or both: run through hydronet.sweep."""
        return bool(self.axes) or self.reference is not None

    @property
    def runs(self) -> int:
        return math.prod(len(axis.texts) for axis in self.axes) + (self.reference is not None)


@dataclass
class Row:
    case: str
    check: Check
    measured: float | None
    verdict: bool | None
    note: str = ""
    skipped: bool = False   # a quick run ends before the times the check reads


@dataclass
class Report:
    title: str
    rows: list = field(default_factory=list)
    quick: bool = False
    cases: list = field(default_factory=list)     # the Case of every run
    results: dict = field(default_factory=dict)   # case name -> Result (kept variables only)
    files: list = field(default_factory=list)     # paths written by write_outputs
    notes: list = field(default_factory=list)     # figures skipped, and why
    scans: dict = field(default_factory=dict)     # study case name -> StudyRuns

    @property
    def passed(self) -> bool:
        return all(row.verdict is not False for row in self.rows) and all(
            row.measured is not None for row in self.rows)

    def table(self) -> str:
        header = ["case", "quantity", "measured", "paper", "expected", "tolerance", "unit",
                  "result"]
        lines = []
        for row in self.rows:
            check = row.check
            verdict = {True: "pass", False: "FAIL", None: "-"}[row.verdict]
            if row.measured is None:
                verdict = "ERROR"
            lines.append([row.case, check.quantity, _number(row.measured), _number(check.paper),
                          _number(check.expected), check.tolerance_text, check.unit,
                          verdict + (f" ({row.note})" if row.note else "")])
        widths = [max(len(h), *(len(line[k]) for line in lines)) if lines else len(h)
                  for k, h in enumerate(header)]
        text = [f"{self.title}" + (" (quick run: measured, not judged)" if self.quick else "")]
        for line in [header] + lines:
            text.append("  ".join(cell.ljust(w) for cell, w in zip(line, widths)).rstrip())
        return "\n".join(text)


def _number(value) -> str:
    return "" if value is None else f"{value:.4g}"


def load_report(path) -> tuple[str, list]:
    path = Path(path)
    raw = load_yaml(path)
    if raw.get("schema_version") != 1 or "report" not in raw:
        raise SchemaError("a report file starts with 'schema_version: 1' and 'report: title'",
                          location=raw.location())
    default_window = dict(raw.get("window") or {})
    cases = []
    for name, entry in (raw.get("cases") or {}).items():
        location = raw["cases"].location(name)
        if not isinstance(entry, dict) or "circuit" not in entry:
            raise SchemaError(f"case '{name}' has no 'circuit'", location=location,
                              fix="give the circuit file, relative to the report file")
        circuit = (path.parent / entry["circuit"]).resolve()
        window = {**default_window, **(entry.get("window") or {})}
        for key in ("shaft_speed", "pistons"):
            if key not in window:
                raise SchemaError(f"case '{name}' has no window {key}", location=location,
                                  fix="give window: {revolutions: 2, shaft_speed: 1500 rpm, "
                                      "pistons: 9} for the report or the case")
        axes = _scan_axes(entry["scan"], entry.location("scan")) if "scan" in entry else []
        reference = entry.get("reference")
        if "reference" in entry and not isinstance(reference, dict):
            raise SchemaError(f"case '{name}': 'reference' is a mapping of run-time parameters",
                              location=entry.location("reference"),
                              fix="write e.g. reference: {active_control_amplitude: 0}")
        reference = None if reference is None else dict(reference)
        plot = entry.get("plot")
        if "plot" in entry and not isinstance(plot, dict):
            raise SchemaError(f"case '{name}': 'plot' is a mapping of run-time parameters",
                              location=entry.location("plot"),
                              fix="write e.g. plot: {active_control_amplitude: 0.5, "
                                  "active_control_phase: 345 deg}")
        if plot is not None and not (axes or reference is not None):
            raise SchemaError(f"case '{name}': 'plot' chooses the run of a scan to keep, but "
                              "the case has no scan: or reference:",
                              location=entry.location("plot"),
                              fix="a case without a scan keeps its one run anyway: remove plot:")
        if axes or reference is not None:
            checks = [_study_check(item, name, axes, reference is not None, location)
                      for item in entry.get("checks") or []]
        else:
            checks = [_check(item, location) for item in entry.get("checks") or []]
        cases.append(Case(name, circuit, dict(entry.get("simulate") or {}),
                          dict(entry.get("quick") or {}), window, checks,
                          str(entry.get("doc", "")), axes, reference,
                          None if plot is None else dict(plot)))
    _validate_studies(cases)
    return str(raw["report"]), cases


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
    parts = _split_ratio(text) if parse else ["mean(placeholder)"]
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
                 location=location, denominator=denominator, decades=decades, bounds=bounds)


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


def _split_ratio(text: str) -> list:
    """'A / B' split at the slashes outside parentheses."""
    parts, depth, current = [], 0, ""
    for character in text:
        depth += {"(": 1, ")": -1}.get(character, 0)
        if character == "/" and depth == 0:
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
    if figure in FIGURES:
        if (figure == "order") != (len(rest) == 1) or len(rest) > 1 or (
                rest and not rest[0].isdigit()):
            raise SchemaError("order(name, k) takes a variable and a shaft order; the other "
                              "figures take a variable only", location=location)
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


def measure(result, check: Check, window: dict) -> float:
    """The figure of one check on one result, in the check's unit."""
    value = _figure_value(result, check, window)
    if check.denominator is not None:
        denominator = _figure_value(result, check.denominator, window)
        if denominator == 0:
            raise ValueError(f"the denominator of '{check.quantity}' is 0")
        value = value / denominator
    return value / registry.Quantity(1, parse_unit(check.unit)).to_base_units().magnitude


def _step_figure(result, check: Check, window: dict) -> float:
    """A step figure in SI (hydronet.analysis.steps); averages over the case's window."""
    shaft_speed = to_si(window["shaft_speed"], "rad/s", name="shaft_speed")
    averaging = int(window.get("revolutions", 2)) * 2 * math.pi / shaft_speed
    t, values, step = result.t, result[check.variable], check.step_time
    if check.figure == "value_before":
        return steps.value_before(t, values, step, averaging)
    if check.figure == "value_after":
        return steps.value_after(t, values, step, check.settle, averaging)
    if check.figure in ("excursion_min", "excursion_max"):
        low, high = steps.excursion(t, values, step, step + check.settle)
        return low if check.figure == "excursion_min" else high
    response = steps.step_response(t, values, step, check.settle, averaging)
    return {"time_10": response.time_low, "time_90": response.time_high,
            "rise_time": response.rise_time}[check.figure]


def _figure_value(result, check: Check, window: dict) -> float:
    """The figure of one check (its numerator, or its denominator), in SI."""
    if check.variable not in result:
        raise SchemaError(f"check '{check.quantity}' measures '{check.variable}', which the "
                          "result does not have." + did_you_mean(check.variable, result.names),
                          location=check.location)
    if check.figure in STEP_FIGURES:
        return _step_figure(result, check, window)
    values = result[check.variable]
    shaft_speed = to_si(window["shaft_speed"], "rad/s", name="shaft_speed")
    pistons = int(window["pistons"])
    revolutions = int(window.get("revolutions", 2))
    if check.figure == "final":
        value = float(values[-1])
    elif check.figure in ACTIVE_CONTROL_FIGURES:
        value = _active_control_figure(result.t, values, check.figure, shaft_speed, pistons,
                                       revolutions)
    else:
        metrics = ripple.ripple_metrics(result.t, values, shaft_speed, pistons, revolutions,
                                        orders=(check.order,) if check.order else ())
        value = {"mean": metrics.mean, "ptp": metrics.peak_to_peak,
                 "half_ptp": metrics.peak_to_peak / 2, "rms": metrics.rms,
                 "order": metrics.amplitudes.get(check.order)}.get(check.figure)
        if check.figure in ("min", "max"):
            window_values = values[result.t >= metrics.window.start_time]
            value = float(window_values.min() if check.figure == "min" else window_values.max())
    return value


ACTIVE_CONTROL_FIGURES = ("upstroke_slope", "destroke_slope", "slope_ratio", "dominant_order",
                          "drift")


def _active_control_figure(t, values, figure, shaft_speed, pistons, revolutions) -> float:
    """A figure of one run of the active-control study, in SI (PUMP_MODEL.md 10.5, 13.4).

    upstroke_slope / destroke_slope: max d(x)/dt and max -d(x)/dt over the window
    (AC-2), slope_ratio their ratio; dominant_order: the shaft order of the largest
    oscillation of x, drift removed (AC-0: N for a signal locked to f_r); drift: the
    largest change of the mean or of the peak-to-peak of x from one revolution of the
    window to the next, as a fraction of the window's peak-to-peak
    (ripple.periodic_steady: a periodic window has at most 0.02).
    """
    from .analysis import active_control
    if figure in ("upstroke_slope", "destroke_slope", "slope_ratio"):
        slopes = active_control.swash_slopes(t, values, shaft_speed, revolutions)
        if figure == "upstroke_slope":
            return slopes.max_upstroke_slope
        return slopes.max_destroke_slope if figure == "destroke_slope" else slopes.ratio
    if figure == "dominant_order":
        return float(active_control.order_lock(t, values, shaft_speed, pistons,
                                               revolutions).dominant_order)
    if revolutions < 2:
        raise ValueError("drift(name) compares consecutive revolutions: the window needs at "
                         "least 2")
    settled = ripple.periodic_steady(t, values, shaft_speed, revolutions)
    return max(settled.relative_mean_drift, settled.relative_peak_to_peak_drift)


def _run_case(case: Case, quick: bool, backend):
    from .model import load
    options = {**case.simulate, **(case.quick if quick else {})}
    window = dict(case.window)
    if "revolutions" in options:  # a quick run may judge fewer revolutions
        window["revolutions"] = options.pop("revolutions")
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
    from .model import load
    options = dict(case.simulate)
    options.pop("revolutions", None)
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


# ---------------------------------------------------------------- scans and references

# A study case (`scan:` and/or `reference:`) runs its circuit once per scan point and
# once for its reference through hydronet.sweep (one compiled model, all cores); its
# checks read figures over the scan. See the module doc for the syntax.
SCAN_REDUCERS = ("largest", "smallest")           # over the selected scan points
SCAN_SELECTORS = ("at_largest", "at_smallest")    # a figure where another is largest/smallest
REFERENCE_FUNCTIONS = ("reduction", "change", "reference")
PAIR_FUNCTIONS = ("lesser", "greater")          # the smaller / larger of two figures of a run
STUDY_FUNCTIONS = (*SCAN_REDUCERS, *SCAN_SELECTORS, *REFERENCE_FUNCTIONS, *PAIR_FUNCTIONS,
                   "case", "parameter")
_STUDY_CALL = re.compile(r"\b(" + "|".join(STUDY_FUNCTIONS) + r")\s*\(")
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


@dataclass(frozen=True)
class RunFigure:
    """A figure of one run (a leaf of a study check): figure(variable, ...) or parameter(name)."""

    figure: str
    variable: str
    order: int | None = None
    step_time: float | None = None
    settle: float | None = None

    def __str__(self) -> str:
        arguments = [self.variable] + ([str(self.order)] if self.order else []) + [
            f"{time:g} s" for time in (self.step_time, self.settle) if time is not None]
        return f"{self.figure}({', '.join(arguments)})"


@dataclass(frozen=True)
class Constant:
    value: float   # SI


@dataclass(frozen=True)
class Relative:
    """reduction / change / reference of a run figure against the case's reference run."""

    kind: str
    figure: RunFigure


@dataclass(frozen=True)
class OtherCase:
    """A figure of another study case at the same scan point."""

    case: str
    term: object


@dataclass(frozen=True)
class Quotient:
    numerator: object
    denominator: object


@dataclass(frozen=True)
class Pair:
    """lesser / greater of two figures of the same run (e.g. the worse of two margins)."""

    kind: str
    first: object
    second: object


@dataclass(frozen=True)
class OverScan:
    """largest / smallest of `value` over the scan, or `value` where `selector` is."""

    kind: str
    value: object
    selector: object = None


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


def _split_arguments(text: str) -> list:
    """Split at the commas outside parentheses."""
    parts, depth, current = [], 0, ""
    for character in text:
        depth += {"(": 1, ")": -1}.get(character, 0)
        if character == "," and depth == 0:
            parts.append(current)
            current = ""
        else:
            current += character
    return [part.strip() for part in parts + [current]]


def _balanced(text: str) -> bool:
    depth = 0
    for character in text:
        depth += {"(": 1, ")": -1}.get(character, 0)
        if depth < 0:
            return False
    return depth == 0


def _split_quotient(text: str) -> list:
    """'A / B' split at the slashes outside parentheses that follow a closing one, so
    that a constant's unit keeps its own: 'mean(x) / 868 kg/m^3'."""
    parts, depth, current = [], 0, ""
    for character in text:
        depth += {"(": 1, ")": -1}.get(character, 0)
        if character == "/" and depth == 0 and current.rstrip().endswith(")"):
            parts.append(current)
            current = ""
        else:
            current += character
    return parts + [current]


def _study_expression(text: str, value: str, location: Location):
    parts = _split_quotient(text)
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
    function, arguments = match.group("function"), _split_arguments(match.group("arguments"))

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


def _walk(node, inside=()):
    """(node, the node types enclosing it) for every node of a study expression."""
    yield node, inside
    children = {Quotient: lambda n: (n.numerator, n.denominator),
                OverScan: lambda n: (n.value,) + ((n.selector,) if n.selector else ()),
                OtherCase: lambda n: (n.term,), Relative: lambda n: (n.figure,),
                Pair: lambda n: (n.first, n.second)}
    for child in children.get(type(node), lambda n: ())(node):
        yield from _walk(child, inside + (type(node),))


def _reads_one_run(node) -> bool:
    """True when a part of the value reads a single run outside largest/smallest/at_*."""
    if isinstance(node, Quotient):
        return _reads_one_run(node.numerator) or _reads_one_run(node.denominator)
    if isinstance(node, Relative) and node.kind == "reference":
        return False   # the one reference run, whatever the scan point
    return not isinstance(node, (OverScan, Constant))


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
                  None, False, Location(), step_time=figure.step_time, settle=figure.settle)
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
    from .sweep import sweep
    options = {**case.simulate, **(case.quick if quick else {})}
    window = dict(case.window)
    if "revolutions" in options:
        window["revolutions"] = options.pop("revolutions")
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
    return value / registry.Quantity(1, parse_unit(check.unit)).to_base_units().magnitude, where


# ---------------------------------------------------------------- output folder

def _kept_result(result, case: Case):
    """A Result holding only the variables the checks and hydronet.plots read (all
    as outputs), small enough to send back from a worker process and to save."""
    import numpy as np

    from .plots import signal_names
    from .results import Result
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
    from .plots import PlotCase, write_figures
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
        options = {**case.simulate, **(case.quick if report.quick else {})}
        cases.append(PlotCase(case.name, result,
                              to_si(case.window["shaft_speed"], "rad/s", name="shaft_speed"),
                              int(case.window["pistons"]),
                              int(options.get("revolutions", case.window.get("revolutions", 2))),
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


__all__ = [
    "Case",
    "Check",
    "Report",
    "Row",
    "ScanAxis",
    "StudyRuns",
    "default_output_folder",
    "load_report",
    "measure",
    "measure_study",
    "run_report",
    "run_study",
    "write_outputs",
    "write_scan_csv",
]
