"""The safe expression parser: Python syntax, walked into sympy, nothing run.

Equations and parameter expressions in hydronet files are parsed with
``ast.parse`` and every node is checked against a whitelist before it becomes
a sympy object. Nothing is evaluated by Python (no ``eval``, no ``sympify`` of
raw text), names are only names, and literal arithmetic is bounded, so a
stranger's file cannot run code or exhaust the machine (``9**9**9**9``).

Names become real sympy Symbols whose name is the dotted path as written
(``port.p``, ``piston[3].p``); later stages resolve them. ``der(x)`` becomes
`Der`; ``fluid.rho(p)`` becomes an undefined function named ``fluid.rho``.
"""
from __future__ import annotations

import ast
import math

import sympy

from ..errors import ExpressionError, Location, did_you_mean
from .tables import TABLE_FUNCTIONS

MAX_TEXT = 20_000
MAX_NODES = 5_000
MAX_INTEGER = 10**15
MAX_EXPONENT = 1_000

TIME = sympy.Symbol("time", real=True)


class Der(sympy.Function):
    """der(x): the time derivative of x, resolved by the reduction stage."""

    nargs = 1


class Maximum(sympy.Function):
    """max(a, b). sympy's own Max compares its arguments symbolically every time an
    expression is rebuilt (9 s of the 13.7 s flattening of the pump, profiled);
    this one only folds numbers and equal arguments. d/da = H(a - b)."""

    nargs = 2
    is_real = True

    @classmethod
    def eval(cls, a, b):
        if a.is_Number and b.is_Number:
            return a if a >= b else b
        if a == b:
            return a
        return None

    def fdiff(self, argindex=1):
        a, b = self.args
        return sympy.Heaviside(a - b if argindex == 1 else b - a)


class Minimum(sympy.Function):
    """min(a, b), as `Maximum`. d/da = H(b - a)."""

    nargs = 2
    is_real = True

    @classmethod
    def eval(cls, a, b):
        if a.is_Number and b.is_Number:
            return a if a <= b else b
        if a == b:
            return a
        return None

    def fdiff(self, argindex=1):
        a, b = self.args
        return sympy.Heaviside(b - a if argindex == 1 else a - b)


def _fold(function):
    def folded(*arguments):
        result = arguments[0]
        for argument in arguments[1:]:
            result = function(result, argument)
        return result
    return folded


def _clip(x, lower, upper):
    return Minimum(Maximum(x, lower), upper)


FUNCTIONS = {
    "sqrt": (1, sympy.sqrt), "exp": (1, sympy.exp), "log": (1, sympy.log),
    "sin": (1, sympy.sin), "cos": (1, sympy.cos), "tan": (1, sympy.tan),
    "asin": (1, sympy.asin), "acos": (1, sympy.acos), "atan": (1, sympy.atan),
    "atan2": (2, sympy.atan2), "sinh": (1, sympy.sinh), "cosh": (1, sympy.cosh),
    "tanh": (1, sympy.tanh), "abs": (1, sympy.Abs), "sign": (1, sympy.sign),
    "floor": (1, sympy.floor), "mod": (2, sympy.Mod),
    "min": (None, _fold(Minimum)), "max": (None, _fold(Maximum)), "clip": (3, _clip),
    "der": (1, Der),
}
CONSTANTS = {"pi": sympy.pi, "time": TIME}
MAX_MAGNITUDE = 1e300


def _sign(x):
    return 1.0 if x > 0 else (-1.0 if x < 0 else 0.0)


# The same functions on floats, for calls whose arguments are all numbers.
FLOAT_FUNCTIONS = {
    "sqrt": math.sqrt, "exp": math.exp, "log": math.log, "sin": math.sin, "cos": math.cos,
    "tan": math.tan, "asin": math.asin, "acos": math.acos, "atan": math.atan,
    "atan2": math.atan2, "sinh": math.sinh, "cosh": math.cosh, "tanh": math.tanh,
    "abs": abs, "sign": _sign, "floor": math.floor, "mod": lambda a, b: a % b,
    "min": min, "max": max, "clip": lambda x, lower, upper: min(max(x, lower), upper),
}
ALLOWED = ("use numbers, names (V, port.p, piston[3].p), + - * / **, comparisons, "
           "and/or/not, 'a if c else b', fluid.name(...), the table functions "
           "interp(table, x) and interp_periodic(table, x, period), and the functions "
           + ", ".join(sorted(FUNCTIONS)))


