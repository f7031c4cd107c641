"""Instantiate a circuit: expand arrays, bind parameters, connect nodes.

The result is a `FlatSystem` of hierarchically named variables
(``pump.piston[3].p``), parameters bound to numbers or to expressions of
other parameters, and equations that each keep their origin.

Connections follow Modelica: across variables are equal at a node and
through variables sum to zero. A composite's own port is not a variable: it
stands for the inner node it is connected to, so nodes at different levels
of the hierarchy merge into one connection set (networkx connected
components over the graph of ports and node names).
"""
from __future__ import annotations

import re

import networkx as nx
import sympy
from sympy.core.function import AppliedUndef

from ..domains import DOMAINS
from ..errors import (ExpressionError, HydronetError, Location, NetworkError, ParameterError,
                      SchemaError, UnitError, did_you_mean)
from ..lang.definitions import Definition, Instance
from ..lang.expressions import TIME, evaluate, parse_expression, symbol
from ..lang.library import Library
from ..lang.tables import TableData, build_table, interp, interp_periodic, table_calls
from ..units import check_si, looks_like_quantity, to_si
from .flat import FlatEquation, FlatParameter, FlatSystem, FlatVariable, Origin, SimulationSettings

MAX_COUNT = 10_000
MAX_DEPTH = 32
MAX_FLUID_NESTING = 16
_MEMBER = re.compile(r"^(?P<instance>[A-Za-z][A-Za-z0-9_]*)(\[(?P<index>\*|\d+)\])?"
                     r"(\.(?P<port>[A-Za-z][A-Za-z0-9_]*))?$")


def join(path: str, name: str) -> str:
    return f"{path}.{name}" if path else name


