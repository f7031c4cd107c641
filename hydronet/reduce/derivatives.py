"""der() in the flat equations: states, and the chain rule for expressions.

``der(x)`` of a variable makes x a state and becomes the unknown ``der(x)``.
``der(f(x, y, time))`` of an expression is expanded by the chain rule into
``df/dx der(x) + df/dy der(y) + df/dtime``, so each variable inside becomes a
state. Parameters are constant.
"""
from __future__ import annotations

import sympy

from ..errors import StructureError
from ..lang.expressions import TIME, Der
from ..network.flat import FlatSystem
from .reduced import der_symbol


def clean_derivative(expr: sympy.Expr) -> sympy.Expr:
    """Remove the distributions and unevaluated derivatives sympy's diff leaves
    behind for piecewise-smooth functions (their value is 0 almost everywhere)."""
    if not expr.has(sympy.DiracDelta, sympy.Derivative):
        return expr
    expr = expr.replace(lambda e: isinstance(e, sympy.DiracDelta), lambda e: sympy.Integer(0))

    def evaluate(derivative):
        inner, variables = derivative.expr, derivative.variables
        if isinstance(inner, sympy.Mod) and len(variables) == 1:
            return clean_derivative(sympy.diff(inner.args[0], variables[0]))
        if isinstance(inner, (sympy.floor, sympy.ceiling, sympy.sign, sympy.Heaviside)):
            return sympy.Integer(0)
        raise StructureError(f"hydronet cannot differentiate {inner} symbolically",
                             fix="rewrite the expression with smooth functions, min/max, "
                                 "abs or 'a if c else b'")

    return expr.replace(lambda e: isinstance(e, sympy.Derivative), evaluate)


def differentiate(expr: sympy.Expr, variable: sympy.Symbol) -> sympy.Expr:
    return clean_derivative(sympy.diff(expr, variable))


def expand_derivatives(flat: FlatSystem) -> tuple[list, list]:
    """Residuals with der() replaced, and the names of the differentiated variables."""
    variables = set(flat.variables)
    differentiated: dict[str, None] = {}
    residuals = []
    for equation in flat.equations:
        def replace(der_call, origin=equation.origin):
            (argument,) = der_call.args
            if argument.is_Symbol and str(argument) in variables:
                differentiated.setdefault(str(argument))
                return der_symbol(str(argument))
            # sympy replaces inner der() first, so a nested one shows up as a der(...)
            # symbol (fix: it was then taken as a constant, and der(der(x) * x)
            # silently became der(x)**2).
            if argument.has(Der) or any(str(s).startswith("der(")
                                        for s in argument.free_symbols):
                raise StructureError("der() inside der() is not supported",
                                     location=origin.location, instance=origin.instance,
                                     fix="introduce a variable for the inner derivative")
            total = differentiate(argument, TIME)
            for item in sorted(argument.free_symbols, key=str):
                if str(item) in variables:
                    differentiated.setdefault(str(item))
                    total += differentiate(argument, item) * der_symbol(str(item))
            return total

        residual = equation.residual
        if residual.has(Der):
            residual = residual.replace(lambda e: isinstance(e, Der), replace)
        residuals.append(residual)
    return residuals, list(differentiated)
