"""The reduce stage: FlatSystem -> ReducedSystem.

der() expansion, alias elimination, matching, BLT ordering, and the solution
of each block (symbolic where possible, torn and numeric otherwise).
"""
from __future__ import annotations

import warnings

import networkx as nx
import sympy

from ..errors import HighIndexWarning, StructureError
from ..lang.expressions import evaluate
from ..network.flat import FlatSystem
from .aliases import eliminate_aliases
from .blocks import closed_form, solve_block
from .derivatives import expand_derivatives, resolve_second_derivatives
from .reduced import (Assignment, ImplicitBlock, ReducedSystem, State, Statistics,
                      der_symbol)
from .structure import blocks, high_index_hint, match

__all__ = ["reduce_system", "ReducedSystem", "Assignment", "ImplicitBlock", "State"]


def _ordered_parameters(flat: FlatSystem) -> list:
    """Free parameters first (declaration order), then bound ones in dependency order."""
    free = [p for p in flat.parameters.values() if p.binding is None]
    graph = nx.DiGraph()
    bound = [p for p in flat.parameters.values() if p.binding is not None]
    order = {p.name: k for k, p in enumerate(flat.parameters.values())}
    for parameter in bound:
        graph.add_node(parameter.name)
        for item in parameter.binding.free_symbols:
            if flat.parameters[str(item)].binding is not None:
                graph.add_edge(str(item), parameter.name)
    names = nx.lexicographical_topological_sort(graph, key=lambda n: order[n])
    return free + [flat.parameters[name] for name in names]


def reduce_system(flat: FlatSystem) -> ReducedSystem:
    residuals, differentiated, twice = expand_derivatives(flat)
    kept, aliases, state_names, groups = eliminate_aliases(flat, residuals, differentiated)
    kept = resolve_second_derivatives(kept, aliases, twice, state_names,
                                      {name: flat.variables[name].origin for name in twice},
                                      set(flat.variables))
    kept, state_names, demoted = _demote_port_states(flat, kept, state_names)
    states = []
    for name in state_names:
        variable = flat.variables[name]
        start = variable.start
        if start is None:  # take a start value declared on one of its aliases
            for member in groups.get(name, []):
                if flat.variables[member].start is not None:
                    sign = aliases[member][0]
                    start = sign * flat.variables[member].start
                    break
        states.append(State(name, variable.unit, start, variable.nominal, variable.doc))
    state_set = set(state_names)
    algebraic = [name for name in flat.variables if name not in aliases and name not in state_set]
    unknowns = ([der_symbol(name) for name in state_names]
                + [der_symbol(name) for name in demoted]
                + [sympy.Symbol(name, real=True) for name in algebraic])

    def display(unknown):
        return str(unknown)

    def origin_of(unknown):
        name = str(unknown)
        if name.startswith("der("):
            name = name[4:-1]
        return flat.variables[name].origin

    instance_groups = {name: groups.get(name, [name]) for name in state_names}
    _check_joined_states(flat, instance_groups, set(differentiated))
    context = {
        "states": state_names, "display": display, "origin_of": origin_of,
        "state_groups": instance_groups, "differentiated": set(differentiated),
        "instance_of": lambda name: flat.variables[name].origin.instance or "<circuit>",
        "is_declared": lambda name: flat.variables[name].kind == "variable",
    }
    _check_constraints(kept, unknowns, context)
    assigned, incidence = match(kept, unknowns, context)
    guesses = {name: v.start for name, v in flat.variables.items() if v.start is not None}
    nominals = {name: v.nominal for name, v in flat.variables.items()}
    steps = []
    statistics = Statistics(variables=len(flat.variables), equations=len(flat.equations),
                            aliases_removed=len(aliases), states=len(states),
                            algebraic=len(algebraic))
    for block in blocks(kept, assigned, incidence):
        statistics.blocks += 1
        statistics.block_sizes.append(len(block))
        for step in solve_block(block, kept, assigned, guesses, nominals):
            if isinstance(step, ImplicitBlock):
                statistics.implicit_blocks += 1
                if step.linear and len(step.tearing) == 1:
                    steps.append(closed_form(step))
                    steps.extend(step.inner)
                    continue
                if not step.linear:
                    statistics.nonlinear_blocks += 1
            steps.append(step)
    observables = list(algebraic)
    return ReducedSystem(flat=flat, states=states, parameters=_ordered_parameters(flat),
                         steps=steps, aliases=aliases, observables=observables,
                         statistics=statistics)


def _is_constraint(residual, unknown_set) -> bool:
    return not any(s in unknown_set for s in residual.free_symbols)


