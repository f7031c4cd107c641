"""Loops over `count` arrays: one template in place of N pasted copies.

A component array (``pump.cylinder`` with ``count: 9``) flattens into nine
copies of the same equations. Where the statements of element k are those of
element 0 with the index renamed, and element k reads only itself and values
outside the array, the generator writes them once, in a ``for i in range(9):``
loop, with ``pump.cylinder[i]`` in the names and comments.

The steps, in order:

1. *Templates.* Each statement's target names its element: the last ``[k]`` of
   the target (for ``d(a[3].x)/d(seed)`` and ``branch(a[3].x)#0``, of ``a[3].x``).
   Renaming ``a[k]`` to ``a[i]`` in every symbol gives its template; the N
   statements with the same template form a *unit*. A unit is loopable when it
   holds every element 0..N-1 once and no statement reads another element.
2. *Dependencies.* A graph of the units (reads after writes, and rewrites after
   reads) is kept acyclic: a loopable unit on a cycle (element 3 needs a value
   that needs element 5) is split back into its N statements.
3. *Schedule.* A topological order that keeps extending the open loop while it
   can, so that consecutive units of the same array share one loop.

What crosses a loop's boundary: element states and parameters are read inside
the loop through their vector slot (``x[1 + i]``, ``p[347 + 38*i]``); element
values that anything after the loop reads are stored in an array (one per
template) and read back as ``array[k]``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

import networkx
import sympy

from .forward import Statement, free_symbols

_LAST_INDEX = re.compile(r"\[(\d+)\](?!.*\[\d+\])")


@dataclass
class Block:
    """Pre-printed lines (an algebraic loop): what they read and write."""
    lines: list
    reads: set
    writes: set


@dataclass
class Loop:
    group: str                       # "pump.cylinder"
    count: int
    units: list = field(default_factory=list)    # [[Statement of element 0..N-1], ...]
    templates: list = field(default_factory=list)  # the units' Statements with [i]


def owner(name: str) -> str:
    """The variable a statement target stands for (strip der(), d()/d(), branch())."""
    if name.startswith("d(") and ")/d(" in name:
        return owner(name[2:].split(")/d(")[0])
    if name.startswith("branch(") and ")#" in name:
        return owner(name[len("branch("):name.rindex(")#")])
    if name.startswith("der(") and name.endswith(")"):
        return owner(name[len("der("):-1])
    return name


def element_of(target) -> tuple[str, int] | None:
    """(array, index) of the element a target belongs to, or None. A derivative
    of a value outside arrays by an element's state, d(torque)/d(piston[3].p),
    belongs to that element: the Jacobian has one such column per element."""
    name = str(target)
    for candidate in (owner(name), _seed(name)):
        match = _LAST_INDEX.search(candidate) if candidate else None
        if match:
            return candidate[:match.start()], int(match.group(1))
    return None


def _seed(name: str) -> str | None:
    for prefix in ("branch(", ""):
        if name.startswith(prefix + "d(") and ")/d(" in name:
            return name.split(")/d(", 1)[1]
    return None


def element_pattern(group: str, index: int | str):
    return re.compile(r"(?<![\w.\]])" + re.escape(f"{group}[{index}]"))


class Substitution:
    """``expression.xreplace(rule)`` over many expressions, each subexpression
    rebuilt once.

    xreplace rebuilds every node above a replaced symbol, and each rebuild runs
    sympy's evaluation and assumption queries again; it also forgets between
    calls what it rebuilt. The expressions renamed here share much of their
    structure (the partials of one statement, the statements of one element),
    so this walks the tree as ``Basic._xreplace`` does, with the same result,
    but remembers every node it has seen.

    The rule may grow between calls (``extend``) as long as no new key occurs
    in an expression already substituted: what is remembered then stays what
    xreplace with the grown rule gives.
    """

    def __init__(self):
        self.rule: dict = {}
        self.results: dict = {}        # node -> (substituted node, changed)

    def extend(self, rule: dict) -> None:
        self.rule.update(rule)

    def __call__(self, expression):
        if not self.rule:
            return expression
        return self._replace(expression)[0]

    def _replace(self, node):
        replacement = self.rule.get(node)
        if replacement is not None:
            return replacement, True
        known = self.results.get(node)
        if known is not None:
            return known
        arguments = []
        changed = False
        for argument in node.args:
            if hasattr(argument, "_xreplace"):
                argument, argument_changed = self._replace(argument)
                changed |= argument_changed
            arguments.append(argument)
        result = (node.func(*arguments), True) if changed else (node, False)
        self.results[node] = result
        return result


class Renamer:
    """Symbols of one element renamed to the template's [i], with a cache."""

    def __init__(self):
        self.cache: dict = {}
        self.expressions: dict = {}
        self.substitutions: dict = {}   # (group, index) -> Substitution to the template

    def to_template(self, group: str, index: int) -> Substitution:
        """The renaming of element ``index``'s symbols to [i], one per element, so
        that subexpressions its statements share are renamed once."""
        key = (group, index)
        if key not in self.substitutions:
            self.substitutions[key] = Substitution()
        return self.substitutions[key]

    def symbol(self, symbol, group: str, index: int):
        key = (symbol, group, index)
        if key not in self.cache:
            text = str(symbol)
            renamed = element_pattern(group, index).sub(f"{group}[i]", text)
            self.cache[key] = symbol if renamed == text else sympy.Symbol(renamed, real=True)
        return self.cache[key]

    def expression(self, expression, group: str, index: int):
        """(template expression, {symbol: renamed}), or None when it reads another
        element; cached, since every model function renames the same statements."""
        key = (expression, group, index)
        if key not in self.expressions:
            self.expressions[key] = self._expression(expression, group, index)
        return self.expressions[key]

    def _expression(self, expression, group, index):
        others = re.compile(r"(?<![\w.\]])" + re.escape(group) + r"\[(\d+)\]")
        mapping = {}
        for item in free_symbols(expression):
            if any(int(k) != index for k in others.findall(str(item))):
                return None
            renamed = self.symbol(item, group, index)
            if renamed is not item:
                mapping[item] = renamed
        if not mapping:
            return expression, mapping
        # the element's renaming only ever gains symbols not seen before (each
        # symbol is renamed the same way every time), as Substitution requires
        substitution = self.to_template(group, index)
        substitution.extend(mapping)
        return substitution(expression), mapping

    def statement(self, statement: Statement, group: str, index: int) -> Statement | None:
        """The template of a statement, or None when it reads another element."""
        renamed = self.expression(statement.expression, group, index)
        if renamed is None:
            return None
        comment = element_pattern(group, index).sub(f"{group}[i]", statement.comment)
        return Statement(self.symbol(statement.target, group, index), renamed[0], comment,
                         statement.plain)


