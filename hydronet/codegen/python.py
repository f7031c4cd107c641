"""The codegen stage: ReducedSystem -> GeneratedModel (one Python module's source).

The module has five functions of plain scalar code on `math` (numba-ready):

    derived_parameters(p)      parameters bound to expressions of others, in place
    initial_state(p)           the start vector
    derivatives(t, x, p, w)    dx/dt
    jacobian(t, x, p, w)       d(dx/dt)/dx, dense, from symbolic forward mode
    outputs(t, x, p, w)        every observable, in OUTPUT_NAMES order

``p`` is the parameter vector (PARAMETER_NAMES), so a new parameter value needs
no regeneration; ``w`` holds the last solution of each nonlinear loop (the
next Newton guess). Every assignment carries a comment naming the component,
the equation and its file:line. Common subexpressions are shared (sympy
``cse``, once per function, in canonical order), and the same reduced system
always gives the same text.
"""
from __future__ import annotations

import functools
import hashlib
import itertools
from dataclasses import dataclass
from pathlib import Path

import sympy

from ..lang.expressions import TIME
from ..version import __version__ as _version
from ..reduce.reduced import Assignment, ImplicitBlock, ReducedSystem
from . import loops
from .forward import Statement, free_symbols, propagate
from .naming import Namer
from .printer import ScalarPrinter

NEWTON_ITERATIONS = 50
NEWTON_TOLERANCE = 1e-12


@dataclass
class GeneratedModel:
    name: str
    source: str
    source_hash: str
    state_names: tuple
    state_nominals: tuple
    parameter_names: tuple
    parameter_values: tuple          # numbers; NaN for bound parameters (derived at run time)
    bound_parameters: tuple          # names of parameters computed by derived_parameters
    output_names: tuple
    jacobian_sparsity: tuple         # ((row, column), ...)
    work_size: int
    aliases: dict                    # eliminated name -> (sign, representative), from reduced
    reduced: ReducedSystem

    def __str__(self) -> str:
        return self.source


class _Names(dict):
    """Symbol -> identifier, handing out new identifiers on first use."""

    def __init__(self, namer: Namer):
        super().__init__()
        self.namer = namer

    def __missing__(self, symbol):
        name = self.namer(str(symbol))
        self[symbol] = name
        return name


