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
    # the chain rule through an inner function leaves Subs(Derivative(f(xi), xi), xi, g):
    # evaluate the derivative at xi first (fix: d/dt abs(mod(...)) printed 'Subs(...)')
    expr = expr.replace(lambda e: isinstance(e, sympy.Subs),
                        lambda e: clean_derivative(e.expr).subs(dict(zip(e.variables,
                                                                         e.point))))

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


def second_der_symbol(name: str) -> sympy.Symbol:
    """The placeholder for der(der(name)), resolved after alias elimination."""
    return sympy.Symbol(f"der(der({name}))", real=True)


def expand_derivatives(flat: FlatSystem) -> tuple[list, list, list]:
    """Residuals with der() replaced, the names of the differentiated variables,
    and the names of the variables differentiated twice (der(der(x)))."""
    variables = set(flat.variables)
    differentiated: dict[str, None] = {}
    twice: dict[str, None] = {}
    residuals = []
    for equation in flat.equations:
        def replace(der_call, origin=equation.origin):
            (argument,) = der_call.args
            if argument.is_Symbol and str(argument) in variables:
                differentiated.setdefault(str(argument))
                return der_symbol(str(argument))
            name = str(argument)
            if argument.is_Symbol and name.startswith("der(") and name[4:-1] in variables \
                    and not name.startswith("der(der("):
                # der(der(x)): the inner der() was replaced first. Resolved by
                # resolve_second_derivatives through x's kinematic equation.
                twice.setdefault(name[4:-1])
                return second_der_symbol(name[4:-1])
            # sympy replaces inner der() first, so a nested one shows up as a der(...)
            # symbol (fix: it was then taken as a constant, and der(der(x) * x)
            # silently became der(x)**2).
            if argument.has(Der) or any(str(s).startswith("der(")
                                        for s in argument.free_symbols):
                raise StructureError("der() of an expression that contains der() is not "
                                     "supported (der(der(x)) of a variable is)",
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
    return residuals, list(differentiated), list(twice)


def _prescribed_acceleration(kept: list, name: str, variables: set):
    """d2/dt2 of x when an equation fixes x = f(parameters, time) (a Fixed or a
    prescribed-angle flange): 0 for a held flange. None if there is no such equation."""
    target = sympy.Symbol(name, real=True)
    for residual, _ in kept:
        if target not in residual.free_symbols:
            continue
        others = [s for s in residual.free_symbols if s != target]
        if any(str(s) in variables or str(s).startswith("der(") for s in others):
            continue
        coefficient = differentiate(residual, target)
        if coefficient.has(target) or coefficient == 0:
            continue
        position = -residual.xreplace({target: sympy.Integer(0)}) / coefficient
        return differentiate(differentiate(position, TIME), TIME)
    return None


def resolve_second_derivatives(kept: list, aliases: dict, twice: list, states: list,
                               origins: dict, variables: set = frozenset()) -> list:
    """Replace each der(der(x)) by der(v), where x's kinematic equation der(x) = v
    names another state v (as Inertia's der(phi) == w, Mass's der(s) == v).

    This is what lets a part attached to a body read the body's acceleration
    through its flange (a piston's M_p z'' contains the swash plate's angular
    acceleration): the body's own equation of motion then forms a linear
    algebraic loop in der(v), which the reduction solves exactly.
    """
    if not twice:
        return kept
    state_set = set(states)
    replacements = {}
    for name in twice:
        sign, representative = aliases.get(name, (1, name))
        target = der_symbol(representative)
        rate = None
        for residual, _ in kept:
            terms = residual.as_coefficients_dict()
            if len(terms) != 2 or abs(terms.get(target, 0)) != 1:
                continue
            (other, coefficient), = [(k, c) for k, c in terms.items() if k != target]
            if other.is_Symbol and str(other) in state_set and abs(coefficient) == 1:
                rate = (-coefficient / terms[target]) * der_symbol(str(other))
                break
        if rate is None:
            rate = _prescribed_acceleration(kept, representative, variables)
        if rate is None:
            origin = origins[name]
            raise StructureError(
                f"der(der({name})) needs {representative} to be a state with a kinematic "
                f"equation der({representative}) == v, where v is a state itself, or to be "
                "fixed by parameters and time",
                location=origin.location, instance=origin.instance,
                fix="connect the flange to a body that declares its velocity as a state "
                    "(mechanical/rotational/Inertia, mechanical/translational/Mass)")
        replacements[second_der_symbol(name)] = sign * rate
    return [(residual.xreplace(replacements), origin) for residual, origin in kept]