def symbol(name: str) -> sympy.Symbol:
    """The one sympy symbol hydronet uses for a (dotted) name."""
    return sympy.Symbol(name, real=True)


def _number(value) -> sympy.Expr:
    if isinstance(value, bool):
        return sympy.Integer(int(value))
    if isinstance(value, int):
        return sympy.Integer(value)
    return sympy.Float(repr(float(value)))


def _numeric_value(expr) -> float | None:
    if expr.is_Number:
        return float(expr)
    return None


class _Walker:
    def __init__(self, text: str, location: Location | None, what: str):
        self.text = text
        self.location = location
        self.what = what

    def fail(self, message: str, fix: str | None = None):
        # every refusal says what is allowed (fix: most had no 'Fix:' line)
        raise ExpressionError(f"{message} in {self.what} '{self.text[:120]}'",
                              location=self.location, fix=fix or ALLOWED)

    def name_of(self, node) -> str:
        """Dotted name of a Name / Attribute / Subscript chain, e.g. piston[3].p."""
        if isinstance(node, ast.Name):
            if node.id.startswith("_"):
                self.fail(f"names may not start with '_' ('{node.id}')")
            return node.id
        if isinstance(node, ast.Attribute):
            if node.attr.startswith("_"):
                self.fail(f"names may not start with '_' ('{node.attr}')")
            return f"{self.name_of(node.value)}.{node.attr}"
        if isinstance(node, ast.Subscript):
            index = node.slice
            if not (isinstance(index, ast.Constant) and type(index.value) is int and index.value >= 0):
                self.fail("an array index must be a whole number like piston[3]")
            return f"{self.name_of(node.value)}[{index.value}]"
        self.fail(f"'{ast.unparse(node)}' is not a name",
                  fix="names are plain (V), port variables (port.p), array members "
                      "(piston[3].p) or fluid functions (fluid.rho(p))")

    def visit(self, node) -> sympy.Expr:
        if isinstance(node, ast.Constant):
            value = node.value
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                self.fail(f"only numbers are allowed as literals, not {value!r}")
            if isinstance(value, int) and abs(value) > MAX_INTEGER:
                self.fail(f"the integer literal {str(value)[:20]}... is too large",
                          fix="write it as a float, e.g. 1e20")
            if isinstance(value, float) and not math.isfinite(value):
                self.fail("non-finite numbers are not allowed")
            return _number(value)
        if isinstance(node, ast.Name):
            if node.id in CONSTANTS:
                return CONSTANTS[node.id]
            return symbol(self.name_of(node))
        if isinstance(node, (ast.Attribute, ast.Subscript)):
            return symbol(self.name_of(node))
        if isinstance(node, ast.UnaryOp):
            operand = self.visit(node.operand)
            if isinstance(node.op, ast.USub):
                return -operand
            if isinstance(node.op, ast.UAdd):
                return operand
            if isinstance(node.op, ast.Not):
                return sympy.Not(operand)
            self.fail("the operator '~' is not allowed")
        if isinstance(node, ast.BinOp):
            return self.binary(node)
        if isinstance(node, ast.BoolOp):
            values = [self.visit(value) for value in node.values]
            return sympy.And(*values) if isinstance(node.op, ast.And) else sympy.Or(*values)
        if isinstance(node, ast.Compare):
            return self.compare(node)
        if isinstance(node, ast.IfExp):
            condition = self.visit(node.test)
            return sympy.Piecewise((self.visit(node.body), condition),
                                   (self.visit(node.orelse), True))
        if isinstance(node, ast.Call):
            return self.call(node)
        kind = type(node).__name__
        self.fail(f"'{kind}' syntax is not allowed",
                  fix="use numbers, names, + - * / **, comparisons, 'a if c else b' "
                      "and the functions " + ", ".join(sorted(FUNCTIONS)))

    def binary(self, node) -> sympy.Expr:
        if isinstance(node.op, ast.BitXor):
            self.fail("'^' is not a power here", fix="write powers with '**', e.g. d**2")
        left, right = self.visit(node.left), self.visit(node.right)
        op = node.op
        if isinstance(op, ast.Add):
            return self.bounded(left + right)
        if isinstance(op, ast.Sub):
            return self.bounded(left - right)
        if isinstance(op, ast.Mult):
            return self.bounded(left * right)
        if isinstance(op, ast.Div):
            if right.is_zero:
                self.fail("division by the literal zero")
            return self.bounded(left / right)
        if isinstance(op, ast.Pow):
            exponent = _numeric_value(right)
            if exponent is not None and abs(exponent) > MAX_EXPONENT:
                self.fail(f"the exponent {exponent:g} is too large (limit {MAX_EXPONENT})")
            base = _numeric_value(left)
            if base is not None and exponent is not None:
                try:
                    result = float(base) ** float(exponent)
                except (OverflowError, ZeroDivisionError, ValueError):
                    self.fail(f"{base:g}**{exponent:g} cannot be computed")
                if isinstance(result, complex) or not math.isfinite(result) or abs(result) > 1e300:
                    self.fail(f"{base:g}**{exponent:g} is out of range")
            return left ** right
        self.fail(f"the operator '{type(op).__name__}' is not allowed",
                  fix="use + - * / ** only")

    def bounded(self, result) -> sympy.Expr:
        """A number that came out of literal arithmetic must be a finite float
        (fix: 1e300 * 1e300 and exp(1000.0) went on as 1e600 and worse)."""
        if result.is_Number:
            value = float(result)
            if not math.isfinite(value) or abs(value) > MAX_MAGNITUDE:
                self.fail(f"the number {sympy.Float(result, 3)} is out of range "
                          f"(limit {MAX_MAGNITUDE:g})", fix="write a smaller number")
        return result

    def compare(self, node) -> sympy.Expr:
        operators = {ast.Lt: sympy.Lt, ast.LtE: sympy.Le, ast.Gt: sympy.Gt, ast.GtE: sympy.Ge}
        terms = [self.visit(node.left)] + [self.visit(c) for c in node.comparators]
        relations = []
        for op, left, right in zip(node.ops, terms, terms[1:]):
            if type(op) not in operators:
                self.fail("only <, <=, >, >= compare values here ('==' separates the two "
                          "sides of an equation)")
            relations.append(operators[type(op)](left, right))
        return relations[0] if len(relations) == 1 else sympy.And(*relations)

    def call(self, node) -> sympy.Expr:
        if node.keywords:
            self.fail("keyword arguments are not allowed")
        if any(isinstance(arg, ast.Starred) for arg in node.args):
            self.fail("'*' arguments are not allowed")
        if isinstance(node.func, ast.Attribute):
            name = self.name_of(node.func)
            if not name.startswith("fluid.") or name.count(".") != 1:
                self.fail(f"'{name}(...)' is not a function hydronet knows",
                          fix="call a fluid property as fluid.name(p), or a built-in function")
            arguments = [self.visit(arg) for arg in node.args]
            return sympy.Function(name, real=True)(*arguments)
        if not isinstance(node.func, ast.Name):
            self.fail("only named functions can be called")
        name = node.func.id
        if name in TABLE_FUNCTIONS:
            return self.table_call(name, node)
        if name not in FUNCTIONS:
            self.fail(f"unknown function '{name}'."
                      + did_you_mean(name, list(FUNCTIONS) + list(TABLE_FUNCTIONS)),
                      fix="use one of " + ", ".join(sorted(list(FUNCTIONS)
                                                          + list(TABLE_FUNCTIONS))))
        arity, function = FUNCTIONS[name]
        arguments = [self.visit(arg) for arg in node.args]
        if arity is None and len(arguments) < 2:
            self.fail(f"{name}() needs at least two arguments")
        if arity is not None and len(arguments) != arity:
            self.fail(f"{name}() takes {arity} argument{'s' if arity > 1 else ''}, "
                      f"got {len(arguments)}")
        if name in FLOAT_FUNCTIONS and all(a.is_Number for a in arguments):
            # A function of numbers is computed here in float arithmetic (fix: sympy
            # evaluated it to arbitrary precision, and sin(exp(exp(100.0))) never
            # returned: a resource bomb).
            try:
                value = FLOAT_FUNCTIONS[name](*[float(a) for a in arguments])
            except (ArithmeticError, ValueError):
                self.fail(f"{name}() of {', '.join(f'{float(a):g}' for a in arguments)} "
                          "cannot be computed", fix="the result must be a finite real number")
            return self.bounded(_number(float(value)))
        return function(*arguments)


    def table_call(self, name: str, node) -> sympy.Expr:
        """interp(table, x) / interp_periodic(table, x, period): the first argument is
        the plain name of a table; it stays a symbol until the flattening binds it."""
        arity, function = TABLE_FUNCTIONS[name]
        usage = ("interp(table, x)" if arity == 2 else "interp_periodic(table, x, period)")
        if len(node.args) != arity:
            self.fail(f"{name}() takes {arity} arguments, got {len(node.args)}",
                      fix=f"write {usage}, with the name of a table declared under 'tables:'")
        table = node.args[0]
        if not isinstance(table, ast.Name) or table.id in CONSTANTS:
            self.fail(f"the first argument of {name}() must be the name of a table, not "
                      f"'{ast.unparse(table)}'",
                      fix=f"write {usage}, with the name of a table declared under 'tables:'")
        arguments = [self.visit(arg) for arg in node.args[1:]]
        return function(symbol(self.name_of(table)), *arguments)


