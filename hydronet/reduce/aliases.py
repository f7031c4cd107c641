"""Alias elimination: equations ``a = b`` and ``a = -b`` between variables.

Most equations of a connected network are aliases (node across equalities,
two-port flow balances). Each alias set keeps one representative, preferring
a state, then a variable declared by a component over a port variable, then
the name outside component arrays; every
other member becomes ``±representative`` and disappears from the system. The
names stay reachable as observables.
"""
from __future__ import annotations

import sympy

from ..errors import StructureError
from ..network.flat import FlatSystem
from .reduced import der_symbol

_KIND_RANK = {"variable": 0, "signal": 1, "across": 2, "through": 3}


def _as_alias(residual: sympy.Expr, variables: set):
    """(a, b, sign) when residual is a - b (sign +1) or a + b (sign -1)."""
    if not isinstance(residual, sympy.Add) or len(residual.args) != 2:
        return None
    terms = residual.as_coefficients_dict()
    # symbols first: sorting by name prints the terms, which is slow for the
    # large terms of the equations that are not aliases
    if len(terms) != 2 or not all(term.is_Symbol for term in terms):
        return None
    (first, c1), (second, c2) = sorted(terms.items(), key=lambda item: str(item[0]))
    if str(first) not in variables or str(second) not in variables:
        return None
    if abs(c1) != 1 or abs(c2) != 1:
        return None
    return str(first), str(second), -1 if c1 == c2 else 1


class _SignedUnionFind:
    def __init__(self):
        self.parent: dict = {}

    def find(self, name):
        """(root, sign) with name = sign * root."""
        parent, sign = self.parent.get(name, (name, 1))
        if parent == name:
            return name, 1
        root, root_sign = self.find(parent)
        self.parent[name] = (root, sign * root_sign)
        return root, sign * root_sign

    def union(self, a, b, sign) -> bool:
        """Record a = sign * b; False if that contradicts what is known."""
        root_a, sign_a = self.find(a)
        root_b, sign_b = self.find(b)
        if root_a == root_b:
            return sign_a == sign * sign_b
        self.parent[root_a] = (root_b, sign * sign_b * sign_a)
        return True


def eliminate_aliases(flat: FlatSystem, residuals: list, differentiated: list):
    """Returns (residuals kept with their origins, alias map, states, and
    {representative: members of its alias set})."""
    variables = set(flat.variables)
    order = {name: k for k, name in enumerate(flat.variables)}
    union = _SignedUnionFind()
    kept = []
    for residual, equation in zip(residuals, flat.equations):
        alias = _as_alias(residual, variables)
        if alias is None:
            kept.append((residual, equation.origin))
            continue
        a, b, sign = alias
        if not union.union(a, b, sign):
            raise StructureError(f"the equations force {a} = {b} and {a} = -{b} at once",
                                 location=equation.origin.location,
                                 instance=equation.origin.instance,
                                 fix="check the signs of the port flows in this component")

    members: dict = {}
    for name in flat.variables:
        root, _ = union.find(name)
        members.setdefault(root, []).append(name)
    differentiated_set = set(differentiated)

    def rank(name):
        variable = flat.variables[name]
        # fewer array indices first: a node shared by every element of an array is
        # better named by the part outside it (codegen can then loop over the array)
        return (name not in differentiated_set, _KIND_RANK.get(variable.kind, 9),
                name.count("["), order[name])

    aliases = {}
    replacements = {}
    states = []
    groups = {}  # representative -> every member of its alias set
    for root, group in members.items():
        representative = min(group, key=rank)
        # Keyed by the representative, not the union-find root: callers look a
        # state's alias set up by the state's name (fix: keyed by root, the start
        # value of an alias and the joined-states check were missed whenever the
        # root was not the representative).
        groups[representative] = group
        _, representative_sign = union.find(representative)
        if representative in differentiated_set:
            states.append(representative)
        for name in group:
            if name == representative:
                continue
            _, name_sign = union.find(name)
            sign = name_sign * representative_sign
            aliases[name] = (sign, representative)
            replacements[sympy.Symbol(name, real=True)] = sign * sympy.Symbol(representative,
                                                                             real=True)
            if name in differentiated_set:
                replacements[der_symbol(name)] = sign * der_symbol(representative)
    kept = [(residual.xreplace(replacements), origin) for residual, origin in kept]
    states.sort(key=lambda name: order[name])
    return kept, aliases, states, groups
