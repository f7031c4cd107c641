"""Solving each block of the BLT form.

A one-equation block linear in its unknown is solved symbolically. A larger
block is torn: a few tearing variables are chosen so that the other unknowns
follow one by one from explicit assignments, and the remaining residual
equations determine the tearing variables. Blocks linear in their tearing
variables are solved exactly (in closed form for one tearing variable, by a
dense linear solve otherwise); nonlinear blocks by Newton's method with the
block's symbolic Jacobian, in the generated code.
"""
from __future__ import annotations

import sympy

from ..errors import StructureError
from .derivatives import differentiate
from .reduced import Assignment, ImplicitBlock
from .structure import linear_coefficient


def solve_block(indices: list, equations: list, assigned: dict, guesses: dict,
                nominals: dict):
    """Steps (Assignments or one ImplicitBlock) that compute the block's unknowns."""
    if len(indices) == 1:
        (k,) = indices
        residual, origin = equations[k]
        unknown = assigned[k]
        solved = linear_coefficient(residual, unknown)
        if solved is not None:
            coefficient, rest = solved
            return [Assignment(unknown, -rest / coefficient, origin)]
    return [_torn_block(indices, equations, assigned, guesses, nominals)]


def _torn_block(indices, equations, assigned, guesses, nominals) -> ImplicitBlock:
    remaining_unknowns = sorted((assigned[k] for k in indices), key=str)
    remaining = list(indices)
    inner: list[Assignment] = []
    tearing: list = []
    residuals: list = []
    while remaining:
        progress = True
        while progress:
            progress = False
            for k in list(remaining):
                residual, origin = equations[k]
                present = [u for u in remaining_unknowns if residual.has(u)]
                if not present:
                    residuals.append((residual, origin))
                    remaining.remove(k)
                    progress = True
                elif len(present) == 1:
                    solved = linear_coefficient(residual, present[0])
                    if solved is not None:
                        coefficient, rest = solved
                        inner.append(Assignment(present[0], -rest / coefficient, origin))
                        remaining_unknowns.remove(present[0])
                        remaining.remove(k)
                        progress = True
        if not remaining:
            break
        # Tear the unknown that appears in the most unsolved equations.
        counts = {u: sum(1 for k in remaining if equations[k][0].has(u))
                  for u in remaining_unknowns}
        tear = max(remaining_unknowns, key=lambda u: (counts[u], -remaining_unknowns.index(u)))
        tearing.append(tear)
        remaining_unknowns.remove(tear)
    linear = _is_linear(tearing, inner, residuals)
    return ImplicitBlock(tuple(tearing), tuple(inner), tuple(residuals), linear,
                         tuple(guesses.get(str(t), sympy.Integer(0)) for t in tearing),
                         tuple(nominals.get(str(t), 1.0) for t in tearing))


def substitute_inner(expression: sympy.Expr, inner) -> sympy.Expr:
    """Expression with the block's inner assignments substituted (last first)."""
    for assignment in reversed(inner):
        expression = expression.xreplace({assignment.target: assignment.expression})
    return expression


def _is_linear(tearing, inner, residuals) -> bool:
    for residual, _ in residuals:
        full = substitute_inner(residual, inner)
        for relation in full.atoms(sympy.core.relational.Relational):
            if any(relation.has(t) for t in tearing):
                return False
        for t in tearing:
            first = differentiate(full, t)
            if any(first.has(u) for u in tearing):
                return False
    return True


def closed_form(block: ImplicitBlock):
    """For a linear block with one tearing variable: its explicit assignment."""
    (tear,) = block.tearing
    (residual, origin), = block.residuals
    full = substitute_inner(residual, block.inner)
    coefficient = differentiate(full, tear)
    if coefficient == 0 or coefficient.is_zero:
        # Fix: a linear loop whose equations are linearly dependent used to give
        # 'tear := zoo' (complex infinity) and a "successful" run of garbage.
        origins = block.origins
        listed = "\n    ".join(f"{o}{(' ' + repr(o.text)) if o.text else ''}" for o in origins)
        raise StructureError(
            f"the equations of a linear algebraic loop in {', '.join(map(str, block.tearing))} "
            f"and {', '.join(str(a.target) for a in block.inner) or 'nothing else'} are linearly "
            "dependent, so they do not determine these variables:\n    " + listed,
            location=origin.location, instance=origin.instance,
            fix="one of these equations repeats (or contradicts) the others; replace it by "
                "the law that is missing")
    rest = full.xreplace({tear: sympy.Integer(0)})
    return Assignment(tear, -rest / coefficient, origin)