class Generator:
    def __init__(self, reduced: ReducedSystem, describe_file=None):
        self.reduced = reduced
        describe = describe_file or (lambda f: Path(f).name if f else "?")
        # one answer per file: describing resolves paths on disk, and every comment asks
        self.describe_file = functools.lru_cache(maxsize=None)(describe)
        self.namer = Namer()
        self.names = _Names(self.namer)
        self.saved_names: dict = {}
        self.names[TIME] = "t"
        self.tables: dict = {}  # TableData -> identifier, filled by the printer
        self.printer = ScalarPrinter(self.names, self.tables)
        self.states = reduced.states
        self.state_index = {s.symbol: k for k, s in enumerate(self.states)}
        self.parameter_index = {p.symbol: k for k, p in enumerate(reduced.parameters)}
        for state in self.states:
            self.names[state.symbol]  # states first, so their names are the plain ones
        for parameter in reduced.parameters:
            self.names[parameter.symbol]
        self.work_slots = {}
        for step in reduced.steps:
            if isinstance(step, ImplicitBlock) and not step.linear:
                for tear in step.tearing:
                    self.work_slots[tear] = len(self.work_slots)
        self.shared = itertools.count()
        self.renamer = loops.Renamer()      # array elements to their templates, shared
        self.partials = loops.Partials(self.renamer)
        self.isolated: dict = {}    # Statement -> its statements with branches apart

    # ---------------------------------------------------------------- helpers
    def print(self, expression) -> str:
        return self.printer.doprint(expression)

    def comment(self, origin) -> str:
        location = origin.location
        where = self.describe_file(location.file)
        if location.line:
            where += f":{location.line}"
        who = origin.instance or "circuit"
        text = f"  {' '.join(origin.text.split())}" if origin.text else ""
        return f"{who} ({origin.component}) {origin.item}{text}  [{where}]"

    def unpack(self, used: set, indent: str) -> list[str]:
        """Reads of the states and parameters a function body uses."""
        lines = []
        for state in self.states:
            if state.symbol in used:
                k = self.state_index[state.symbol]
                lines.append(f"{indent}{self.names[state.symbol]} = x[{k}]  # state {state.name} "
                             f"[{state.unit or '1'}]")
        for parameter in self.reduced.parameters:
            if parameter.symbol in used:
                k = self.parameter_index[parameter.symbol]
                lines.append(f"{indent}{self.names[parameter.symbol]} = p[{k}]  # "
                             f"{parameter.name} [{parameter.unit or '1'}]")
        return lines

    def body(self, items: list, indent: str, live_out: set) -> tuple[list[str], set]:
        """Source lines for Statements and Blocks, with the statements of array
        elements written once in loops (codegen/loops.py) and shared
        subexpressions extracted; also the set of symbols read. ``live_out``
        are the symbols the function's tail reads."""
        segments = loops.schedule(self.isolate_branches(items), self.renamer)
        self.arrays_for(segments, live_out)
        return self.emit(segments, indent)

    def arrays_for(self, segments: list, live_out: set) -> None:
        """Name an array for every loop value read after its loop, and print later
        reads of element k as array[k] (until restore_names)."""
        readers: dict = {}
        for position, segment in enumerate(segments):
            statements = ([s for unit in segment.units for s in unit]
                          if isinstance(segment, loops.Loop) else [segment])
            for statement in statements:
                for symbol in loops.reads_of(statement):
                    readers.setdefault(symbol, set()).add(position)
        self.loop_arrays = {}       # id(template Statement) -> array identifier
        self.block_copies = {}      # position of a Loop -> [(scalar name, array[k])]
        for position, segment in enumerate(segments):
            if not isinstance(segment, loops.Loop):
                continue
            for unit, template in zip(segment.units, segment.templates):
                elements = [statement.target for statement in unit]
                outside = [readers.get(s, set()) - {position} for s in elements]
                if not any(outside) and not (set(elements) & live_out):
                    continue
                array = self.namer(str(template.target).replace(
                    f"{segment.group}[i]", f"{segment.group}[:]"))
                self.loop_arrays[id(template)] = array
                for k, symbol in enumerate(elements):
                    scalar = self.names[symbol]
                    if any(isinstance(segments[q], loops.Block) for q in outside[k]):
                        self.block_copies.setdefault(position, []).append(
                            (scalar, f"{array}[{k}]"))
                    self.saved_names.setdefault(symbol, scalar)
                    self.names[symbol] = f"{array}[{k}]"

    def restore_names(self) -> None:
        for symbol, name in self.saved_names.items():
            self.names[symbol] = name
        self.saved_names = {}

    def emit(self, segments: list, indent: str) -> tuple[list[str], set]:
        statements = [s for s in segments if isinstance(s, Statement) and not s.plain]
        prefix = f"shared_{next(self.shared)}_"
        temporaries = sympy.numbered_symbols(prefix, cls=sympy.Symbol, real=True)
        replacements, reduced = sympy.cse([s.expression for s in statements],
                                          symbols=temporaries, order="canonical")
        temporary = dict(replacements)
        order = {symbol: k for k, (symbol, _) in enumerate(replacements)}
        shortened = {id(s): e for s, e in zip(statements, reduced)}
        used: set = set()
        for _, expression in replacements:
            used |= free_symbols(expression)
        emitted: set = set()
        lines: list[str] = []
        together = _branches_together(segments)
        moved = {id(s) for group in together.values() for s in group[1:]}

        def needed(expression, out):
            for item in sorted(free_symbols(expression), key=lambda s: order.get(s, -1)):
                if item in temporary and item not in emitted and item not in out:
                    needed(temporary[item], out)
                    out.append(item)

        for position, item in enumerate(segments):
            if isinstance(item, loops.Block):
                lines.extend(item.lines)
                used |= item.reads
                continue
            if isinstance(item, loops.Loop):
                loop_lines, loop_used = self.loop(item, indent)
                lines += loop_lines
                used |= loop_used
                for scalar, element in self.block_copies.get(position, []):
                    lines.append(f"{indent}{scalar} = {element}  # read by the loop below")
                continue
            if id(item) in moved:
                continue
            if position in together:
                group = together[position]
                for statement in group:
                    used |= free_symbols(statement.expression)
                lines += self.branches(group, indent)
                continue
            expression = shortened.get(id(item), item.expression)
            used |= free_symbols(expression)
            shared: list = []
            needed(expression, shared)
            for symbol in shared:
                lines.append(f"{indent}{self.names[symbol]} = {self.print(temporary[symbol])}")
                emitted.add(symbol)
            if item.comment:
                lines.append(f"{indent}# {item.comment}")
            lines.append(f"{indent}{self.names[item.target]} = {self.print(expression)}")
        return lines, used

    def branches(self, statements: list, indent: str) -> list[str]:
        """Lifted branches of the same conditions as one if statement: each arm
        computes the values of all of them, so that what they share (a value and
        its derivative read the same logarithm) is there for the compiler to share.
        The values and the order of the tests are those of the conditional
        expressions they replace, so the numbers are the same."""
        pieces = statements[0].expression.args
        lines = []
        for k, (_, condition) in enumerate(pieces):
            if k == 0:
                lines.append(f"{indent}if {self.print(condition)}:")
            elif condition == sympy.true:
                lines.append(f"{indent}else:")
            else:
                lines.append(f"{indent}elif {self.print(condition)}:")
            lines += [f"{indent}    {self.names[s.target]} = {self.print(s.expression.args[k][0])}"
                      for s in statements]
        if pieces[-1][1] != sympy.true:
            # no condition held: the conditional expression's value is NaN
            lines.append(f"{indent}else:")
            lines += [f"{indent}    {self.names[s.target]} = math.nan" for s in statements]
        return lines

    def loop(self, loop: "loops.Loop", indent: str) -> tuple[list[str], set]:
        """One for-loop over the elements of an array: element inputs read by
        slot, the templates, then the stores of what is read after the loop."""
        group, count = loop.group, loop.count
        inner = indent + "    "
        written = {template.target for template in loop.templates}
        inputs = sorted({s for template in loop.templates for s in free_symbols(template.expression)
                         if s not in written and loops.element_pattern(group, "i").search(str(s))},
                        key=str)
        lines = [f"{indent}# {group}[i] for i in 0..{count - 1}: {len(loop.templates)} "
                 f"statements, written once for the {count} elements"]
        arrays = [self.loop_arrays[id(t)] for t in loop.templates if id(t) in self.loop_arrays]
        lines += [f"{indent}{array} = np.empty({count})" for array in arrays]
        reads, used = [], set()
        for symbol in inputs:
            elements = [loops.concrete(symbol, group, k) for k in range(count)]
            source, comment, before = self.element_source(symbol, elements)
            lines += [f"{indent}{line}" for line in before]
            reads.append(f"{inner}{self.names[symbol]} = {source}  # {comment}")
            if before:
                used |= set(elements)
        lines.append(f"{indent}for i in range({count}):")
        lines += reads
        body, body_used = self.emit(loop.templates, inner)
        lines += body
        used |= {s for s in body_used
                 if s not in written and not loops.element_pattern(group, "i").search(str(s))}
        for template in loop.templates:
            if id(template) in self.loop_arrays:
                lines.append(f"{inner}{self.loop_arrays[id(template)]}[i] = "
                             f"{self.names[template.target]}")
        return lines, used

    def element_source(self, symbol, elements: list) -> tuple[str, str, list[str]]:
        """How a loop reads element i of an input: (expression, comment, lines
        before the loop)."""
        for vector, index, items in (("x", self.state_index, self.states),
                                     ("p", self.parameter_index, self.reduced.parameters)):
            if all(e in index for e in elements):
                slots = [index[e] for e in elements]
                what = items[slots[0]]
                kind = "state " if vector == "x" else ""
                comment = f"{kind}{symbol} [{what.unit or '1'}]"
                stride = slots[1] - slots[0]
                if slots == [slots[0] + stride * k for k in range(len(slots))]:
                    offset = f" + {stride}*i" if stride != 1 else " + i"
                    return f"{vector}[{slots[0]}{offset}]", comment, []
                table = self.namer(str(symbol), "slots")
                return (f"{vector}[{table}[i]]", comment,
                        [f"{table} = {tuple(slots)!r}"])
        gathered = self.namer(str(symbol), "elements")
        values = ", ".join(self.print(e) for e in elements)
        return (f"{gathered}[i]", f"{symbol}, gathered before the loop",
                [f"{gathered} = np.array(({values},))"])

    def isolate_branches(self, items: list) -> list:
        """Move each conditional expression into its own statement, printed as it is.

        Shared-subexpression extraction would otherwise hoist a branch's terms
        (a division guarded by the condition, a sqrt of a value that is only
        positive in that branch) out of the branch and evaluate them always.
        emit() writes branches of the same conditions as one if statement
        (_branches_together).
        """
        result = []
        for item in items:
            if not isinstance(item, Statement):
                result.append(item)
                continue
            # the functions share most statements: each is split once
            if item not in self.isolated:
                self.isolated[item] = self._isolated(item)
            result.extend(self.isolated[item])
        return result

    @staticmethod
    def _isolated(item: Statement) -> list:
        if not item.expression.has(sympy.Piecewise):
            return [item]
        extracted = []
        counter = itertools.count()   # per statement, so array elements get equal names

        def lift(expression):
            if isinstance(expression, sympy.Piecewise):
                symbol = sympy.Symbol(f"branch({item.target})#{next(counter)}", real=True)
                extracted.append((symbol, expression))
                return symbol
            if not expression.args or expression.is_Atom:
                return expression
            return expression.func(*[lift(argument) for argument in expression.args])

        expression = lift(item.expression)
        return ([Statement(symbol, piecewise, plain=True) for symbol, piecewise in extracted]
                + [Statement(item.target, expression, item.comment)])

    # ------------------------------------------------------------ the steps
    def needed_steps(self, targets: set) -> list:
        """The steps that targets depend on, in evaluation order (a backward sweep),
        so derivatives() and jacobian() skip observables no derivative needs."""
        needed = set(targets)
        kept = []
        for step in reversed(self.reduced.steps):
            if isinstance(step, Assignment):
                if step.target in needed:
                    kept.append(step)
                    needed |= free_symbols(step.expression)
                continue
            produced = set(step.tearing) | {a.target for a in step.inner}
            if produced & needed:
                kept.append(step)
                for assignment in step.inner:
                    needed |= free_symbols(assignment.expression)
                for residual, _ in step.residuals:
                    needed |= free_symbols(residual)
        return kept[::-1]

    def primal(self, for_jacobian: bool, indent: str = "    ", everything: bool = False):
        """The evaluation sequence; with for_jacobian, interleaved with derivatives.
        Only the steps the state derivatives need, unless everything (outputs)."""
        items: list = []
        gradients = {s.symbol: {k: sympy.Integer(1)} for k, s in enumerate(self.states)}
        seed_names = {k: s.name for k, s in enumerate(self.states)}
        steps = (self.reduced.steps if everything
                 else self.needed_steps({s.derivative for s in self.states}))
        for step in steps:
            if isinstance(step, Assignment):
                statement = Statement(step.target, step.expression, self.comment(step.origin))
                items.append(statement)
                if for_jacobian:
                    items.extend(propagate(statement, gradients, seed_names, self.partials))
            else:
                items.extend(self.implicit(step, indent, for_jacobian, gradients, seed_names))
        return items, gradients

    def implicit(self, block: ImplicitBlock, indent, for_jacobian, gradients, seed_names):
        """Raw lines solving one torn block, then (for the Jacobian) dT/dx."""
        n = len(block.tearing)
        kind = "linear" if block.linear else "nonlinear"
        tears = [self.names[t] for t in block.tearing]
        lines = [f"{indent}# {kind} algebraic loop in {', '.join(str(t) for t in block.tearing)}"
                 f" (torn: {len(block.inner)} explicit, {n} residual)"]
        for _, origin in block.residuals:
            lines.append(f"{indent}#   residual: {self.comment(origin)}")
        inner_statements = [Statement(a.target, a.expression, self.comment(a.origin))
                            for a in block.inner]
        seeds = {t: {k: sympy.Integer(1)} for k, t in enumerate(block.tearing)}
        tear_names = {k: str(t) for k, t in enumerate(block.tearing)}
        block_gradients = dict(seeds)
        inner_with_slopes = []
        for statement in inner_statements:
            inner_with_slopes.append(statement)
            inner_with_slopes.extend(propagate(statement, block_gradients, tear_names,
                                               self.partials))
        residual_statements = []
        slope_entries = {}
        for i, (residual, _) in enumerate(block.residuals):
            target = sympy.Symbol(f"residual_{i}", real=True)
            statement = Statement(target, residual)
            residual_statements.append(statement)
            residual_statements.extend(propagate(statement, block_gradients, tear_names,
                                                 self.partials))
            for j in range(n):
                slope_entries[(i, j)] = block_gradients[target].get(j, sympy.Integer(0))
        inner = indent + "    "
        used: set = set()
        read_guess = []
        for k, tear in enumerate(block.tearing):
            if block.linear:
                read_guess.append(f"{indent}{tears[k]} = 0.0")
            else:
                read_guess.append(f"{indent}{tears[k]} = w[{self.work_slots[tear]}]")
        lines += read_guess
        iterations = 1 if block.linear else NEWTON_ITERATIONS
        lines.append(f"{indent}for iteration in range({iterations}):")
        loop_lines, loop_used = self.raw(inner_with_slopes + residual_statements, inner)
        lines += loop_lines
        used |= loop_used
        if n == 1:
            slope = self.print(slope_entries[(0, 0)])
            lines.append(f"{inner}slope = {slope}")
            lines.append(f"{inner}step = residual_0 / slope")
            lines.append(f"{inner}{tears[0]} = {tears[0]} - step")
            converged = f"abs(step) <= {NEWTON_TOLERANCE!r} * (abs({tears[0]}) + " \
                        f"{block.nominals[0]!r})"
        else:
            lines.append(f"{inner}residual = np.empty({n})")
            for i in range(n):
                lines.append(f"{inner}residual[{i}] = residual_{i}")
            lines.append(f"{inner}slope = np.empty(({n}, {n}))")
            for (i, j), entry in sorted(slope_entries.items()):
                lines.append(f"{inner}slope[{i}, {j}] = {self.print(entry)}")
            lines.append(f"{inner}step = np.linalg.solve(slope, residual)")
            for k in range(n):
                lines.append(f"{inner}{tears[k]} = {tears[k]} - step[{k}]")
            scale = " + ".join(f"abs({t})" for t in tears)
            converged = f"np.max(np.abs(step)) <= {NEWTON_TOLERANCE!r} * ({scale} + 1.0)"
        for entry in slope_entries.values():
            used |= entry.free_symbols
        if not block.linear:
            lines.append(f"{inner}if {converged}:")
            lines.append(f"{inner}    break")
            lines.append(f"{indent}else:")
            names = ", ".join(str(t) for t in block.tearing)
            lines.append(f"{indent}    raise ArithmeticError(\"nonlinear loop in {names} did not "
                         f"converge in {NEWTON_ITERATIONS} Newton steps\")")
            for k, tear in enumerate(block.tearing):
                lines.append(f"{indent}w[{self.work_slots[tear]}] = {tears[k]}")
        final_lines, final_used = self.raw(inner_statements, indent)
        lines += final_lines
        used |= final_used | set(block.tearing)
        items = [loops.Block(lines, used, set(block.tearing) | {a.target for a in block.inner})]
        if for_jacobian:
            items.extend(self.implicit_derivatives(block, gradients, seed_names, slope_entries,
                                                   indent))
        return items

    def implicit_derivatives(self, block, gradients, seed_names, slope_entries, indent):
        """dT/dx = -(dR/dT)^-1 dR/dx|T, then the inner assignments' derivatives."""
        n = len(block.tearing)
        fixed = dict(gradients)
        for tear in block.tearing:
            fixed[tear] = {}
        # partials at fixed tears get names of their own, so that every symbol is
        # assigned once (codegen/loops.py can then loop over array elements)
        fixed_names = {key: f"{name} at fixed {block.tearing[0]}"
                       for key, name in seed_names.items()}
        items: list = []
        for assignment in block.inner:
            items.extend(propagate(Statement(assignment.target, assignment.expression), fixed,
                                   fixed_names, self.partials))
        residual_gradients = []
        for i, (residual, _) in enumerate(block.residuals):
            target = sympy.Symbol(f"residual_{i} of {block.tearing[0]}", real=True)
            items.extend(propagate(Statement(target, residual), fixed, fixed_names,
                                   self.partials))
            residual_gradients.append(fixed[target])
        columns = sorted({key for g in residual_gradients for key in g})
        lines = []
        used: set = set()
        tear_gradients = {tear: {} for tear in block.tearing}
        if n == 1:
            slope = slope_entries[(0, 0)]
            lines.append(f"{indent}slope = {self.print(slope)}")
            used |= slope.free_symbols
            (tear,) = block.tearing
            for key in columns:
                symbol = sympy.Symbol(f"d({tear})/d({seed_names[key]})", real=True)
                value = residual_gradients[0].get(key, sympy.Integer(0))
                lines.append(f"{indent}{self.names[symbol]} = -({self.print(value)}) / slope")
                used |= value.free_symbols
                tear_gradients[tear][key] = symbol
        else:
            lines.append(f"{indent}slope = np.empty(({n}, {n}))")
            for (i, j), entry in sorted(slope_entries.items()):
                lines.append(f"{indent}slope[{i}, {j}] = {self.print(entry)}")
                used |= entry.free_symbols
            lines.append(f"{indent}block_rhs = np.zeros(({n}, {max(len(columns), 1)}))")
            for c, key in enumerate(columns):
                for i in range(n):
                    value = residual_gradients[i].get(key, sympy.Integer(0))
                    if value != 0:
                        lines.append(f"{indent}block_rhs[{i}, {c}] = -({self.print(value)})")
                        used |= value.free_symbols
            lines.append(f"{indent}block_solution = np.linalg.solve(slope, block_rhs)")
            for k, tear in enumerate(block.tearing):
                for c, key in enumerate(columns):
                    symbol = sympy.Symbol(f"d({tear})/d({seed_names[key]})", real=True)
                    lines.append(f"{indent}{self.names[symbol]} = block_solution[{k}, {c}]")
                    tear_gradients[tear][key] = symbol
        items.append(loops.Block(lines, used, {symbol for tear in block.tearing
                                               for symbol in tear_gradients[tear].values()}))
        gradients.update(tear_gradients)
        for assignment in block.inner:
            items.extend(propagate(Statement(assignment.target, assignment.expression),
                                   gradients, seed_names, self.partials))
        return items

    def raw(self, statements: list, indent: str):
        """Statements printed as they are (inside loops; no shared subexpressions)."""
        lines, used = [], set()
        for statement in statements:
            if statement.comment:
                lines.append(f"{indent}# {statement.comment}")
            lines.append(f"{indent}{self.names[statement.target]} = "
                         f"{self.print(statement.expression)}")
            used |= free_symbols(statement.expression)
        return lines, used

    # ------------------------------------------------------------- functions
    def function(self, signature: str, doc: str, items: list, tail, tail_symbols: set):
        """A function: reads of the states and parameters used (by the body or by the
        tail, whose symbols the caller names), the body, then the tail lines, which
        `tail()` prints after the body (an element stored by a loop reads as
        array[k] there)."""
        body, used = self.body(items, "    ", tail_symbols)
        head = self.unpack(used | tail_symbols, "    ")
        lines = [f"def {signature}:", f'    """{doc}"""'] + head + body + tail()
        self.restore_names()
        return lines

    def derivatives_function(self):
        items, _ = self.primal(for_jacobian=False)

        def tail():
            lines = [f"    dx = np.empty({len(self.states)})"]
            for k, state in enumerate(self.states):
                lines.append(f"    dx[{k}] = {self.names[state.derivative]}  # der({state.name})")
            return lines + ["    return dx"]

        return self.function("derivatives(t, x, p, w)",
                             "Time derivatives of the states, in STATE_NAMES order.", items, tail,
                             {state.derivative for state in self.states})

    def jacobian_function(self):
        items, gradients = self.primal(for_jacobian=True)
        entries = []
        for row, state in enumerate(self.states):
            for column, value in sorted(gradients.get(state.derivative, {}).items()):
                if value != 0:
                    entries.append((row, column, value))

        def tail():
            lines = [f"    jac = np.zeros(({len(self.states)}, {len(self.states)}))"]
            for row, column, value in entries:
                lines.append(f"    jac[{row}, {column}] = {self.print(value)}  "
                             f"# d der({self.states[row].name}) / d {self.states[column].name}")
            return lines + ["    return jac"]

        tail_symbols = set().union(*(value.free_symbols for _, _, value in entries))
        return (self.function("jacobian(t, x, p, w)",
                              "Exact Jacobian d(derivatives)/dx, from symbolic forward mode.",
                              items, tail, tail_symbols),
                tuple((row, column) for row, column, _ in entries))

    def outputs_function(self, output_names):
        items, _ = self.primal(for_jacobian=False, everything=True)
        symbols = [sympy.Symbol(name, real=True) for name in output_names]

        def tail():
            lines = [f"    y = np.empty({len(output_names)})"]
            for k, (name, symbol) in enumerate(zip(output_names, symbols)):
                lines.append(f"    y[{k}] = {self.names[symbol]}  # {name}")
            return lines + ["    return y"]

        return self.function("outputs(t, x, p, w)",
                             "Every observable, in OUTPUT_NAMES order.", items, tail,
                             set(symbols))

    def parameters_function(self):
        """derived_parameters(p): each bound parameter from the ones it reads, in
        place; the bindings of an array's elements in one loop (codegen/loops.py),
        reading and writing p by slot (p[190 + 8*i])."""
        lines = ["def derived_parameters(p):",
                 '    """Fills in the parameters bound to expressions of others (in place)."""']
        statements = []
        for parameter in self.reduced.parameters:
            if parameter.binding is None:
                continue
            where = self.describe_file(parameter.location.file) + (
                f":{parameter.location.line}" if parameter.location.line else "")
            statements.append(Statement(parameter.symbol, parameter.binding,
                                        f"{parameter.name} = {parameter.binding}  [{where}]"))
        for segment in loops.schedule(statements, self.renamer):
            if isinstance(segment, loops.Loop):
                lines += self._parameter_loop(segment)
            else:
                lines += self._binding(segment, self._slots(segment), "    ")
        lines.append("    return p")
        return lines

    def _slots(self, statement) -> dict:
        """Each parameter a binding reads or writes, as its slot p[k]."""
        return {q: f"p[{self.parameter_index[q]}]"
                for q in free_symbols(statement.expression) | {statement.target}}

    @staticmethod
    def _binding(statement, slots: dict, indent: str) -> list[str]:
        return [f"{indent}# {statement.comment}",
                f"{indent}{slots[statement.target]} = "
                f"{ScalarPrinter(slots).doprint(statement.expression)}"]

    def _parameter_loop(self, loop) -> list[str]:
        """One loop of element bindings; unrolled where a parameter's slots are not
        evenly spaced over the elements."""
        slots = {}
        for template in loop.templates:
            for symbol in free_symbols(template.expression) | {template.target}:
                if not loops.element_pattern(loop.group, "i").search(str(symbol)):
                    slots[symbol] = f"p[{self.parameter_index[symbol]}]"
                    continue
                numbers = [self.parameter_index[loops.concrete(symbol, loop.group, k)]
                           for k in range(loop.count)]
                stride = numbers[1] - numbers[0]
                if numbers != [numbers[0] + stride * k for k in range(loop.count)]:
                    return [line for unit in zip(*loop.units) for statement in unit
                            for line in self._binding(statement, self._slots(statement),
                                                      "    ")]
                slots[symbol] = f"p[{numbers[0]} + {stride}*i]"
        lines = [f"    # {loop.group}[i] for i in 0..{loop.count - 1}: {len(loop.templates)} "
                 f"bindings, written once for the {loop.count} elements",
                 f"    for i in range({loop.count}):"]
        for template in loop.templates:
            lines += self._binding(template, slots, "        ")
        return lines

    def _print_with_vector(self, expression, vector: str) -> str:
        names = {s: f"{vector}[{str(s)[3:]}]" for s in expression.free_symbols}
        return ScalarPrinter(names).doprint(expression)

    def initial_function(self):
        lines = ["def initial_state(p):", '    """The start vector, from the start values."""',
                 f"    x = np.zeros({len(self.states)})"]
        for k, state in enumerate(self.states):
            if state.start is None:
                lines.append(f"    # {state.name}: no start value declared, starts at 0")
                continue
            expression = state.start.xreplace(
                {s: sympy.Symbol(f"__p{self.parameter_index[s]}", real=True)
                 for s in state.start.free_symbols})
            lines.append(f"    x[{k}] = {self._print_with_vector(expression, 'p')}  "
                         f"# {state.name} start {state.start}")
        lines.append("    return x")
        return lines

    def table_lines(self) -> list[str]:
        """Module-level arrays of every table the functions read (sorted by name):
        breakpoints _X, values _Y, and the per-segment slopes _SLOPE (0 outside)."""
        lines = []
        for table, name in sorted(self.tables.items(), key=lambda item: item[1]):
            where = ""
            if table.location is not None and table.location.file:
                where = f" [{self.describe_file(table.location.file)}" + (
                    f":{table.location.line}]" if table.location.line else "]")
            units = " -> ".join(u or "1" for u in table.units)
            lines += [f"# table {table.name} ({len(table.xs)} points, {units}){where}",
                      f"{name}_X = np.array({_floats(table.xs)})",
                      f"{name}_Y = np.array({_floats(table.ys)})",
                      f"{name}_SLOPE = np.array({_floats(table.slopes())})"]
        return lines

    def work_function(self):
        lines = ["def initial_work(p):",
                 '    """First Newton guesses of the nonlinear loops (their start values)."""',
                 f"    w = np.zeros({max(len(self.work_slots), 1)})"]
        guesses = {}
        for step in self.reduced.steps:
            if isinstance(step, ImplicitBlock) and not step.linear:
                guesses.update(zip(step.tearing, step.guesses))
        for tear, slot in self.work_slots.items():
            guess = guesses[tear]
            expression = guess.xreplace(
                {s: sympy.Symbol(f"__p{self.parameter_index[s]}", real=True)
                 for s in guess.free_symbols if s in self.parameter_index})
            lines.append(f"    w[{slot}] = {self._print_with_vector(expression, 'p')}  # {tear}")
        lines.append("    return w")
        return lines