def _parse(text: str, location: Location | None, what: str) -> ast.AST:
    if not isinstance(text, str):
        raise ExpressionError(f"{what} must be text, got {type(text).__name__}", location=location,
                              fix="quote the expression")
    if len(text) > MAX_TEXT:
        raise ExpressionError(f"{what} is longer than {MAX_TEXT} characters", location=location,
                              fix="split it with intermediate variables")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as error:
        raise ExpressionError(f"{what} '{text[:120]}' is not valid: {error.msg}",
                              location=location,
                              fix="check the brackets and operators") from None
    except (RecursionError, MemoryError, ValueError):
        raise ExpressionError(f"{what} is nested too deeply", location=location,
                              fix="split it with intermediate variables") from None
    if sum(1 for _ in ast.walk(tree)) > MAX_NODES:
        raise ExpressionError(f"{what} has more than {MAX_NODES} terms", location=location,
                              fix="split it with intermediate variables")
    return tree.body


def parse_expression(text, location: Location | None = None,
                     what: str = "expression") -> sympy.Expr:
    """A sympy expression from whitelisted Python syntax."""
    if isinstance(text, (int, float)) and not isinstance(text, bool):
        return _number(text)
    body = _parse(text, location, what)
    walker = _Walker(text, location, what)
    try:
        return walker.visit(body)
    except RecursionError:
        raise ExpressionError(f"{what} is nested too deeply", location=location,
                              fix="split it with intermediate variables") from None


