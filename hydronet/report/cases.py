"""The report file: its cases (circuit, simulation options, window, checks) and
`load_report`, which reads and validates it (grammar in the hydronet.report doc).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import SchemaError
from ..lang.source import load_yaml
from .checks import _check
from .study_grammar import _scan_axes, _study_check, _validate_studies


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

    def run_options(self, quick: bool) -> tuple[dict, dict]:
        """(simulate() options, measuring window) of a run: `quick:` over `simulate:` for a
        quick run, and its `revolutions` judged in the window instead of passed on."""
        options = {**self.simulate, **(self.quick if quick else {})}
        window = dict(self.window)
        if "revolutions" in options:  # a quick run may judge fewer revolutions
            window["revolutions"] = options.pop("revolutions")
        return options, window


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
