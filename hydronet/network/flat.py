"""The flat system: every variable, parameter and equation of a circuit, each
with the place it came from. Output of the network stage, input of reduce."""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from ..errors import Location, ParameterError
from ..lang.expressions import evaluate


@dataclass(frozen=True)
class Origin:
    """Where a flat equation or variable came from."""

    instance: str      # hierarchical instance name, '' for the circuit itself
    component: str     # the component type (library path) or 'node'
    item: str          # equation name, variable name or 'node outlet'
    location: Location
    text: str = ""     # the equation as written

    def __str__(self) -> str:
        who = self.instance or "<circuit>"
        return f"{who} ({self.component}) {self.item} at {self.location}"


@dataclass(frozen=True)
class FlatVariable:
    name: str
    unit: str
    start: sympy.Expr | None
    nominal: float
    doc: str
    kind: str          # 'variable', 'across', 'through', 'signal'
    origin: Origin

    @property
    def symbol(self) -> sympy.Symbol:
        return sympy.Symbol(self.name, real=True)


@dataclass(frozen=True)
class FlatParameter:
    name: str
    unit: str
    value: float | None            # a number, or None when bound to an expression
    binding: sympy.Expr | None     # expression of other flat parameters
    minimum: float | None
    maximum: float | None
    doc: str
    location: Location
    structural: bool = False

    @property
    def symbol(self) -> sympy.Symbol:
        return sympy.Symbol(self.name, real=True)


@dataclass(frozen=True)
class FlatEquation:
    residual: sympy.Expr
    origin: Origin


@dataclass(frozen=True)
class SimulationSettings:
    t_start: float = 0.0
    t_end: float = 1.0
    method: str = "BDF"
    rtol: float = 1e-6
    atol: float = 1e-6
    max_step: float | None = None
    output_interval: float | None = None
    outputs: tuple | None = None


@dataclass
class FlatSystem:
    name: str
    file: str
    variables: dict = field(default_factory=dict)     # name -> FlatVariable
    parameters: dict = field(default_factory=dict)    # name -> FlatParameter
    equations: list = field(default_factory=list)     # FlatEquation
    node_aliases: dict = field(default_factory=dict)  # 'outlet.p' -> variable name
    simulation: SimulationSettings = field(default_factory=SimulationSettings)

    def summary(self) -> "FlatSummary":
        return FlatSummary(self.name, self.file, self.parameters, self.node_aliases,
                           self.simulation)

    def parameter_values(self) -> dict:
        """{symbol: number} for every parameter, bound ones evaluated in order."""
        values: dict = {}
        pending = list(self.parameters.values())
        while pending:
            remaining = []
            for parameter in pending:
                if parameter.value is not None:
                    values[parameter.symbol] = sympy.Float(parameter.value)
                elif parameter.binding.free_symbols <= set(values):
                    # float arithmetic, not sympy's (fix: float(binding.xreplace(...))
                    # could run for ever on e.g. sin(exp(pi**100)))
                    try:
                        number = evaluate(parameter.binding, values)
                    except ValueError as error:
                        raise ParameterError(
                            f"parameter '{parameter.name}' = {parameter.binding} does not "
                            f"evaluate to a finite real number: {error}",
                            location=parameter.location,
                            fix="check its expression and the values it uses") from None
                    values[parameter.symbol] = sympy.Float(number)
                else:
                    remaining.append(parameter)
            if len(remaining) == len(pending):
                raise ValueError("parameter bindings form a cycle")  # flatten rejects this
            pending = remaining
        return values

    def __str__(self) -> str:
        lines = [f"flat system of {self.name} ({self.file})",
                 f"  {len(self.variables)} variables, {len(self.equations)} equations, "
                 f"{len(self.parameters)} parameters", "", "parameters:"]
        for parameter in self.parameters.values():
            value = (f"{parameter.value:.10g}" if parameter.value is not None
                     else f"= {parameter.binding}")
            lines.append(f"  {parameter.name} {value} [{parameter.unit or '1'}]")
        lines += ["", "variables:"]
        for variable in self.variables.values():
            start = f"  start {variable.start}" if variable.start is not None else ""
            lines.append(f"  {variable.name} [{variable.unit or '1'}]{start}")
        lines += ["", "equations:"]
        for equation in self.equations:
            lines.append(f"  0 = {equation.residual}")
            lines.append(f"      # {equation.origin}")
        return "\n".join(lines)


@dataclass(frozen=True)
class FlatSummary:
    """What a compiled model needs of its flat system to simulate (the load
    cache keeps it, hydronet/load_cache.py): the parameters, for run-time
    overrides and their messages, the node names and the simulation settings.
    A FlatSystem has the same attributes."""

    name: str
    file: str
    parameters: dict
    node_aliases: dict
    simulation: SimulationSettings
