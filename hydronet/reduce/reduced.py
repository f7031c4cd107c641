"""The reduced system: an explicit ODE x' = f(t, x, p) as an ordered list of
steps, plus the observables. Output of the reduce stage, input of codegen."""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..network.flat import FlatParameter, FlatSystem, Origin


def der_symbol(name: str) -> sympy.Symbol:
    """The unknown standing for der(name) in the algebraic system."""
    return sympy.Symbol(f"der({name})", real=True)


@dataclass(frozen=True)
class State:
    name: str
    unit: str
    start: sympy.Expr | None
    nominal: float
    doc: str

    @property
    def symbol(self) -> sympy.Symbol:
        return sympy.Symbol(self.name, real=True)

    @property
    def derivative(self) -> sympy.Symbol:
        return der_symbol(self.name)


@dataclass(frozen=True)
class Assignment:
    """target = expression, explicitly solved from one equation."""

    target: sympy.Symbol
    expression: sympy.Expr
    origin: Origin


@dataclass(frozen=True)
class ImplicitBlock:
    """A strongly connected block solved numerically for its tearing variables.

    ``inner`` assignments compute the other unknowns of the block from the
    tearing variables; ``residuals`` must then vanish. A linear block is solved
    in one Newton step (exactly); a nonlinear one iterates.
    """

    tearing: tuple            # symbols
    inner: tuple              # Assignments, in order
    residuals: tuple          # (expression, Origin)
    linear: bool
    guesses: tuple            # start value expression (of parameters) per tearing variable
    nominals: tuple

    @property
    def origins(self) -> list:
        return [origin for _, origin in self.residuals] + [a.origin for a in self.inner]


@dataclass
class Statistics:
    variables: int = 0
    equations: int = 0
    aliases_removed: int = 0
    states: int = 0
    algebraic: int = 0
    blocks: int = 0
    block_sizes: list = field(default_factory=list)
    implicit_blocks: int = 0
    nonlinear_blocks: int = 0


@dataclass
class ReducedSystem:
    flat: FlatSystem
    states: list                      # State, in state-vector order
    parameters: list                  # FlatParameter, in parameter-vector order
    steps: list                       # Assignment | ImplicitBlock, in evaluation order
    aliases: dict                     # name -> (sign, representative name)
    observables: list                 # names of computed variables (not states), in order
    statistics: Statistics

    @property
    def parameter_index(self) -> dict:
        return {parameter.name: k for k, parameter in enumerate(self.parameters)}

    def free_parameters(self) -> list[FlatParameter]:
        return [p for p in self.parameters if p.binding is None]

    def __str__(self) -> str:
        s = self.statistics
        lines = [f"reduced system of {self.flat.name}",
                 f"  {s.variables} variables and {s.equations} equations; {s.aliases_removed} "
                 f"aliases removed; {s.states} states, {s.algebraic} algebraic unknowns",
                 f"  {s.blocks} blocks (sizes {sorted(set(s.block_sizes))}), "
                 f"{s.implicit_blocks} implicit ({s.nonlinear_blocks} nonlinear)", "", "states:"]
        for state in self.states:
            lines.append(f"  {state.name} [{state.unit or '1'}] start {state.start}")
        lines += ["", "evaluation order:"]
        for step in self.steps:
            if isinstance(step, Assignment):
                lines.append(f"  {step.target} := {step.expression}")
                lines.append(f"      # {step.origin}")
            else:
                kind = "linear" if step.linear else "nonlinear"
                lines.append(f"  solve {kind} block for {', '.join(map(str, step.tearing))}:")
                for inner in step.inner:
                    lines.append(f"    {inner.target} := {inner.expression}")
                for residual, origin in step.residuals:
                    lines.append(f"    0 = {residual}    # {origin}")
        if self.aliases:
            lines += ["", "aliases:"]
            for name, (sign, target) in self.aliases.items():
                lines.append(f"  {name} = {'-' if sign < 0 else ''}{target}")
        return "\n".join(lines)