class Partials:
    """d(expression)/d(symbol) for forward.propagate, computed once per array
    template: element k's statement is renamed to its template, the template
    differentiated (or taken from the cache), and the result renamed back.
    The pump's nine cylinders cost one symbolic differentiation instead of nine
    (symbolic differentiation was most of the codegen time)."""

    def __init__(self, renamer: Renamer):
        self.renamer = renamer
        self.cache: dict = {}       # (template, template symbol) -> template partial
        self.results: dict = {}     # (expression, symbol, element) -> partial
        self.from_template: dict = {}   # element -> Substitution of [i] by the element

    def __call__(self, statement: Statement, symbol):
        # The same partial is asked for again by every propagation over a torn
        # block's inner assignments (by tear, at fixed tears, by state), so
        # each one is computed, and renamed back, once.
        element = element_of(statement.target)
        key = (statement.expression, symbol, element)
        if key not in self.results:
            self.results[key] = self._partial(statement.expression, symbol, element)
        return self.results[key]

    def _partial(self, expression, symbol, element):
        from ..reduce.derivatives import differentiate
        renamed = None
        if element is not None:
            renamed = self.renamer.expression(expression, *element)
        if not renamed or not renamed[1]:   # outside arrays, or reads other elements
            return differentiate(expression, symbol)
        template, forward = renamed
        key = (template, self.renamer.symbol(symbol, *element))
        if key not in self.cache:
            self.cache[key] = differentiate(*key)
        # the partials of one element share most of their terms: rename them once
        if element not in self.from_template:
            self.from_template[element] = Substitution()
        back = self.from_template[element]
        back.extend({v: k for k, v in forward.items()})
        return back(self.cache[key])


