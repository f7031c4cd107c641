"""Simulation results: time, every named variable, solver statistics.

``result["chamber.p"]`` works for states, computed variables, their aliases
(``orifice.a.p``), node names (``outlet.p``) and derivatives
(``der(chamber.p)``). Values are SI.
"""
from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import HydronetError, did_you_mean


class UnknownVariableError(HydronetError, KeyError):
    """A result was asked for a name it does not have."""

    __str__ = HydronetError.__str__


@dataclass
class SolverStatistics:
    method: str = ""
    steps: int = 0
    rhs_evaluations: int = 0
    jacobian_evaluations: int = 0
    lu_decompositions: int = 0
    solve_seconds: float = 0.0

    def __str__(self) -> str:
        return (f"{self.method}: {self.steps} steps, {self.rhs_evaluations} RHS and "
                f"{self.jacobian_evaluations} Jacobian evaluations, {self.lu_decompositions} LU "
                f"decompositions, {self.solve_seconds:.3f} s")


@dataclass
class Result:
    t: np.ndarray
    states: np.ndarray                 # (len(t), number of states)
    outputs: np.ndarray                # (len(t), number of outputs)
    state_names: tuple
    output_names: tuple
    aliases: dict                      # name -> (sign, representative)
    node_aliases: dict                 # 'outlet.p' -> variable name
    parameters: dict                   # name -> value used (SI)
    statistics: SolverStatistics = field(default_factory=SolverStatistics)
    status: str = "success"
    message: str = ""
    selected: tuple | None = None      # the circuit's simulation.outputs, written by to_csv
    not_kept: frozenset = frozenset()  # computed variables simulate(observables=...) left out

    def __post_init__(self):
        self._columns = {name: ("state", k) for k, name in enumerate(self.state_names)}
        self._columns.update({name: ("output", k) for k, name in enumerate(self.output_names)})

    @property
    def success(self) -> bool:
        return self.status == "success"

    @property
    def names(self) -> list[str]:
        """Every name this result can give (aliases of what it did not keep left out)."""
        kept = [n for n in (*self.aliases, *self.node_aliases) if self._kept(n)]
        return list(self.state_names) + list(self.output_names) + kept

    def _kept(self, name: str) -> bool:
        name = self.node_aliases.get(name, name)
        return self.aliases.get(name, (1.0, name))[1] not in self.not_kept

    def __contains__(self, name: str) -> bool:
        return (name in self._columns or name == "time"
                or ((name in self.aliases or name in self.node_aliases) and self._kept(name)))

    def __getitem__(self, name: str) -> np.ndarray:
        if name in ("time", "t"):
            return self.t
        sign, asked = 1.0, name
        if name in self.node_aliases:
            name = self.node_aliases[name]
        if name in self.aliases:
            sign, name = self.aliases[name]
        column = self._columns.get(name)
        if column is None and name in self.not_kept:
            raise UnknownVariableError(
                f"'{asked}' was computed but not kept: this result holds the states and the "
                f"{len(self.output_names)} observables that simulate(observables=...) named",
                fix=f"add '{asked}' to observables, or leave observables out to keep every one")
        if column is None:
            raise UnknownVariableError(f"the result has no variable '{name}'."
                                       + did_you_mean(name, self.names),
                                       fix="Result.names lists every name")
        kind, k = column
        values = self.states[:, k] if kind == "state" else self.outputs[:, k]
        return sign * values

    def final(self, name: str) -> float:
        return float(self[name][-1])

    def to_dataframe(self, names=None):
        try:
            import pandas
        except ImportError:
            raise HydronetError("to_dataframe() needs pandas, which is not installed",
                                fix="pip install pandas, or use Result.to_csv()") from None
        names = list(names or self.names)
        return pandas.DataFrame({"time": self.t, **{n: self[n] for n in names}})

    def to_csv(self, path, names=None) -> Path:
        """Write time and the named variables with an SI header (default: the
        circuit's simulation.outputs, else every state and computed variable)."""
        path = Path(path)
        names = list(names or self.selected or (list(self.state_names) + list(self.output_names)))
        columns = [self.t] + [self[n] for n in names]
        with path.open("w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["time"] + names)
            for row in zip(*columns):
                writer.writerow([repr(float(v)) for v in row])
        return path

    def summary(self) -> str:
        lines = [f"{self.status}: t = {self.t[0]:.6g} .. {self.t[-1]:.6g} s, {len(self.t)} points",
                 f"  {self.statistics}"]
        width = max((len(n) for n in self.state_names), default=0)
        for name in self.state_names:
            values = self[name]
            lines.append(f"  {name:<{width}}  start {values[0]:.6g}  end {values[-1]:.6g}  "
                         f"min {values.min():.6g}  max {values.max():.6g}")
        return "\n".join(lines)
