"""Every error a user can cause, as one family of exceptions.

Each class inherits both `HydronetError` and the builtin that fits, so
``except ValueError`` still works for callers that do not know hydronet.
Fields are attributes; the message is built in ``__str__`` from them, and
every error pickles (sweep workers send them back across processes).

A message says what went wrong, where (file:line, instance, node), why, and
what to do about it.
"""
from __future__ import annotations

import difflib
from dataclasses import dataclass
from typing import Iterable


@dataclass(frozen=True)
class Location:
    """Where something was written: a file and, where known, a line."""

    file: str | None = None
    line: int | None = None

    def __str__(self) -> str:
        if self.file is None:
            return "<input>"
        return f"{self.file}:{self.line}" if self.line else str(self.file)


def did_you_mean(name: str, candidates: Iterable[str]) -> str:
    """' Did you mean X?' for the closest candidate, or ''."""
    close = difflib.get_close_matches(name, sorted(set(candidates)), n=3, cutoff=0.6)
    if not close:
        return ""
    return " Did you mean " + " or ".join(repr(c) for c in close) + "?"


class HydronetError(Exception):
    """Base of all hydronet errors: what, where, and what to do."""

    def __init__(self, what: str, *, location: Location | None = None,
                 instance: str | None = None, fix: str | None = None):
        super().__init__(what, location, instance, fix)
        self.what = what
        self.location = location
        self.instance = instance
        self.fix = fix

    def __reduce__(self):
        return (_rebuild, (type(self), self.__dict__.copy()))

    def __str__(self) -> str:
        parts = []
        if self.location is not None:
            parts.append(f"{self.location}: ")
        if self.instance:
            parts.append(f"in '{self.instance}': ")
        parts.append(self.what)
        if self.fix:
            parts.append(f"\n  Fix: {self.fix}")
        return "".join(parts)


def _rebuild(cls, state):
    error = cls.__new__(cls)
    Exception.__init__(error, state.get("what"))
    error.__dict__.update(state)
    return error


class FileFormatError(HydronetError, ValueError):
    """The file is not valid YAML, or not a hydronet file of the expected shape."""


class SchemaError(HydronetError, ValueError):
    """A key is missing, unknown or of the wrong type."""


class ExpressionError(HydronetError, ValueError):
    """An expression uses syntax or names hydronet does not allow."""


class UnitError(HydronetError, ValueError):
    """A quantity has the wrong dimension or cannot be parsed."""


class LibraryError(HydronetError, LookupError):
    """A component type cannot be found on the library path."""


class NetworkError(HydronetError, ValueError):
    """A port is unknown, unconnected, or joined to a port of another domain."""


class StructureError(HydronetError, ValueError):
    """The equations do not determine the variables (too many, too few, high index)."""


class ParameterError(HydronetError, KeyError):
    """A parameter name or value given at run time is not acceptable."""

    __str__ = HydronetError.__str__


class SimulationError(HydronetError, RuntimeError):
    """The solver stopped before t_end. Carries the partial result.

    ``t_reached`` is the last accepted time, ``worst_states`` the states that
    grew fastest or became non-finite, ``partial`` the Result up to then.
    """

    def __init__(self, what: str, *, t_reached: float, worst_states=(), partial=None,
                 **kwargs):
        super().__init__(what, **kwargs)
        self.t_reached = t_reached
        self.worst_states = list(worst_states)
        self.partial = partial

    def __str__(self) -> str:
        text = super().__str__()
        if self.worst_states:
            shown = ", ".join(f"{name} = {value:.6g}" for name, value in self.worst_states)
            text += f"\n  Last state: t = {self.t_reached:.6g} s; {shown}"
        return text



class AlgebraicLoopError(SimulationError, ArithmeticError):
    """A nonlinear algebraic loop failed to converge during simulation.

    A SimulationError (it carries ``t_reached``, ``worst_states`` and the
    ``partial`` result) whose location and instance are those of the loop's
    residual equation. (Fix: it used to be defined but never raised; a loop
    that did not converge surfaced as a plain SimulationError.)
    """


class HydronetWarning(UserWarning):
    """Something hydronet handled but the user should know about."""


class HighIndexWarning(HydronetWarning):
    """Parts whose states are joined without a resistance; hydronet merged them."""
