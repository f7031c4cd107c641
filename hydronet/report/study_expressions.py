"""The tree of a study check's value (hydronet.report, PUMP_MODEL.md 13.4 study).

A check of a case with `scan:` and/or `reference:` reads an expression of figures of
the scan's runs (syntax in the hydronet.report doc); hydronet.report.study_grammar
parses it into these nodes, hydronet.report.studies evaluates them. The study
function names live here too: a check of a plain case must not use them.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

SCAN_REDUCERS = ("largest", "smallest")           # over the selected scan points
SCAN_SELECTORS = ("at_largest", "at_smallest")    # a figure where another is largest/smallest
REFERENCE_FUNCTIONS = ("reduction", "change", "reference")
PAIR_FUNCTIONS = ("lesser", "greater")          # the smaller / larger of two figures of a run
STUDY_FUNCTIONS = (*SCAN_REDUCERS, *SCAN_SELECTORS, *REFERENCE_FUNCTIONS, *PAIR_FUNCTIONS,
                   "case", "parameter")
_STUDY_CALL = re.compile(r"\b(" + "|".join(STUDY_FUNCTIONS) + r")\s*\(")


@dataclass(frozen=True)
class RunFigure:
    """A figure of one run (a leaf of a study check): figure(variable, ...) or parameter(name)."""

    figure: str
    variable: str
    order: int | None = None
    step_time: float | None = None
    settle: float | None = None
    revolutions: int | None = None

    def __str__(self) -> str:
        counts = [count for count in (self.order, self.revolutions) if count]
        arguments = [self.variable] + [str(count) for count in counts] + [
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