class Flattener:
    """Builds one FlatSystem from a circuit definition."""

    def __init__(self, library: Library, overrides: dict | None = None):
        self.library = library
        self.overrides = dict(overrides or {})
        self.used_overrides: set = set()
        self.system: FlatSystem | None = None
        self.graph = nx.Graph()          # connection points and node names
        self.points: dict = {}           # flat port name -> (Port, is_leaf, instance path, type)
        self.fluid: Definition | None = None
        self.fluid_path = "fluid"
        self._fluid_expanded: dict = {}   # a type's equation -> its fluid calls expanded
        self.numeric_cache: dict = {}
        self.instance_locations: dict = {}  # flat instance name -> where it is declared
        self.tables: dict = {}           # flat table name -> TableData (SI points)

    # ----------------------------------------------------------------- entry
    def flatten(self, circuit: Definition) -> FlatSystem:
        if circuit.kind != "circuit":
            raise SchemaError(f"'{circuit.file}' is a {circuit.kind} file, not a circuit",
                              location=circuit.location,
                              fix="load a circuit file (one that starts with 'circuit:')")
        if circuit.ports:
            port = next(iter(circuit.ports.values()))
            raise SchemaError("a circuit has no ports of its own", location=port.location,
                              fix="make it a component, or move the port into a part")
        self.system = FlatSystem(name=circuit.name, file=circuit.file)
        self._instantiate_fluid(circuit)
        self.instantiate(circuit, "", {}, {}, {}, depth=0)
        self._connect()
        self._check_symbols()
        self._check_parameter_cycles()
        self._check_overrides_used()
        self.system.simulation = self._simulation(circuit)
        return self.system

    # ----------------------------------------------------------------- fluid
    def _instantiate_fluid(self, circuit: Definition) -> None:
        spec = circuit.fluid if circuit.fluid is not None else "fluids/Liquid"
        location = circuit.fluid_location or circuit.location
        modifications = {}
        if isinstance(spec, dict):
            if "type" not in spec:
                raise SchemaError("'fluid:' needs a 'type'", location=location,
                                  fix="write e.g. 'fluid: {type: fluids/Liquid}'")
            modifications = {k: v for k, v in spec.items() if k != "type"}
            spec = spec["type"]
        fluid = self.library.definition(spec, location)
        if fluid.kind != "fluid":
            raise SchemaError(f"'{spec}' is a {fluid.kind}, not a fluid", location=location,
                              fix="name a file that starts with 'fluid:', e.g. fluids/Liquid")
        self.fluid = fluid
        self._bind_parameters(fluid, self.fluid_path, modifications,
                              {k: location for k in modifications}, {}, "fluid")

    def _expand_fluid_calls(self, expr: sympy.Expr, location: Location, depth: int = 0):
        calls = sorted((a for a in expr.atoms(AppliedUndef)
                        if type(a).__name__.startswith("fluid.")), key=sympy.default_sort_key)
        if not calls:
            return expr
        if depth > MAX_FLUID_NESTING:
            raise SchemaError("fluid functions call each other too deeply (a cycle?)",
                              location=location)
        mapping = {}
        for call in calls:
            name = type(call).__name__.removeprefix("fluid.")
            function = self.fluid.functions.get(name)
            if function is None:
                raise SchemaError(f"the fluid {self.fluid.name} has no function '{name}'."
                                  + did_you_mean(name, self.fluid.functions), location=location,
                                  fix="functions of this fluid: " + ", ".join(self.fluid.functions))
            if len(call.args) != len(function.args):
                raise SchemaError(f"fluid.{name}() takes {len(function.args)} arguments "
                                  f"({', '.join(function.args)}), got {len(call.args)}",
                                  location=location)
            replacements = {symbol(arg): value for arg, value in zip(function.args, call.args)}
            replacements.update({symbol(p): symbol(join(self.fluid_path, p))
                                 for p in self.fluid.parameters})
            body = function.expr.xreplace(replacements)
            mapping[call] = self._expand_fluid_calls(body, function.location, depth + 1)
        return self._expand_fluid_calls(expr.xreplace(mapping), location, depth + 1)

    # ------------------------------------------------------------ parameters
    def _value(self, raw, unit: str, scope: dict, location: Location, name: str, where: str):
        """(number, None) or (None, expression) for a parameter value as written."""
        if isinstance(raw, bool) or raw is None or isinstance(raw, (list, dict)):
            raise SchemaError(f"'{name}' must be a number, a quantity or an expression, "
                              f"got {raw!r}", location=location, instance=where)
        if isinstance(raw, (int, float)) or looks_like_quantity(str(raw)):
            try:
                return to_si(raw, unit, location=location, name=name), None
            except UnitError as error:
                error.instance = error.instance or where or "<circuit>"
                raise
        try:
            expr = parse_expression(str(raw), location, f"value of '{name}'")
        except ExpressionError as error:  # fix: name the instance, as for a UnitError
            error.instance = error.instance or where or "<circuit>"
            raise
        if expr.has(interp, interp_periodic):
            raise SchemaError(f"the value of '{name}' reads a table; tables can be read in "
                              "equations only", location=location, instance=where or "<circuit>",
                              fix="declare a variable with an equation 'v == interp(table, x)'")
        unknown = sorted(str(s) for s in expr.free_symbols if str(s) not in scope)
        if unknown:
            raise SchemaError(f"the value of '{name}' uses '{unknown[0]}', which is not a "
                              "parameter here." + did_you_mean(unknown[0], scope),
                              location=location, instance=where,
                              fix="parameter values may use the parameters of the enclosing "
                                  "component, and index/count inside an array")
        if expr.atoms(sympy.Function) - expr.atoms(sympy.Piecewise):
            for function in expr.atoms(AppliedUndef):
                raise SchemaError(f"'{name}' calls {type(function).__name__}(); parameter "
                                  "values cannot call fluid functions", location=location,
                                  instance=where)
        bound = expr.xreplace({symbol(k): v for k, v in scope.items()})
        if bound.is_Number:
            return float(bound), None
        if not bound.free_symbols:
            # a constant such as exp(2) or sqrt(-1), evaluated now in float arithmetic
            # (fix: it became a 'bound' parameter, and sqrt(-1) crashed the reduction
            # with TypeError, exp(1000) the run with OverflowError)
            try:
                return evaluate(bound), None
            except ValueError as error:
                raise SchemaError(f"the value of '{name}' = {raw!r} is not a finite real "
                                  f"number ({error})", location=location,
                                  instance=where or "<circuit>",
                                  fix="give a value that evaluates to a finite number") from None
        return None, bound

    def _bind_parameters(self, definition: Definition, path: str, modifications: dict,
                         modification_locations: dict, parent_scope: dict, where: str) -> dict:
        """Create the flat parameters of one instance; returns its parameter scope."""
        own_scope = {symbol(name): symbol(join(path, name)) for name in definition.parameters}
        tables = getattr(definition, "tables", {})
        for key in modifications:
            if key not in definition.parameters and key not in tables:
                raise SchemaError(
                    f"'{key}' is not a parameter of {definition.type_name}."
                    + did_you_mean(key, list(definition.parameters) + list(tables)),
                    location=modification_locations.get(key), instance=where,
                    fix="parameters: " + (", ".join(definition.parameters) or "(none)")
                    + (f"; tables: {', '.join(tables)}" if tables else ""))
        for name, table in tables.items():
            self._bind_table(definition, path, name, table, modifications,
                             modification_locations, where)
        parent_names = {str(k): v for k, v in parent_scope.items()}
        own_names = {str(k): v for k, v in own_scope.items()}
        for name, parameter in definition.parameters.items():
            flat_name = join(path, name)
            check_si(parameter.unit, parameter.location, name)
            if flat_name in self.overrides:
                self.used_overrides.add(flat_name)
                raw, scope, location = (self.overrides[flat_name], {},
                                        Location("--set " + flat_name))
            elif name in modifications:
                raw, scope = modifications[name], parent_names
                location = modification_locations.get(name)
            elif parameter.default is not None:
                raw, scope, location = parameter.default, own_names, parameter.location
            else:
                raise SchemaError(
                    f"parameter '{name}' of {definition.type_name} has no value",
                    location=self.instance_locations.get(path)
                    or next(iter(modification_locations.values()), None)
                    or parameter.location, instance=where or "<circuit>",
                    fix=f"give it a value where '{where or 'the circuit'}' is declared, "
                        f"e.g. '{name}: ...' ({parameter.doc or parameter.unit})")
            value, binding = self._value(raw, parameter.unit, scope, location, name, where)
            if value is not None:
                self._check_range(flat_name, value, parameter, location, where)
            self.system.parameters[flat_name] = FlatParameter(
                flat_name, parameter.unit, value, binding, parameter.min, parameter.max,
                parameter.doc, location, parameter.structural)
        return own_scope

    def _bind_table(self, definition, path, name, table, modifications, modification_locations,
                    where) -> None:
        """The points of one table of an instance: its default, new points from the
        modifications ([[x, y], ...] in the declared units), or the name of a table
        of the enclosing component (passed down)."""
        flat_name = join(path, name)
        if flat_name in self.overrides:
            raise ParameterError(f"--set {flat_name}: '{name}' is a table, which cannot be "
                                 "set from the command line", location=Location("--set"),
                                 instance=where,
                                 fix=f"give new points in the circuit file: '{name}: "
                                     "[[x0, y0], [x1, y1], ...]'")
        if name not in modifications:
            data = table.data
        else:
            raw = modifications[name]
            location = modification_locations.get(name)
            what = f"'{where or '<circuit>'}' ({definition.type_name})"
            if isinstance(raw, str):
                parent = path.rsplit(".", 1)[0] if "." in path else ""
                data = self.tables.get(join(parent, raw))
                if data is None:
                    known = [t.rsplit(".", 1)[-1] for t in self.tables
                             if (t.rsplit(".", 1)[0] if "." in t else "") == parent]
                    raise SchemaError(f"table '{name}' of {what} is given as '{raw}', which is "
                                      "not a table of the enclosing component."
                                      + did_you_mean(raw, known), location=location,
                                      instance=where or "<circuit>",
                                      fix="give the points, [[x0, y0], [x1, y1], ...], or the "
                                          "name of a table declared where this part is used")
                if data.units != table.units:
                    raise SchemaError(f"table '{name}' of {what} has units {list(table.units)}, "
                                      f"but '{raw}' has {list(data.units)}", location=location,
                                      instance=where or "<circuit>",
                                      fix="pass a table with the same column units")
            else:
                data = build_table(name, raw, table.units, location, what)
        self.tables[flat_name] = type(table.data)(flat_name, data.xs, data.ys, data.units,
                                                  data.location)

    def _bind_table_calls(self, residual, path: str, location, instance: str):
        """interp(name, x) with the table's points in place of its name; the periodic
        form as interp(table, x_0 + mod(x - x_0, period))."""
        def bind(call):
            flat_name = join(path, str(call.args[0]))
            table = self.tables.get(flat_name)
            if table is None:  # the definition check names unknown tables first
                raise SchemaError(f"there is no table '{flat_name}'", location=location,
                                  instance=instance)
            if isinstance(call, interp_periodic):
                x, period = call.args[1:]
                if period.is_number and not period.is_positive:
                    raise SchemaError(f"interp_periodic({call.args[0]}, ...) has the period "
                                      f"{period}, which is not positive", location=location,
                                      instance=instance,
                                      fix="give a positive period, e.g. 2*pi for a revolution")
                start = sympy.Float(table.xs[0])
                wrapped = (sympy.Mod(x, period) if table.xs[0] == 0.0
                           else start + sympy.Mod(x - start, period))
                return interp(table, wrapped)
            return interp(table, call.args[1])

        if not table_calls(residual):
            return residual
        return residual.replace(
            lambda e: isinstance(e, (interp, interp_periodic)) and not isinstance(e.args[0],
                                                                                  TableData),
            bind)

    @staticmethod
    def _check_range(name, value, parameter, location, where):
        if parameter.min is not None and value < parameter.min:
            raise ParameterError(f"parameter '{name}' = {value:g} is below its minimum "
                                 f"{parameter.min:g} [{parameter.unit or '1'}]",
                                 location=location, instance=where,
                                 fix=f"give a value >= {parameter.min:g} ({parameter.doc})")
        if parameter.max is not None and value > parameter.max:
            raise ParameterError(f"parameter '{name}' = {value:g} is above its maximum "
                                 f"{parameter.max:g} [{parameter.unit or '1'}]",
                                 location=location, instance=where,
                                 fix=f"give a value <= {parameter.max:g} ({parameter.doc})")

    def numeric(self, expr: sympy.Expr, location: Location, what: str) -> float:
        """Numeric value of a parameter expression, following bindings."""
        values = {}
        for item in sorted(expr.free_symbols, key=str):
            name = str(item)
            if name not in self.numeric_cache:
                parameter = self.system.parameters.get(name)
                if parameter is None:
                    raise SchemaError(f"{what} uses '{name}', which is not a parameter",
                                      location=location)
                self.numeric_cache[name] = None  # cycle guard
                self.numeric_cache[name] = (parameter.value if parameter.value is not None else
                                            self.numeric(parameter.binding, location, what))
            if self.numeric_cache[name] is None:
                raise SchemaError(f"{what} depends on itself through '{name}'",
                                  location=location)
            # A sympy number, not a float: xreplace of a lone symbol returns the value
            # itself (fix: 'count: pistons' crashed with AttributeError on float).
            values[item] = sympy.Float(self.numeric_cache[name])
        if expr.free_symbols - set(values):
            raise SchemaError(f"{what} is not a number: {expr}", location=location)
        try:  # float arithmetic, not sympy's (fix: see lang.expressions.evaluate)
            return evaluate(expr, values)
        except ValueError as error:
            raise SchemaError(f"{what} {error}", location=location,
                              fix="the value must be a finite real number") from None

    # ------------------------------------------------------------- instances
    def instantiate(self, definition: Definition, path: str, modifications: dict,
                    modification_locations: dict, parent_scope: dict, depth: int) -> None:
        if depth > MAX_DEPTH:
            raise SchemaError(f"components nest deeper than {MAX_DEPTH} levels (a component "
                              "that contains itself?)", location=definition.location,
                              instance=path)
        if definition.partial:
            raise SchemaError(f"'{definition.type_name}' is partial and cannot be used as a part",
                              location=definition.location, instance=path,
                              fix="use a component that extends it")
        if definition.kind == "fluid":
            raise SchemaError(f"'{definition.type_name}' is a fluid, not a part",
                              location=definition.location, instance=path,
                              fix="declare it once as 'fluid:' in the circuit")
        scope = self._bind_parameters(definition, path, modifications, modification_locations,
                                      parent_scope, path)
        kind = "composite" if definition.is_composite else "leaf"
        locals_map = {str(k): v for k, v in scope.items()}
        for name, variable in definition.variables.items():
            flat_name = join(path, name)
            start = None
            if variable.start is not None:
                value, binding = self._value(variable.start, variable.unit, locals_map,
                                             variable.location, f"{name}.start", path)
                start = sympy.Float(value) if value is not None else binding
            check_si(variable.unit, variable.location, name)
            self._add_variable(flat_name, variable.unit, start, variable.nominal, variable.doc,
                               "variable", Origin(path, definition.type_name, name,
                                                  variable.location))
        for port in definition.ports.values():
            self._add_point(join(path, port.name), port, kind == "leaf", path,
                            definition.type_name)
            if kind == "leaf":
                self._add_port_variables(path, port, definition.type_name)
        self._add_equations(definition, path, scope)
        if kind == "composite":
            self._instantiate_children(definition, path, scope, depth)

    def _add_variable(self, name, unit, start, nominal, doc, kind, origin):
        if name in self.system.variables or name in self.system.parameters:
            raise SchemaError(f"'{name}' is declared twice", location=origin.location,
                              fix="rename one of them")
        self.system.variables[name] = FlatVariable(name, unit, start, nominal or 1.0, doc,
                                                   kind, origin)

    def _add_port_variables(self, path: str, port, type_name: str) -> None:
        domain = DOMAINS[port.domain]
        origin = Origin(path, type_name, f"port {port.name}", port.location)
        if domain.is_signal:
            self._add_variable(join(path, port.name), port.unit, None, None, port.doc, "signal",
                               origin)
            return
        nominal = 1e5 if domain.across_unit == "Pa" else None
        self._add_variable(join(path, f"{port.name}.{domain.across}"), domain.across_unit,
                           None, nominal, port.doc, "across", origin)
        self._add_variable(join(path, f"{port.name}.{domain.through}"), domain.through_unit,
                           None, None, port.doc, "through", origin)

    def _add_point(self, name, port, is_leaf, owner, type_name):
        self.points[name] = (port, is_leaf, owner, type_name)
        self.graph.add_node(("port", name))

    def _add_equations(self, definition: Definition, path: str, scope: dict) -> None:
        own = {symbol(name): symbol(join(path, name)) for name in definition.local_names()}
        own.update(scope)
        subs = set(definition.components)
        for equation in definition.equations:
            mapping = dict(own)
            for item in equation.residual.free_symbols:
                if item in mapping or item == TIME:
                    continue
                head = str(item).split(".")[0].split("[")[0]
                if head in subs:
                    mapping[item] = symbol(join(path, str(item)))
            try:
                # fluid calls are expanded in the component's own names, once per
                # equation of a type (not once per instance: nine cylinders, one
                # expansion), then renamed to the instance; the body's fluid
                # parameters are circuit-level names the renaming leaves alone
                local = self._fluid_expanded.get(equation.residual)
                if local is None:
                    local = self._expand_fluid_calls(equation.residual, equation.location)
                    self._fluid_expanded[equation.residual] = local
            except SchemaError as error:
                error.instance = error.instance or path or "<circuit>"
                error.what += f" (equation '{equation.name}' of {definition.type_name})"
                raise
            residual = local.xreplace(mapping)
            residual = self._bind_table_calls(residual, path, equation.location,
                                              path or "<circuit>")
            self.system.equations.append(FlatEquation(
                residual, Origin(path, definition.type_name, equation.name, equation.location,
                                 equation.text)))

    def _instantiate_children(self, definition: Definition, path: str, scope: dict,
                              depth: int) -> None:
        parent_names = {str(k): v for k, v in scope.items()}
        for instance in definition.components.values():
            try:
                child = self.library.definition(instance.type, instance.location)
            except HydronetError as error:  # fix: an unknown type did not name the instance
                error.instance = error.instance or join(path, instance.name)
                raise
            count = self._count(instance, path)
            for k in range(count if count is not None else 1):
                name = f"{instance.name}[{k}]" if count is not None else instance.name
                # Where the instance is declared, for errors about it as a whole
                # (fix: a missing parameter value pointed at the component file).
                self.instance_locations[join(path, name)] = instance.location
                child_scope = dict(parent_names)
                child_scope["index"] = sympy.Integer(k)
                child_scope["count"] = sympy.Integer(count if count is not None else 1)
                self.instantiate(child, join(path, name), instance.modifications,
                                 instance.modification_locations, child_scope, depth + 1)
        self._add_nodes(definition, path)

    def _count(self, instance: Instance, path: str) -> int | None:
        if instance.count is None:
            return None
        where = join(path, instance.name)
        scope = {name: symbol(join(path, name)) for name in self._parameter_names(path)}
        value, binding = self._value(instance.count, "", scope, instance.location, "count", where)
        if binding is not None:
            value = self.numeric(binding, instance.location, f"count of '{where}'")
        if value != int(value) or not 1 <= value <= MAX_COUNT:
            raise SchemaError(f"count of '{where}' must be a whole number from 1 to {MAX_COUNT}, "
                              f"got {value:g}", location=instance.location, instance=where)
        return int(value)

    def _parameter_names(self, path: str) -> list:
        prefix = f"{path}." if path else ""
        return [name[len(prefix):] for name in self.system.parameters
                if name.startswith(prefix) and "." not in name[len(prefix):]]

    # ------------------------------------------------------------------ nodes
    def _add_nodes(self, definition: Definition, path: str) -> None:
        mentioned = set()
        for node in definition.nodes.values():
            node_id = ("node", join(path, node.name))
            self.graph.add_node(node_id, location=node.location, name=join(path, node.name))
            for member in node.members:
                for point in self._resolve_member(definition, path, member, node):
                    mentioned.add(point)
                    self.graph.add_edge(node_id, ("port", point))
        for instance in definition.components.values():
            child = self.library.definition(instance.type, instance.location)
            for point, (port, _, owner, type_name) in self.points.items():
                head = join(path, instance.name)
                # The instance itself or one element of its array; not the parts
                # inside an element (fix: 'head[' also matched head[0].volume, so a
                # composite inside an array reported its inner ports as unconnected).
                if not re.fullmatch(re.escape(head) + r"(\[\d+\])?", owner):
                    continue
                if point.rsplit(".", 1)[0] != owner or point in mentioned:
                    continue
                plug = {"hydraulic": "hydraulic/Plug",
                        "translational": "mechanical/translational/Free",
                        "rotational": "mechanical/rotational/Free",
                        "output": "control/SignalSink"}.get(port.domain, "a signal source")
                raise NetworkError(
                    f"port '{port.name}' of '{owner}' ({type_name}) is not connected",
                    location=instance.location, instance=owner,
                    fix=f"add '{point.removeprefix(path + '.') if path else point}' to a node "
                        f"in {definition.file}, or close it deliberately with {plug}")
            del child

    def _resolve_member(self, definition: Definition, path: str, member: str, node) -> list:
        match = _MEMBER.match(member)
        if not match:
            raise NetworkError(f"'{member}' in node '{node.name}' is not a port reference",
                               location=node.location,
                               fix="write instance.port, instance[3].port or instance[*].port")
        head, index, port = match.group("instance"), match.group("index"), match.group("port")
        if port is None:
            if head not in definition.ports or index is not None:
                raise NetworkError(f"'{member}' in node '{node.name}' is not a port of "
                                   f"{definition.name}." + did_you_mean(head, definition.ports),
                                   location=node.location,
                                   fix="name a port as instance.port")
            return [join(path, head)]
        instance = definition.components.get(head)
        if instance is None:
            raise NetworkError(f"node '{node.name}' names '{head}', which is not a component "
                               f"of {definition.name}." + did_you_mean(head, definition.components),
                               location=node.location)
        count = self._count(instance, path)
        if count is None and index is not None:
            raise NetworkError(f"'{head}' is not an array, so '{member}' cannot be indexed",
                               location=node.location, fix=f"write {head}.{port}")
        if count is not None and index is None:
            raise NetworkError(f"'{head}' is an array of {count}; '{member}' must say which",
                               location=node.location,
                               fix=f"write {head}[0].{port} ... or {head}[*].{port} for all")
        if index is None:
            names = [join(path, head)]
        elif index == "*":
            names = [join(path, f"{head}[{k}]") for k in range(count)]
        else:
            if int(index) >= count:
                raise NetworkError(f"'{member}': index {index} is outside {head}[0..{count - 1}]",
                                   location=node.location)
            names = [join(path, f"{head}[{index}]")]
        child = self.library.definition(instance.type, instance.location)
        if port not in child.ports:
            raise NetworkError(f"'{instance.type}' has no port '{port}'."
                               + did_you_mean(port, child.ports), location=node.location,
                               instance=names[0],
                               fix="ports: " + (", ".join(child.ports) or "(none)"))
        return [f"{name}.{port}" for name in names]

    def _connect(self) -> None:
        sets = sorted((sorted(component, key=str) for component in
                       nx.connected_components(self.graph)), key=lambda s: str(s[0]))
        for members in sets:
            ports = [name for kind, name in members if kind == "port"]
            nodes = [name for kind, name in members if kind == "node"]
            if not nodes:
                continue  # a lone port: reported where its parent lists unconnected ports
            location = self.graph.nodes[("node", nodes[0])].get("location")
            leaves = [p for p in ports if self.points[p][1]]
            domains = {self.points[p][0].domain for p in ports}
            signal = {d for d in domains if DOMAINS[d].is_signal}
            if len(domains - signal) > 1 or (signal and domains - signal):
                described = ", ".join(f"{p} ({self.points[p][0].domain})" for p in ports)
                raise NetworkError(f"node '{nodes[0]}' joins ports of different domains: "
                                   f"{described}", location=location,
                                   fix="connect only ports of one domain in a node")
            origin = Origin(nodes[0].rsplit(".", 1)[0] if "." in nodes[0] else "", "node",
                            f"node {nodes[0]}", location)
            if signal:
                self._connect_signals(nodes, leaves, origin)
            else:
                self._connect_physical(nodes, leaves, origin, domains.pop())

    def _connect_physical(self, nodes, leaves, origin, domain_name) -> None:
        domain = DOMAINS[domain_name]
        across = [symbol(f"{p}.{domain.across}") for p in leaves]
        for other in across[1:]:
            self.system.equations.append(FlatEquation(across[0] - other, origin))
        total = sum((symbol(f"{p}.{domain.through}") for p in leaves), sympy.Integer(0))
        self.system.equations.append(FlatEquation(total, origin))
        for node in nodes:
            self.system.node_aliases[f"{node}.{domain.across}"] = str(across[0])

    def _connect_signals(self, nodes, leaves, origin) -> None:
        outputs = [p for p in leaves if self.points[p][0].domain == "output"]
        inputs = [p for p in leaves if self.points[p][0].domain == "input"]
        if len(outputs) != 1:
            described = ", ".join(outputs) if outputs else "none"
            raise NetworkError(f"signal node '{nodes[0]}' must have exactly one output; "
                               f"outputs: {described}", location=origin.location,
                               fix="connect each input to one source (an output port)")
        for item in inputs:
            self.system.equations.append(FlatEquation(symbol(item) - symbol(outputs[0]), origin))
        for node in nodes:
            self.system.node_aliases[node] = outputs[0]

    # ----------------------------------------------------------------- checks
    def _check_symbols(self) -> None:
        known = set(self.system.variables) | set(self.system.parameters)
        for equation in self.system.equations:
            for item in sorted(equation.residual.free_symbols, key=str):
                if item != TIME and str(item) not in known:
                    raise SchemaError(f"equation '{equation.origin.item}' uses '{item}', which "
                                      "does not exist." + did_you_mean(str(item), known),
                                      location=equation.origin.location,
                                      instance=equation.origin.instance,
                                      fix="check the instance and variable names")

    def _check_parameter_cycles(self) -> None:
        graph = nx.DiGraph()
        for parameter in self.system.parameters.values():
            graph.add_node(parameter.name)
            if parameter.binding is not None:
                for item in parameter.binding.free_symbols:
                    graph.add_edge(parameter.name, str(item))
        try:
            cycle = nx.find_cycle(graph)
        except nx.NetworkXNoCycle:
            return
        names = [edge[0] for edge in cycle]
        raise SchemaError("parameters are defined in a circle: " + " -> ".join(names + names[:1]),
                          location=self.system.parameters[names[0]].location,
                          fix="give one of them a number")

    def _check_overrides_used(self) -> None:
        unused = sorted(set(self.overrides) - self.used_overrides)
        if unused:
            name = unused[0]
            raise ParameterError(f"--set {name}: there is no parameter '{name}'."
                                 + did_you_mean(name, self.system.parameters),
                                 location=Location(self.system.file),
                                 fix="use the full instance path, e.g. chamber.V; "
                                     "'hydronet check FILE' lists the parameters")

    def _simulation(self, circuit: Definition) -> SimulationSettings:
        spec = circuit.simulation
        if spec is None:
            return SimulationSettings()
        location = circuit.simulation_location

        def seconds(value, name):
            return None if value is None else to_si(value, "s", location=location, name=name)

        settings = SimulationSettings(
            t_start=seconds(spec.t_start, "t_start"), t_end=seconds(spec.t_end, "t_end"),
            method=spec.method, rtol=spec.rtol, atol=spec.atol,
            max_step=seconds(spec.max_step, "max_step"),
            output_interval=seconds(spec.output_interval, "output_interval"),
            outputs=tuple(spec.outputs) if spec.outputs else None)
        if settings.t_end <= settings.t_start:
            raise SchemaError(f"t_end ({settings.t_end:g} s) must be after t_start "
                              f"({settings.t_start:g} s)", location=location)
        return settings


def flatten(circuit: Definition, library: Library, overrides: dict | None = None) -> FlatSystem:
    return Flattener(library, overrides).flatten(circuit)
