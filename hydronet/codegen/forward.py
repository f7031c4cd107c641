"""Symbolic forward-mode differentiation over a sequence of assignments.

For ``v = e(s1, s2, ...)`` the derivative with respect to a seed variable is
``sum(de/ds_k * ds_k/dseed)``: each partial is differentiated symbolically from
the one equation it belongs to, so the Jacobian costs about as much as the
model itself and is exact (no finite differences, no expression swell from
substituting everything into everything). Only structurally nonzero entries
are created, which gives the sparsity pattern for free.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy

from ..reduce.derivatives import differentiate


@dataclass(frozen=True)
class Statement:
    target: sympy.Symbol
    expression: sympy.Expr
    comment: str = ""
    plain: bool = False      # printed as it is, kept out of shared-subexpression extraction


@functools.lru_cache(maxsize=1 << 14)
def free_symbols(expression) -> frozenset:
    """``expression.free_symbols``, remembered: sympy walks the whole tree again
    on every access, and codegen asks for the symbols of the same statements
    many times (scheduling, loops, shared subexpressions, function heads)."""
    return frozenset(expression.free_symbols)


def derivative_symbol(target: sympy.Symbol, seed: str) -> sympy.Symbol:
    return sympy.Symbol(f"d({target})/d({seed})", real=True)


def propagate(statement: Statement, gradients: dict, seed_names: dict,
              partial=None) -> list[Statement]:
    """Derivative statements of one assignment; records its gradient in place.

    ``gradients`` maps a symbol to {seed key: expression or symbol}; symbols not
    in it do not depend on any seed. ``seed_names`` names each seed key.
    ``partial(statement, symbol)`` differentiates (default: symbolically, every
    time; codegen/loops.py's Partials does it once per array template).
    """
    total: dict = {}
    for item in sorted(free_symbols(statement.expression), key=str):
        inner = gradients.get(item)
        if not inner:
            continue
        slope = (partial(statement, item) if partial is not None
                 else differentiate(statement.expression, item))
        if slope == 0:
            continue
        for key, derivative in inner.items():
            total[key] = total.get(key, sympy.Integer(0)) + slope * derivative
    result = {}
    statements = []
    for key in sorted(total, key=lambda k: seed_names[k]):
        expression = total[key]
        if expression == 0:
            continue
        if expression.is_Number or expression.is_Symbol:
            result[key] = expression
            continue
        symbol = derivative_symbol(statement.target, seed_names[key])
        statements.append(Statement(symbol, expression))
        result[key] = symbol
    gradients[statement.target] = result
    return statements