def _demote_port_states(flat: FlatSystem, kept: list, state_names: list):
    """Index reduction for der() of port variables (a damper's flange positions).

    der() of a port variable makes it a state, but a port variable is often
    fixed by the rest of the circuit: a Damper's flange joined to a Fixed
    flange gives the constraint ``flange.s == s0`` on a 'state'. For each such
    constraint g(states, parameters, time) = 0 on a state that is a port
    variable (never one a component declared under 'variables:', whose
    constraint stays a reported error), that state becomes algebraic, solved
    from g, and its derivative (a 'dummy derivative') is solved from dg/dt = 0
    by the chain rule. Returns (kept, remaining state names, demoted names).

    (Fix: without this every Damper next to a Fixed, or between a Mass and a
    Fixed, failed with "constrains only states and parameters".)
    """
    from dataclasses import replace
    from ..lang.expressions import TIME
    from .derivatives import differentiate
    states = list(state_names)
    demoted: list = []
    algebraic = {sympy.Symbol(n, real=True) for n in flat.variables} - {
        sympy.Symbol(n, real=True) for n in states}
    while True:
        unknown_set = ({der_symbol(n) for n in states + demoted} | algebraic)
        for position, (residual, origin) in enumerate(kept):
            if residual == 0 or not _is_constraint(residual, unknown_set):
                continue
            candidates = [n for n in states if sympy.Symbol(n, real=True) in residual.free_symbols
                          and flat.variables[n].kind != "variable"]
            if candidates:
                break
        else:
            return kept, states, demoted
        name = candidates[0]
        states.remove(name)
        demoted.append(name)
        algebraic.add(sympy.Symbol(name, real=True))
        rate = differentiate(residual, TIME)
        for item in sorted(residual.free_symbols, key=str):
            if str(item) in flat.variables:
                rate += differentiate(residual, item) * der_symbol(str(item))
        kept = kept + [(rate, replace(origin, item=f"d/dt of {origin.item}"))]


def _check_constraints(kept, unknowns, context) -> None:
    """An equation with no unknown left relates only states and parameters: high index."""
    unknown_set = set(unknowns)
    for residual, origin in kept:
        if residual == 0:
            raise StructureError("this equation became 0 = 0 after removing aliases: it "
                                 "repeats what other equations say", location=origin.location,
                                 instance=origin.instance, fix="remove the redundant equation")
        if not any(s in unknown_set for s in residual.free_symbols):
            involved = sorted(str(s) for s in residual.free_symbols if str(s) in
                              context["differentiated"] or str(s) in context["states"])
            hint = high_index_hint(context)
            raise StructureError(
                f"equation '{origin.item}' constrains only states and parameters "
                f"({', '.join(involved) or 'none'}): a high-index system",
                location=origin.location, instance=origin.instance,
                fix=hint or "a state must not be fixed by an algebraic equation; remove the "
                            "der() of one of these variables or the constraint")


def _check_joined_states(flat: FlatSystem, groups: dict, differentiated: set) -> None:
    """Two parts whose states are joined with nothing between them (a high-index
    system, e.g. two volumes connected directly). Their states are exactly equal, so
    hydronet keeps one state for both (what index reduction would do); it says so,
    and refuses when their start values disagree, since no solution starts there."""
    values = flat.parameter_values()
    for state, members in groups.items():
        # Only variables a component declares (a Volume's p) are storages; a
        # port variable under der() (a Damper's flange position) is not, so a
        # Damper on a Mass is not "two states joined" (fix: it was warned as one).
        joined = [m for m in members if m in differentiated
                  and flat.variables[m].kind == "variable"]
        instances = sorted({flat.variables[m].origin.instance or "<circuit>" for m in joined})
        if len(instances) < 2:
            continue
        starts = {}
        for name in joined:
            start = flat.variables[name].start
            if start is not None:
                starts[name] = evaluate(start, values)  # float arithmetic, not sympy's
        described = ", ".join(f"{name} = {value:.6g}" for name, value in starts.items())
        # Point at the node of the circuit that joins them (fix: the error pointed
        # at the Volume's own file, where nothing is wrong).
        origin = flat.variables[joined[1]].origin
        group = {sympy.Symbol(m, real=True) for m in members}
        for equation in flat.equations:
            if (equation.origin.component == "node" and len(equation.residual.free_symbols) > 1
                    and equation.residual.free_symbols <= group):
                origin = equation.origin
                break
        if starts and max(starts.values()) - min(starts.values()) > 1e-9 * max(
                1.0, max(abs(v) for v in starts.values())):
            raise StructureError(
                f"high-index system: {' and '.join(instances)} are joined directly "
                f"({origin.item}), so their states {', '.join(joined)} are forced equal, but "
                f"they start at different values ({described})", location=origin.location,
                instance=instances[-1],
                fix="put a resistance (an orifice or a pipe) between them, or give them the "
                    "same start value")
        warnings.warn(HighIndexWarning(
            f"{' and '.join(instances)} are joined directly ({origin.item} at "
            f"{origin.location}, no resistance between them); their states "
            f"{', '.join(joined)} are equal, so hydronet keeps one state for them. Put an "
            "orifice between them if they should differ."), stacklevel=2)
