"""Component definitions: a validated file, with `extends` merged and
expressions parsed, checked on its own before any circuit exists.

`Definition` is what the network stage instantiates. The checks here are the
ones a file can fail alone: unknown names in equations, duplicate names,
ports of unknown domains, and local balance (a leaf has as many equations as
unknowns, counting one through variable per physical port as the node's).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy

from ..domains import DOMAINS
from ..errors import Location, SchemaError, StructureError, did_you_mean
from ..units import check_si, looks_like_quantity, to_si
from .expressions import TIME, parse_equation, parse_expression
from .schema import EquationSpec, FileSpec, PortSpec
from .tables import build_table, interp, interp_periodic, table_calls
from .source import Mapping, Sequence


@dataclass(frozen=True)
class Port:
    name: str
    domain: str
    unit: str
    doc: str
    location: Location

    @property
    def is_signal(self) -> bool:
        return DOMAINS[self.domain].is_signal

    def variable_names(self) -> list[str]:
        """Local names of the variables this port adds to a leaf component."""
        if self.is_signal:
            return [self.name]
        domain = DOMAINS[self.domain]
        return [f"{self.name}.{domain.across}", f"{self.name}.{domain.through}"]


@dataclass(frozen=True)
class Parameter:
    name: str
    unit: str
    default: Any
    min: float | None
    max: float | None
    doc: str
    structural: bool
    location: Location


@dataclass(frozen=True)
class Table:
    """A declared table: its default points (a TableData, SI) and column units."""

    name: str
    units: tuple
    data: Any
    doc: str
    location: Location


@dataclass(frozen=True)
class Variable:
    name: str
    unit: str
    start: Any
    nominal: float | None
    doc: str
    location: Location


@dataclass(frozen=True)
class Equation:
    name: str
    residual: sympy.Expr
    text: str
    doc: str
    location: Location
    defined_in: str


@dataclass(frozen=True)
class Instance:
    name: str
    type: str
    count: Any
    modifications: dict
    doc: str
    location: Location
    modification_locations: dict


@dataclass(frozen=True)
class Node:
    name: str
    members: tuple
    location: Location


@dataclass(frozen=True)
class Function:
    name: str
    args: tuple
    expr: sympy.Expr
    unit: str
    doc: str
    location: Location


@dataclass
class Definition:
    type_name: str
    kind: str  # "component", "fluid" or "circuit"
    name: str
    file: str
    doc: str
    partial: bool
    extends: list = field(default_factory=list)
    ports: dict = field(default_factory=dict)
    parameters: dict = field(default_factory=dict)
    tables: dict = field(default_factory=dict)
    variables: dict = field(default_factory=dict)
    equations: list = field(default_factory=list)
    components: dict = field(default_factory=dict)
    nodes: dict = field(default_factory=dict)
    functions: dict = field(default_factory=dict)
    fluid: Any = None
    fluid_location: Location | None = None
    simulation: Any = None
    simulation_location: Location | None = None
    location: Location = Location()

    @property
    def is_composite(self) -> bool:
        return bool(self.components)

    def local_names(self) -> set:
        names = set(self.parameters) | set(self.variables)
        for port in self.ports.values():
            names.update(port.variable_names())
        return names


_NAME_OK = __import__("re").compile(r"^[A-Za-z][A-Za-z0-9_]*$")


def _check_name(name: str, location: Location, what: str) -> None:
    if not _NAME_OK.match(name) or name in ("time", "pi", "fluid", "index", "count", "der"):
        raise SchemaError(f"'{name}' cannot be the name of a {what}", location=location,
                          fix="use letters, digits and '_', starting with a letter, "
                              "and none of time, pi, fluid, index, count, der")


def build_definition(spec: FileSpec, raw: Mapping, type_name: str, parents: list) -> Definition:
    """A Definition from a validated file and its already built parents."""
    kinds = [key for key in ("component", "fluid", "circuit")
             if getattr(spec, key) is not None and not (key == "fluid" and spec.circuit)]
    if len(kinds) != 1:
        raise SchemaError("a file declares exactly one of 'component:', 'fluid:' or 'circuit:'",
                          location=raw.location(),
                          fix="start the file with 'component: Name' (or fluid:/circuit:)")
    kind = kinds[0]
    name = getattr(spec, kind) if kind != "circuit" else spec.circuit
    if kind == "fluid" and not isinstance(name, str):
        raise SchemaError("'fluid:' in a fluid file is its name", location=raw.location("fluid"))
    definition = Definition(type_name=type_name, kind=kind, name=name, file=raw.file,
                            doc=spec.doc.strip(), partial=spec.partial,
                            extends=list(spec.extends),
                            # the 'component:' (or circuit:/fluid:) line names the file's
                            # subject (fix: whole-file errors pointed at line 1)
                            location=raw.location(kind) if kind in raw else raw.location())
    if kind == "circuit":
        definition.fluid = spec.fluid
        definition.fluid_location = raw.location("fluid") if "fluid" in raw else None
        definition.simulation = spec.simulation
        definition.simulation_location = raw.location("simulation") if "simulation" in raw else None
    for parent in parents:
        _merge(definition, parent, raw.location("extends"))
    _add_own(definition, spec, raw)
    check_definition(definition)
    return definition


def _merge(child: Definition, parent: Definition, location: Location) -> None:
    if not parent.partial and parent.kind == "component" and parent.is_composite:
        raise SchemaError(f"cannot extend the composite '{parent.type_name}'", location=location)
    child.ports.update(parent.ports)
    child.parameters.update(parent.parameters)
    child.tables.update(parent.tables)
    child.variables.update(parent.variables)
    child.equations.extend(parent.equations)
    child.components.update(parent.components)
    child.nodes.update(parent.nodes)
    child.functions.update(parent.functions)


def _add_own(definition: Definition, spec: FileSpec, raw: Mapping) -> None:
    sections = {key: raw.get(key, Mapping()) for key in
                ("ports", "parameters", "tables", "variables", "components", "nodes",
                 "functions")}

    def where(section: str, key: str) -> Location:
        mapping = sections[section]
        return mapping.location(key) if isinstance(mapping, Mapping) else raw.location(section)

    for port_name, port in spec.ports.items():
        location = where("ports", port_name)
        _check_name(port_name, location, "port")
        if isinstance(port, str):
            if port not in DOMAINS:
                raise SchemaError(f"port '{port_name}' has unknown domain '{port}'."
                                  + did_you_mean(port, DOMAINS), location=location,
                                  fix="domains: " + ", ".join(DOMAINS))
            port = PortSpec(domain=port)
        definition.ports[port_name] = Port(port_name, port.domain, port.unit, port.doc, location)

    for parameter_name, parameter in spec.parameters.items():
        location = where("parameters", parameter_name)
        _check_name(parameter_name, location, "parameter")
        inherited = definition.parameters.get(parameter_name)
        if inherited is not None and inherited.unit != parameter.unit:
            raise SchemaError(f"parameter '{parameter_name}' redeclares the unit of "
                              f"'{inherited.unit}' as '{parameter.unit}'", location=location,
                              fix="keep the inherited unit; only the default may change")
        check_si(parameter.unit, location, parameter_name)
        if isinstance(parameter.default, (int, float, str)) and (
                not isinstance(parameter.default, str) or looks_like_quantity(parameter.default)):
            to_si(parameter.default, parameter.unit, location=location, name=parameter_name)
        definition.parameters[parameter_name] = Parameter(
            parameter_name, parameter.unit, parameter.default, parameter.min, parameter.max,
            parameter.doc or (inherited.doc if inherited else ""), parameter.structural, location)

    for table_name, table in spec.tables.items():
        location = where("tables", table_name)
        _check_name(table_name, location, "table")
        if table_name in definition.parameters:
            raise SchemaError(f"'{table_name}' is both a parameter and a table",
                              location=location, fix="rename one of them")
        entry = sections["tables"].get(table_name)
        rows = entry.get("points") if isinstance(entry, Mapping) else None
        row_lines = rows.line_of if isinstance(rows, Sequence) else None
        data = build_table(table_name, table.points, table.unit,
                           entry.location("points") if isinstance(entry, Mapping) else location,
                           definition.type_name, row_lines)
        definition.tables[table_name] = Table(table_name, data.units, data,
                                              table.doc.strip(), location)

    for variable_name, variable in spec.variables.items():
        location = where("variables", variable_name)
        _check_name(variable_name, location, "variable")
        check_si(variable.unit, location, variable_name)
        definition.variables[variable_name] = Variable(variable_name, variable.unit, variable.start,
                                                       variable.nominal, variable.doc, location)

    raw_equations = raw.get("equations", [])
    for position, equation in enumerate(spec.equations):
        item = raw_equations[position] if position < len(raw_equations) else None
        location = item.location() if isinstance(item, Mapping) else raw.location("equations")
        if not isinstance(item, Mapping) and isinstance(raw_equations, Sequence):
            location = Location(raw.file, raw_equations.line_of(position))
        if isinstance(equation, str):
            equation = EquationSpec(eq=equation)
        residual = parse_equation(equation.eq, location)
        name = equation.name or f"equation {len(definition.equations) + 1}"
        definition.equations.append(Equation(name, residual, equation.eq, equation.doc, location,
                                             definition.type_name))

    for instance_name, entry in spec.components.items():
        location = where("components", instance_name)
        _check_name(instance_name, location, "component instance")
        entry_raw = sections["components"].get(instance_name)
        if "type" not in entry or not isinstance(entry["type"], str):
            raise SchemaError(f"component '{instance_name}' has no 'type'", location=location,
                              fix="write e.g. 'type: hydraulic/Volume'")
        modifications = {key: value for key, value in entry.items()
                         if key not in ("type", "count", "doc")}
        lines = {key: (entry_raw.location(key) if isinstance(entry_raw, Mapping) else location)
                 for key in modifications}
        definition.components[instance_name] = Instance(
            instance_name, entry["type"], entry.get("count"), modifications,
            str(entry.get("doc", "")), location, lines)

    for node_name, members in spec.nodes.items():
        location = where("nodes", node_name)
        _check_name(node_name, location, "node")
        definition.nodes[node_name] = Node(node_name, tuple(members), location)

    for function_name, function in spec.functions.items():
        location = where("functions", function_name)
        expr = parse_expression(function.expr, location, f"function '{function_name}'")
        definition.functions[function_name] = Function(function_name, tuple(function.args), expr,
                                                       function.unit, function.doc, location)


def _names_in(expr: sympy.Expr) -> set:
    names = {str(s) for s in expr.free_symbols if s != TIME}
    for function in expr.atoms(sympy.Function):
        if type(function).__name__.startswith("fluid."):
            names.add(type(function).__name__)
    return names


def check_definition(definition: Definition) -> None:
    """Checks a file can fail on its own: names, node members, balance."""
    if definition.kind == "fluid":
        _check_fluid(definition)
        return
    own = definition.local_names()
    subs = set(definition.components)
    for equation in definition.equations:
        _check_table_calls(definition, equation)
        residual = equation.residual.replace(
            lambda e: isinstance(e, (interp, interp_periodic)),
            lambda e: e.func(sympy.Integer(0), *e.args[1:]))
        for name in sorted(_names_in(residual)):
            if name in definition.tables:
                raise SchemaError(
                    f"equation '{equation.name}' uses the table '{name}' as a value",
                    location=equation.location,
                    fix=f"read a table with interp({name}, x) or "
                        f"interp_periodic({name}, x, period)")
            head = name.split(".")[0].split("[")[0]
            if name in own or name.startswith("fluid.") or head in subs:
                continue
            raise SchemaError(
                f"equation '{equation.name}' uses '{name}', which is not a parameter, variable "
                f"or port variable of {definition.name}." + did_you_mean(name, own),
                location=equation.location,
                fix="declare it under 'variables:' or 'parameters:', or fix the spelling")
    for node in definition.nodes.values():
        if len(node.members) < 2 and not definition.partial:
            raise SchemaError(f"node '{node.name}' joins fewer than two ports",
                              location=node.location, fix="list at least two ports, or remove it")
        for member in node.members:
            head = member.split(".")[0].split("[")[0]
            if head not in subs and member not in definition.ports:
                raise SchemaError(
                    f"node '{node.name}' names '{member}', which is neither a port of "
                    f"{definition.name} nor a port of one of its components."
                    + did_you_mean(head, subs | set(definition.ports)),
                    location=node.location,
                    fix="write members as instance.port, e.g. orifice.a")
    if definition.partial:
        return
    if definition.is_composite:
        connected = {m for node in definition.nodes.values() for m in node.members}
        for port in definition.ports.values():
            if port.name not in connected:
                raise StructureError(f"port '{port.name}' of {definition.name} is not connected "
                                     "to anything inside it", location=port.location,
                                     fix=f"add '{port.name}' to one of its nodes")
        expected = len(definition.variables)
        if len(definition.equations) != expected:
            raise StructureError(
                f"{definition.name} has {len(definition.equations)} equations of its own for "
                f"{expected} variables of its own", location=definition.location,
                fix="a composite needs one equation per variable it declares")
        return
    _check_balance(definition)


def _check_table_calls(definition: Definition, equation) -> None:
    for call in table_calls(equation.residual):
        name = str(call.args[0])
        if name not in definition.tables:
            raise SchemaError(
                f"equation '{equation.name}' calls {call.func.__name__}({name}, ...), but "
                f"{definition.name} has no table '{name}'."
                + did_you_mean(name, definition.tables),
                location=equation.location,
                fix="declare it under 'tables:' (unit: [x unit, y unit], points: "
                    "[[x0, y0], ...]), or fix the spelling"
                    + (f"; tables: {', '.join(definition.tables)}" if definition.tables else ""))


def _check_balance(definition: Definition) -> None:
    physical = [p for p in definition.ports.values() if not p.is_signal]
    outputs = [p for p in definition.ports.values() if p.domain == "output"]
    unknowns = len(definition.variables) + len(outputs) + len(physical)
    equations = len(definition.equations)
    if equations == unknowns:
        return
    counted = (f"{len(definition.variables)} variables + {len(outputs)} signal outputs + "
               f"{len(physical)} physical ports (one through variable each is set by its node)")
    if equations < unknowns:
        fix = "add the missing equation(s), or declare a variable as a parameter"
    else:
        fix = "remove the extra equation(s), or declare the variable they determine"
    raise StructureError(
        f"{definition.name} is not balanced: {equations} equations for {unknowns} unknowns "
        f"({counted})", location=definition.location, fix=fix)


def _check_fluid(definition: Definition) -> None:
    known = set(definition.parameters) | set(definition.functions)
    for function in definition.functions.values():
        for name in sorted(_names_in(function.expr)):
            short = name.removeprefix("fluid.")
            if name in function.args or short in known:
                continue
            raise SchemaError(f"function '{function.name}' uses '{name}', which is neither an "
                              "argument nor a parameter or function of the fluid."
                              + did_you_mean(short, known | set(function.args)),
                              location=function.location)
