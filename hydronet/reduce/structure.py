"""Structural analysis: which equation determines which unknown, and in what order.

A maximum bipartite matching (networkx Hopcroft-Karp) pairs equations with
unknowns; when it is not perfect the system is over- or under-determined and
the report lists the suspects with their origins. Blocks are the strongly
connected components of the equation dependency graph, in topological order
(Tarjan via networkx), exactly the block lower triangular (BLT) form.
"""
from __future__ import annotations

import networkx as nx
import sympy

from ..errors import StructureError


def _describe(origin) -> str:
    text = f" '{origin.text}'" if origin.text else ""
    return f"{origin}{text}"


def match(equations: list, unknowns: list, context: dict):
    """Perfect matching {equation index: unknown} or a StructureError."""
    unknown_set = set(unknowns)
    graph = nx.Graph()
    equation_nodes = [("eq", k) for k in range(len(equations))]
    graph.add_nodes_from(equation_nodes)
    graph.add_nodes_from(("var", u) for u in unknowns)
    incidence = []
    for k, (residual, _) in enumerate(equations):
        present = sorted((s for s in residual.free_symbols if s in unknown_set), key=str)
        incidence.append(present)
        for item in present:
            graph.add_edge(("eq", k), ("var", item))
    matching = nx.bipartite.hopcroft_karp_matching(graph, top_nodes=equation_nodes)
    assigned = {k: matching[("eq", k)][1] for k in range(len(equations))
                if ("eq", k) in matching}
    if len(assigned) == len(equations) == len(unknowns):
        return assigned, incidence
    _report(equations, unknowns, assigned, incidence, graph, matching, context)


def _report(equations, unknowns, assigned, incidence, graph, matching, context):
    matched_unknowns = set(assigned.values())
    free_equations = [k for k in range(len(equations)) if k not in assigned]
    free_unknowns = [u for u in unknowns if u not in matched_unknowns]
    summary = (f"{len(equations)} equations for {len(unknowns)} unknowns "
               f"({len(context['states'])} states)")
    if free_equations:
        # Equations reachable from an unmatched equation by alternating paths are the
        # over-determined part (Dulmage-Mendelsohn).
        suspects = _alternating_reach(graph, matching, [("eq", k) for k in free_equations])
        suspect_equations = sorted(k for kind, k in suspects if kind == "eq")
        lines = [_describe(equations[k][1]) for k in suspect_equations[:12]]
        high_index = high_index_hint(context)
        what = (f"the system is over-determined: {summary}; these equations compete for the "
                "same unknowns:\n    " + "\n    ".join(lines))
        if free_unknowns:
            # With as many equations as unknowns, some unknowns are then left with no
            # equation: name them too (fix: the report only listed the equations).
            left = [f"{context['display'](u)} (from {context['origin_of'](u)})"
                    for u in free_unknowns[:12]]
            what += "\n  while nothing determines:\n    " + "\n    ".join(left)
        fix = high_index or ("remove a redundant equation, or check that no variable is set "
                             "twice (e.g. a pressure fixed by a source AND a volume)")
        raise StructureError(what, location=equations[suspect_equations[0]][1].location,
                             instance=equations[suspect_equations[0]][1].instance, fix=fix)
    names = [context["display"](u) for u in free_unknowns[:12]]
    origins = [context["origin_of"](u) for u in free_unknowns[:12]]
    lines = [f"{name} (from {origin})" for name, origin in zip(names, origins)]
    raise StructureError(
        f"the system is under-determined: {summary}; nothing determines:\n    "
        + "\n    ".join(lines),
        location=origins[0].location if origins else None,
        instance=origins[0].instance if origins else None,
        fix="add the missing equation in that component, or connect the port that "
            "should set it")


def _alternating_reach(graph, matching, starts):
    seen = set(starts)
    frontier = list(starts)
    while frontier:
        node = frontier.pop()
        for neighbour in graph.neighbors(node):
            partner = matching.get(neighbour)
            if partner is not None and partner not in seen:
                seen.add(partner)
                frontier.append(partner)
    return seen


def high_index_hint(context) -> str | None:
    """Name the parts when two capacitances (states) are joined with nothing between."""
    groups = context["state_groups"]
    for state, members in groups.items():
        differentiated = [m for m in members if m in context["differentiated"]
                          and context["is_declared"](m)]
        instances = sorted({context["instance_of"](m) for m in differentiated})
        if len(instances) >= 2:
            return (f"high-index system: {', '.join(instances)} each have their own state "
                    f"({', '.join(differentiated)}) but are joined directly, so their states "
                    "are forced equal. Put a resistance (an orifice or a pipe) between them, "
                    "or merge them into one part")
    return None


def blocks(equations: list, assigned: dict, incidence: list) -> list:
    """Strongly connected blocks in evaluation order; each a sorted list of indices."""
    solved_by = {unknown: k for k, unknown in assigned.items()}
    graph = nx.DiGraph()
    graph.add_nodes_from(range(len(equations)))
    for k, present in enumerate(incidence):
        for unknown in present:
            source = solved_by[unknown]
            if source != k:
                graph.add_edge(source, k)
    condensed = nx.condensation(graph)
    members = {c: sorted(condensed.nodes[c]["members"]) for c in condensed.nodes}
    order = nx.lexicographical_topological_sort(condensed, key=lambda c: members[c][0])
    return [members[c] for c in order]


def linear_coefficient(residual: sympy.Expr, unknown: sympy.Symbol):
    """(coefficient, rest) if residual = coefficient*unknown + rest with the
    coefficient free of the unknown, else None."""
    from .derivatives import differentiate
    for relation in residual.atoms(sympy.core.relational.Relational):
        if relation.has(unknown):
            return None  # the unknown switches a branch: not linear
    coefficient = differentiate(residual, unknown)
    if coefficient.has(unknown) or coefficient == 0:
        return None
    rest = residual.xreplace({unknown: sympy.Integer(0)})
    return coefficient, rest
