"""Printing sympy expressions as plain scalar Python on `math`.

The printed code uses only floats, the math module, conditional expressions
and min/max, so the same text runs under CPython and compiles with numba.
Floats print with repr(), so the source is exact and reproducible.
"""
from __future__ import annotations

import re

import sympy
from sympy.printing.pycode import PythonCodePrinter

from ..lang.tables import TableData


class ScalarPrinter(PythonCodePrinter):
    """PythonCodePrinter with hydronet's names and a few numba-safe forms."""

    def __init__(self, names: dict, tables: dict | None = None):
        # order="none": print terms in sympy's canonical argument order instead of
        # sorting them again (a third of codegen time on the pump, profiled).
        super().__init__({"fully_qualified_modules": True, "standard": "python3",
                          "order": "none"})
        self.names = names
        # TableData -> identifier of its module-level arrays (identifier_X, _Y, _SLOPE),
        # filled on first use; the generator writes the arrays into the module header
        self.tables = tables if tables is not None else {}

    def table_name(self, table) -> str:
        if not isinstance(table, TableData):
            raise TypeError(f"interp() of {table}, which is not a bound table")
        if table not in self.tables:
            base = "TABLE_" + re.sub(r"\W", "_", table.name)
            taken = set(self.tables.values())
            name, k = base, 2
            while name in taken:
                name, k = f"{base}_{k}", k + 1
            self.tables[table] = name
        return self.tables[table]

    def _print_interp(self, expr):
        """Linear, clamped at the ends: np.interp (numba compiles it)."""
        table, x = expr.args
        name = self.table_name(table)
        return f"np.interp({self._print(x)}, {name}_X, {name}_Y)"

    def _print_interp_slope(self, expr):
        """Slope of the segment holding x, 0 outside: _SLOPE[k] is the slope for
        x in [X[k-1], X[k]), padded with 0 at both ends, so x is printed once."""
        table, x = expr.args
        name = self.table_name(table)
        return f"{name}_SLOPE[np.searchsorted({name}_X, {self._print(x)}, side='right')]"

    def _print_Symbol(self, expr):
        try:
            return self.names[expr]
        except KeyError:
            raise KeyError(f"codegen has no name for symbol {expr}") from None

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        return f"{int(expr)}.0" if abs(int(expr)) < 2**53 else repr(float(expr))

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Half(self, expr):
        return "0.5"

    def _print_Pow(self, expr, rational=False):
        base, exponent = expr.args
        if exponent == sympy.Rational(1, 2):
            return f"math.sqrt({self._print(base)})"
        # The two forms below are products and quotients, so they are bracketed:
        # sympy's Mul printer treats a Pow as binding tighter than '/', and printed
        # x/(a*a) as 'x/a*a' = x (fix: this made wrong Jacobians, e.g. of a
        # variable volume, where V**2 sits in a denominator).
        if exponent == -1:
            return f"(1.0/{self.parenthesize(base, sympy.printing.precedence.PRECEDENCE['Pow'])})"
        if exponent.is_Integer and 1 < int(exponent) <= 4:
            base_text = self.parenthesize(base, sympy.printing.precedence.PRECEDENCE["Pow"])
            return "(" + "*".join([base_text] * int(exponent)) + ")"
        if exponent.is_Integer:
            base_text = self.parenthesize(base, sympy.printing.precedence.PRECEDENCE["Pow"])
            return f"{base_text}**{int(exponent)}"
        quarter = self._quarter_power(base, exponent)
        if quarter is not None:
            return quarter
        return super()._print_Pow(expr, rational=rational)

    def _quarter_power(self, base, exponent):
        """b**(k/4) as square roots and products: about 5x cheaper than pow() in the
        generated RHS (measured on pump-fe-9), and a negative base raises a math
        domain error instead of silently becoming a complex number."""
        if not exponent.is_Number:
            return None
        quarters = float(exponent) * 4
        if quarters != round(quarters) or abs(quarters) > 12:
            return None
        quarters = int(round(quarters))
        whole, remainder = divmod(abs(quarters), 4)
        if remainder == 0 or (not (base.is_Symbol or base.is_Number) and whole + remainder > 2):
            return None
        b = self._print(base)
        factors = [b] * whole + {1: [f"math.sqrt(math.sqrt({b}))"], 2: [f"math.sqrt({b})"],
                                 3: [f"math.sqrt({b})", f"math.sqrt(math.sqrt({b}))"]}[remainder]
        product = "*".join(factors)
        return f"(1.0/({product}))" if quarters < 0 else f"({product})"

    def _print_Mod(self, expr):
        """Floor modulo (Python's % semantics) written with math.floor, which numba
        compiles inline (its % on floats calls a slower fmod helper)."""
        a, b = expr.args
        if not (a.is_Symbol or a.is_Number) or not (b.is_Symbol or b.is_number):
            return super()._print_Mod(expr)  # would repeat a long expression
        a_text = self.parenthesize(a, sympy.printing.precedence.PRECEDENCE["Mul"])
        b_text = self.parenthesize(b, sympy.printing.precedence.PRECEDENCE["Mul"])
        return f"({a_text} - {b_text}*math.floor({a_text}/{b_text}))"

    def _print_sign(self, expr):
        x = self._print(expr.args[0])
        return f"(1.0 if {x} > 0.0 else (-1.0 if {x} < 0.0 else 0.0))"

    def _print_Heaviside(self, expr):
        x = self._print(expr.args[0])
        return f"(1.0 if {x} > 0.0 else 0.0)"

    def _print_Abs(self, expr):
        return f"abs({self._print(expr.args[0])})"

    def _print_Minimum(self, expr):
        return f"min({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_Maximum(self, expr):
        return f"max({self._print(expr.args[0])}, {self._print(expr.args[1])})"

    def _print_Min(self, expr):
        return self._nested("min", expr.args)

    def _print_Max(self, expr):
        return self._nested("max", expr.args)

    def _nested(self, name, args):
        args = sorted(args, key=sympy.default_sort_key)
        text = self._print(args[0])
        for arg in args[1:]:
            text = f"{name}({text}, {self._print(arg)})"
        return text

    def _print_floor(self, expr):
        return f"float(math.floor({self._print(expr.args[0])}))"

    def _print_BooleanTrue(self, expr):
        return "True"

    def _print_BooleanFalse(self, expr):
        return "False"

    def _print_Piecewise(self, expr):
        pieces = list(expr.args)
        text = None
        for value, condition in reversed(pieces):
            if text is None:
                text = f"({self._print(value)})"
                if condition != sympy.true:
                    text = f"({self._print(value)} if {self._print(condition)} else math.nan)"
                continue
            text = f"({self._print(value)} if {self._print(condition)} else {text})"
        return text
