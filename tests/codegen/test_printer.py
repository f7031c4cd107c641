"""The scalar printer: printed Python must evaluate to what sympy means.

Each expression is printed, evaluated as Python on `math` at several points
and compared with sympy's own high-precision evaluation (relative 1e-12:
float rounding of a few operations). The list targets the forms the printer
rewrites (small integer powers as products, 1/x, sign, Heaviside, Min/Max,
Piecewise, floor), especially inside denominators and other powers, where
operator precedence matters.
"""
import math

import pytest
import sympy

from hydronet.codegen.printer import ScalarPrinter

a, b, c = (sympy.Symbol(n, real=True) for n in "abc")
NAMES = {a: "a", b: "b", c: "c"}
POINTS = [{a: 1.7, b: 0.3, c: 2.9}, {a: -0.8, b: 2.2, c: 0.45}, {a: 3.1, b: -1.3, c: 1.1}]

EXPRESSIONS = [
    a / b**2,
    a / (b**2 * c**3),
    a / b**3 * c**2,
    (a + b)**3 / (a - b)**2,
    1 / b**4 + c,
    -a**2,
    (-a)**3,
    c / (a**2 + b**2)**2,
    b**5 / c**7,
    a * b**-3,
    sympy.Pow(c, -1, evaluate=False)**sympy.Rational(1, 3),
    sympy.sqrt(c) / c**2,
    1 / sympy.sqrt(c),
    c**sympy.Rational(3, 2) / b**2,
    sympy.exp(-a**2 / c**2),
    sympy.sin(1 / b) / b**2,
    sympy.sign(a) * sympy.sqrt(abs(a)) / b**2,
    sympy.Heaviside(a) / c**2,
    sympy.Max(a, b, c) / sympy.Min(a, b)**2,
    sympy.Piecewise((a**2, b > 0), (c**2, True)) / c**2,
    sympy.floor(c) / b**2,
    sympy.atan2(a, b) / c**3,
    sympy.Mod(c, 1) * a**2,
    2**a / c**2,
    sympy.Float(1e-11) * a / (sympy.Float(2.5) * b**2),
    sympy.Rational(-1, 3) * a**2 / b**4,
]


def evaluate(expression, point):
    text = ScalarPrinter(NAMES).doprint(expression)
    # our own printed text, on our own numbers: this is the generated code's form
    return eval(text, {"math": math}, {str(s): v for s, v in point.items()}), text


@pytest.mark.parametrize("expression", EXPRESSIONS, ids=str)
def test_printed_code_evaluates_like_sympy(expression):
    for point in POINTS:
        exact = {s: sympy.Float(v, 30) for s, v in point.items()}
        expected = complex(expression.xreplace(exact).evalf(30))
        if abs(expected.imag) > 1e-12 * max(1.0, abs(expected)):
            continue  # outside the real domain at this point (e.g. sqrt(a) for a < 0)
        value, text = evaluate(expression, point)
        assert value == pytest.approx(expected.real, rel=1e-12, abs=1e-300), text


def test_floats_print_exactly():
    value = sympy.Float(0.1) + sympy.Float(1e-11)
    assert eval(ScalarPrinter({}).doprint(value)) == float(value)
    assert ScalarPrinter({}).doprint(sympy.Integer(3)) == "3.0"