def _branches_together(segments: list) -> dict:
    """{position of a lifted branch: [it, the later lifted branches of the same
    conditions written with it]}, for groups of two or more.

    A later branch joins the group of the first one with its conditions when
    everything it reads is computed before that first one (or not computed in
    these segments at all: states, parameters, a loop's element inputs), and
    its target is read by nothing before its own place; otherwise it opens a
    group of its own for the branches after it.
    """
    written_at: dict = {}       # symbol -> the position that computes it
    read_first: dict = {}       # symbol -> the first position that reads it
    for position, segment in enumerate(segments):
        items = ([s for unit in segment.units for s in unit]
                 if isinstance(segment, loops.Loop) else [segment])
        for item in items:
            for symbol in loops.reads_of(item):
                read_first.setdefault(symbol, position)
            for symbol in loops.writes_of(item):
                # a symbol computed twice counts as computed last: a branch that
                # computes or reads it stays where it is
                written_at[symbol] = len(segments) if symbol in written_at else position
    groups: dict = {}
    first_of: dict = {}         # conditions -> position of the open group's first branch
    for position, segment in enumerate(segments):
        if not (isinstance(segment, Statement) and segment.plain
                and isinstance(segment.expression, sympy.Piecewise)):
            continue
        conditions = tuple(condition for _, condition in segment.expression.args)
        first = first_of.get(conditions)
        if first is not None and written_at[segment.target] == position \
                and read_first.get(segment.target, position) >= position \
                and all(written_at.get(symbol, -1) < first
                        for symbol in free_symbols(segment.expression)):
            groups[first].append(segment)
            continue
        first_of[conditions] = position
        groups[position] = [segment]
    return {position: group for position, group in groups.items() if len(group) > 1}