def concrete(template_symbol, group: str, index: int):
    return sympy.Symbol(element_pattern(group, "i").sub(f"{group}[{index}]",
                                                        str(template_symbol)), real=True)


def reads_of(item) -> set:
    return free_symbols(item.expression) if isinstance(item, Statement) else item.reads


def writes_of(item) -> set:
    return {item.target} if isinstance(item, Statement) else item.writes


def schedule(items: list, renamer: Renamer) -> list:
    """Items regrouped into Statements, Blocks and Loops, in a valid order."""
    written: dict = {}
    for item in items:
        for symbol in writes_of(item):
            written[symbol] = written.get(symbol, 0) + 1
    counts: dict = {}
    candidates: dict = {}          # (group, template target, template expression) -> positions
    templates: dict = {}           # position -> template Statement
    for position, item in enumerate(items):
        if not isinstance(item, Statement) or written[item.target] > 1:
            continue
        element = element_of(item.target)
        if element is None:
            continue
        group, index = element
        counts[group] = max(counts.get(group, 0), index + 1)
        template = renamer.statement(item, group, index)
        if template is None:
            continue
        templates[position] = template
        key = (group, template.target, template.expression, template.plain)
        candidates.setdefault(key, []).append((index, position))
    unit_of = list(range(len(items)))      # position -> unit id (its first position)
    loop_units: dict = {}                  # unit id -> (group, [positions by index])
    for (group, *_), members in candidates.items():
        indices = sorted(index for index, _ in members)
        if counts[group] < 2 or indices != list(range(counts[group])):
            continue
        positions = [position for _, position in sorted(members)]
        unit = min(positions)
        for position in positions:
            unit_of[position] = unit
        loop_units[unit] = (group, positions)

    while True:
        graph = _unit_graph(items, unit_of)
        cyclic = [unit for component in networkx.strongly_connected_components(graph)
                  if len(component) > 1 for unit in component if unit in loop_units]
        if not cyclic:
            break
        for unit in cyclic:
            for position in loop_units.pop(unit)[1]:
                unit_of[position] = position
    return _ordered(items, graph, loop_units, templates, counts)


def _unit_graph(items: list, unit_of: list):
    graph = networkx.DiGraph()
    graph.add_nodes_from(set(unit_of))
    last_writer: dict = {}
    readers: dict = {}
    for position, item in enumerate(items):
        unit = unit_of[position]
        for symbol in reads_of(item):
            if symbol in last_writer and last_writer[symbol] != unit:
                graph.add_edge(last_writer[symbol], unit)
            readers.setdefault(symbol, set()).add(unit)
        for symbol in writes_of(item):
            for earlier in readers.get(symbol, set()) | ({last_writer[symbol]}
                                                      if symbol in last_writer else set()):
                if earlier != unit:
                    graph.add_edge(earlier, unit)
            last_writer[symbol] = unit
            readers[symbol] = set()
    return graph


def _ordered(items, graph, loop_units, templates, counts) -> list:
    """Kahn's order: extend the open loop first, then scalars, then a new loop."""
    remaining = {unit: graph.in_degree(unit) for unit in graph}
    ready = {unit for unit, degree in remaining.items() if degree == 0}
    result: list = []
    open_group = None
    while ready:
        same = [u for u in ready if u in loop_units and loop_units[u][0] == open_group]
        scalars = [u for u in ready if u not in loop_units]
        unit = min(same or scalars or ready)
        ready.discard(unit)
        if unit in loop_units:
            group, positions = loop_units[unit]
            if open_group != group or not result or not isinstance(result[-1], Loop):
                result.append(Loop(group, counts[group]))
                open_group = group
            result[-1].units.append([items[p] for p in positions])
            result[-1].templates.append(templates[positions[0]])
        else:
            result.append(items[unit])
            open_group = None
        for successor in graph.successors(unit):
            remaining[successor] -= 1
            if remaining[successor] == 0:
                ready.add(successor)
    if any(remaining[u] > 0 for u in remaining):
        raise RuntimeError("codegen: the statements have a dependency cycle")
    return result