def evaluate(expr, values: dict | None = None) -> float:
    """The value of a parameter expression at numbers for its symbols ({Symbol:
    number}), computed in float arithmetic on `math` as the generated code does,
    never by sympy's arbitrary-precision evaluation (which an expression such as
    sin(exp(pi**100)) keeps busy for ever). ValueError unless finite and real."""
    if isinstance(expr, (int, float)):
        number = float(expr)
    elif expr.is_Number:
        number = float(expr)
    else:
        symbols = sorted(expr.free_symbols, key=str)
        arguments = [float(values[s]) for s in symbols]
        try:
            number = sympy.lambdify(symbols, expr, modules=[
                {"Maximum": max, "Minimum": min}, "math"])(*arguments)
            number = float(number)
        except (ArithmeticError, ValueError, TypeError) as error:
            raise ValueError(f"{expr} cannot be computed ({error})") from None
    if not math.isfinite(number):
        raise ValueError(f"{expr} is not finite")
    return number


def parse_equation(text, location: Location | None = None) -> sympy.Expr:
    """The residual lhs - rhs of an equation written 'lhs == rhs'."""
    body = _parse(text, location, "equation")
    walker = _Walker(text, location, "equation")
    if not (isinstance(body, ast.Compare) and len(body.ops) == 1
            and isinstance(body.ops[0], ast.Eq)):
        raise ExpressionError(f"the equation '{str(text)[:120]}' needs exactly one '=='",
                              location=location, fix="write it as 'left == right'")
    try:
        return walker.visit(body.left) - walker.visit(body.comparators[0])
    except RecursionError:
        raise ExpressionError("equation is nested too deeply", location=location,
                              fix="split it with intermediate variables") from None