def _floats(values) -> str:
    return "[" + ", ".join(repr(float(v)) for v in values) + "]"


def generate(reduced: ReducedSystem, describe_file=None) -> GeneratedModel:
    generator = Generator(reduced, describe_file)
    flat = reduced.flat
    state_names = tuple(s.name for s in reduced.states)
    output_names = tuple(reduced.observables) + tuple(f"der({s})" for s in state_names)
    parameter_names = tuple(p.name for p in reduced.parameters)
    derivatives = generator.derivatives_function()
    jacobian, sparsity = generator.jacobian_function()
    outputs = generator.outputs_function(output_names)
    header = [
        f"# Generated by hydronet {_version} from {generator.describe_file(flat.file)}.",
        f"# Model '{flat.name}': {len(state_names)} states, {len(reduced.observables)} algebraic "
        f"variables, {len(parameter_names)} parameters.",
        "# Each assignment names the component, equation and file:line it came from.",
        "# Do not edit: regenerate with 'hydronet codegen <circuit file>'.",
        "import math",
        "",
        "import numpy as np",
        "",
        f"STATE_NAMES = {state_names!r}",
        f"PARAMETER_NAMES = {parameter_names!r}",
        f"OUTPUT_NAMES = {output_names!r}",
        f"JACOBIAN_SPARSITY = {tuple(sparsity)!r}",
        "",
    ]
    sections = [generator.parameters_function(), generator.initial_function(),
                generator.work_function(), derivatives, jacobian, outputs]
    tables = generator.table_lines()
    if tables:
        header += tables
    lines = header
    for section in sections:
        lines += ["", ""] + section
    source = "\n".join(lines) + "\n"
    digest = hashlib.sha256(source.encode()).hexdigest()
    values = tuple(p.value if p.value is not None else float("nan") for p in reduced.parameters)
    return GeneratedModel(
        name=flat.name, source=source, source_hash=digest, state_names=state_names,
        state_nominals=tuple(s.nominal for s in reduced.states), parameter_names=parameter_names,
        parameter_values=values,
        bound_parameters=tuple(p.name for p in reduced.parameters if p.binding is not None),
        output_names=output_names, jacobian_sparsity=tuple(sparsity),
        work_size=max(len(generator.work_slots), 1), aliases=dict(reduced.aliases),
        reduced=reduced)
