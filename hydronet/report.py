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
"""
from __future__ import annotations

import re
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .analysis import ripple
from .errors import HydronetError, Location, SchemaError, did_you_mean
from .lang.source import load_yaml
from .units import parse_unit, registry, to_si

FIGURES = ("mean", "ptp", "half_ptp", "rms", "min", "max", "final", "order")
_FIGURE = re.compile(r"^\s*(?P<figure>\w+)\(\s*(?P<name>[^,()\s]+)\s*(,\s*(?P<order>\d+)\s*)?\)\s*$")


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

    def judge(self, measured: float) -> bool | None:
        if self.expected is None or self.tolerance is None:
            return None
        allowed = self.tolerance * abs(self.expected) if self.relative else self.tolerance
        return abs(measured - self.expected) <= allowed

    @property
    def tolerance_text(self) -> str:
        if self.tolerance is None:
            return ""
        return f"±{self.tolerance * 100:g}%" if self.relative else f"±{self.tolerance:g}"


@dataclass
class Case:
    name: str
    circuit: Path
    simulate: dict
    quick: dict
    window: dict
    checks: list
    doc: str = ""


@dataclass
class Row:
    case: str
    check: Check
    measured: float | None
    verdict: bool | None
    note: str = ""


@dataclass
class Report:
    title: str
    rows: list = field(default_factory=list)
    quick: bool = False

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
        checks = [_check(item, location) for item in entry.get("checks") or []]
        cases.append(Case(name, circuit, dict(entry.get("simulate") or {}),
                          dict(entry.get("quick") or {}), window, checks,
                          str(entry.get("doc", ""))))
    return str(raw["report"]), cases


def _check(item, case_location) -> Check:
    location = item.location() if hasattr(item, "location") else case_location
    match = _FIGURE.match(str(item.get("value", "")))
    if not match or match.group("figure") not in FIGURES:
        raise SchemaError(f"check value '{item.get('value')}' is not a figure",
                          location=location,
                          fix="write mean(name), ptp(name), half_ptp(name), rms(name), "
                              "min(name), max(name), final(name) or order(name, k)")
    figure = match.group("figure")
    if (figure == "order") != (match.group("order") is not None):
        raise SchemaError("order(name, k) takes a variable and a shaft order; the other "
                          "figures take a variable only", location=location)
    unit = str(item.get("unit", ""))
    parse_unit(unit, location, "unit")
    tolerance, relative = item.get("tolerance"), False
    if isinstance(tolerance, str) and tolerance.strip().endswith("%"):
        tolerance, relative = float(tolerance.strip()[:-1]) / 100, True
    elif tolerance is not None:
        tolerance = float(tolerance)
    return Check(str(item.get("quantity", item["value"])), figure, match.group("name"),
                 int(match.group("order")) if match.group("order") else None, unit,
                 _float(item.get("paper")), _float(item.get("expected")), tolerance, relative,
                 location)


def _float(value):
    return None if value is None else float(value)


def measure(result, check: Check, window: dict) -> float:
    """The figure of one check on one result, in the check's unit."""
    if check.variable not in result:
        raise SchemaError(f"check '{check.quantity}' measures '{check.variable}', which the "
                          "result does not have." + did_you_mean(check.variable, result.names),
                          location=check.location)
    values = result[check.variable]
    shaft_speed = to_si(window["shaft_speed"], "rad/s", name="shaft_speed")
    pistons = int(window["pistons"])
    revolutions = int(window.get("revolutions", 2))
    if check.figure == "final":
        value = float(values[-1])
    else:
        metrics = ripple.ripple_metrics(result.t, values, shaft_speed, pistons, revolutions,
                                        orders=(check.order,) if check.order else ())
        value = {"mean": metrics.mean, "ptp": metrics.peak_to_peak,
                 "half_ptp": metrics.peak_to_peak / 2, "rms": metrics.rms,
                 "order": metrics.amplitudes.get(check.order)}.get(check.figure)
        if check.figure in ("min", "max"):
            window_values = values[result.t >= metrics.window.start_time]
            value = float(window_values.min() if check.figure == "min" else window_values.max())
    return value / registry.Quantity(1, parse_unit(check.unit)).to_base_units().magnitude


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
        return [Row(case.name, check, None, None, message) for check in case.checks]
    for check in case.checks:
        try:
            measured = measure(result, check, window)
        except (HydronetError, ValueError) as error:
            rows.append(Row(case.name, check, None, None, str(error).splitlines()[0]))
            continue
        rows.append(Row(case.name, check, measured, None if quick else check.judge(measured)))
    return rows


def run_report(path, *, quick: bool = False, cases=None, workers: int | None = None,
               backend=None) -> Report:
    title, all_cases = load_report(path)
    if cases:
        unknown = [c for c in cases if c not in {case.name for case in all_cases}]
        if unknown:
            raise SchemaError(f"the report has no case '{unknown[0]}'."
                              + did_you_mean(unknown[0], [c.name for c in all_cases]),
                              location=Location(str(path)))
        all_cases = [case for case in all_cases if case.name in cases]
    report = Report(title, quick=quick)
    workers = max(1, min(workers or 2, len(all_cases) or 1))
    if workers == 1:
        results = [_run_case(case, quick, backend) for case in all_cases]
    else:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            results = list(pool.map(_run_case, all_cases, [quick] * len(all_cases),
                                    [backend] * len(all_cases)))
    for rows in results:
        report.rows.extend(rows)
    return report


__all__ = ["run_report", "load_report", "measure", "Report", "Row", "Check", "Case"]
