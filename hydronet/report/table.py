"""The outcome of a report run: one Row per check, and the Report that holds them,
the kept results and the notes, and prints the table.
"""
from __future__ import annotations

import textwrap
from dataclasses import dataclass, field

from .checks import Check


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
        """Every row measured, and inside its band or outside with an explanation
        (PUMP_MODEL section 12 A30: where this parameter set's physics says
        otherwise, the report shows the measured value and why)."""
        return all(row.verdict is not False or row.check.explanation for row in self.rows) \
            and all(row.measured is not None for row in self.rows)

    def table(self) -> str:
        header = ["case", "quantity", "measured", "paper", "expected", "tolerance", "unit",
                  "result"]
        lines = []
        explained = []
        for row in self.rows:
            check = row.check
            verdict = {True: "pass", False: "FAIL", None: "-"}[row.verdict]
            if row.verdict is False and check.explanation:
                explained.append(f"[{len(explained) + 1}] {row.case}, {check.quantity}: "
                                 f"{check.explanation}")
                verdict = f"outside, explained [{len(explained)}]"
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
        if explained:
            text += ["", "Rows outside their band, and why:"] + [
                textwrap.fill(item, width=100, subsequent_indent="    ") for item in explained]
        return "\n".join(text)


def _number(value) -> str:
    return "" if value is None else f"{value:.4g}"
