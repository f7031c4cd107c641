"""The safe expression parser: what it builds, and what it refuses.

Nothing in a file is ever run by Python: the parser walks `ast` into sympy
through a whitelist. The refusals below are the ways a stranger's circuit
file could try to run code (names with dunders, attribute chains, calls,
lambdas, comprehensions) or exhaust the machine (power towers, huge literals,
deep nesting, giant expressions).
"""
import math
import signal
import sys

import pytest
import sympy

from hydronet.errors import ExpressionError, Location
from hydronet.lang.expressions import (Der, Maximum, Minimum, evaluate, parse_equation,
                                      parse_expression)

x, y, p = (sympy.Symbol(n, real=True) for n in ("x", "y", "p"))


@pytest.fixture
def no_hang():
    """Turns a hang into a failure (not a timing assertion: the limit is generous)."""
    if not hasattr(signal, "SIGALRM"):
        yield
        return

    def expired(signum, frame):
        raise AssertionError("the parser did not return within 20 s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(20)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


# ------------------------------------------------------------------ what it builds
def test_arithmetic_precedence_and_names():
    assert parse_expression("x + 2 * y ** 2 - x / 4") == x + 2 * y**2 - x / 4
    assert parse_expression("-x ** 2") == -(x**2)
    assert parse_expression("pi * x") == sympy.pi * x
    port_p = parse_expression("port.p")
    assert isinstance(port_p, sympy.Symbol) and port_p.name == "port.p" and port_p.is_real
    assert parse_expression("piston[3].p").name == "piston[3].p"


def test_conditionals_comparisons_and_logic():
    expr = parse_expression("x if y > 0 else -x")
    assert isinstance(expr, sympy.Piecewise)
    assert expr.subs(y, 1) == x and expr.subs(y, -1) == -x
    both = parse_expression("x if 0 < y <= 1 and not x > 2 else 0")
    assert both.subs({y: 0.5, x: 1}) == 1 and both.subs({y: 0.5, x: 3}) == 0


def test_functions_der_and_fluid_calls():
    assert parse_expression("sqrt(x)") == sympy.sqrt(x)
    assert parse_expression("clip(x, 0, 1)") == Minimum(Maximum(x, 0), 1)
    assert parse_expression("max(x, 1, 2)") == Maximum(Maximum(x, 1), 2)
    assert float(parse_expression("min(2, 3)")) == 2.0  # numbers fold
    # d/dx max(x, y) = H(x - y), d/dy = H(y - x)
    assert sympy.diff(Maximum(x, y), x) == sympy.Heaviside(x - y)
    assert sympy.diff(Minimum(x, y), y) == sympy.Heaviside(x - y)
    assert parse_expression("max(x, y, 1)") == Maximum(Maximum(x, y), 1)
    assert parse_expression("der(x)") == Der(x)
    call = parse_expression("fluid.rho(p)")
    assert type(call).__name__ == "fluid.rho" and call.args == (p,)


def test_equation_is_the_residual_and_needs_one_double_equals():
    assert parse_equation("der(x) == -x / 2") == Der(x) + x / 2
    for text in ("x = 1", "x == y == 1", "x", "x != 1"):
        with pytest.raises(ExpressionError):
            parse_equation(text, Location("Part.yaml", 7))


# ------------------------------------------------------------------- injections
INJECTIONS = [
    "__import__('os').system('echo pwned')",
    "__import__",
    "().__class__.__bases__[0].__subclasses__()",
    "x.__class__",
    "port._private",
    "open('/etc/passwd')",
    "eval('1 + 1')",
    "exec('import os')",
    "getattr(x, 'real')",
    "os.system('ls')",
    "fluid.rho.__globals__",
    "fluid.rho(p).real",
    "(lambda: 1)()",
    "lambda: 1",
    "[x for x in range(10)]",
    "{x: 1}",
    "{x}",
    "(x, y)",
    "[1, 2]",
    "'text'",
    "b'bytes'",
    "f'{x}'",
    "x[1:2]",
    "x[-1]",
    "x[y]",
    "(y := 3)",
    "sqrt(x=1)",
    "sqrt(*x)",
    "x @ y",
    "x << 2",
    "x ^ 2",
    "~x",
    "x % 2",
    "x // 2",
    "x is y",
    "x in y",
    "True",
    "None",
    "...",
    "print(x)",
    "sympify('x')",
]


@pytest.mark.parametrize("text", INJECTIONS)
def test_injection_attempts_are_refused(text, no_hang):
    with pytest.raises(ExpressionError) as caught:
        parse_expression(text, Location("evil.yaml", 12), "value of 'V'")
    assert caught.value.location == Location("evil.yaml", 12)
    assert "evil.yaml:12" in str(caught.value)


def test_refusal_says_what_is_allowed():
    with pytest.raises(ExpressionError) as caught:
        parse_expression("print(x)")
    assert "unknown function 'print'" in str(caught.value)
    assert "sqrt" in caught.value.fix
    with pytest.raises(ExpressionError) as caught:
        parse_expression("x ^ 2")
    assert "**" in caught.value.fix


# -------------------------------------------------------------- resource bombs
BOMBS = [
    "9**9**9**9",
    "9.0**9.0**9.0",
    "x**9**9**9",
    "10**1001",
    "2**999",                 # 5e300: above the 1e300 limit on literal powers
    "(2**500)**2",
    "x**(10**6)",
    "1" * 5000,               # a 5000-digit integer literal
    "123456789012345678901",  # above the 1e15 literal limit
    "1e400",                  # overflows to inf
    "(" * 1000 + "x" + ")" * 1000,
    "-" * 19000 + "x",
    "sqrt(" * 300 + "x" + ")" * 300,
    " + ".join(["x"] * 3000),
    "x" * 30_000,
    "0**-1",
    "x / 0",
    "1e300 * 1e300",
    "sin(exp(exp(100.0)))",   # sympy's arbitrary precision used to run for ever on this
    "exp(1000)",
    "sqrt(-1)",
    "log(0)",
    "x * exp(exp(10))",
]


@pytest.mark.parametrize("text", BOMBS, ids=lambda t: t[:30])
def test_resource_bombs_are_refused(text, no_hang):
    with pytest.raises(ExpressionError):
        parse_expression(text, Location("bomb.yaml", 3))


def test_functions_of_numbers_are_folded_in_float_arithmetic():
    assert parse_expression("exp(2)") == sympy.Float(math.exp(2))
    assert parse_expression("x * sqrt(4)") == 2.0 * x
    assert float(parse_expression("max(1, 3, 2)")) == 3.0
    assert parse_expression("sin(pi / 2)") == 1            # pi stays symbolic: exact


def test_evaluate_uses_float_arithmetic_and_refuses_non_finite(no_hang):
    assert evaluate(parse_expression("2 * x + max(x, 3)"), {x: 1.5}) == 6.0
    assert evaluate(parse_expression("x if x > 0 else -x"), {x: -2.0}) == 2.0
    with pytest.raises(ValueError):
        evaluate(parse_expression("sin(exp(pi**100))"))   # would hang in sympy's evalf
    with pytest.raises(ValueError):
        evaluate(parse_expression("sqrt(x)"), {x: -1.0})


def test_bounded_literals_still_work():
    assert parse_expression("2**10") == 1024
    assert parse_expression("x**1000") == x**1000
    assert float(parse_expression("1e300")) == 1e300
    assert parse_expression("999999999999999") == 999999999999999


def test_recursion_limit_is_restored_after_deep_input(no_hang):
    limit = sys.getrecursionlimit()
    with pytest.raises(ExpressionError):
        parse_expression("-" * 19000 + "x")
    assert sys.getrecursionlimit() == limit
    assert parse_expression("-x") == -x
