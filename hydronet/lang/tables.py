"""Tables: 1-D breakpoint tables and the expression functions that read them.

A component declares a table under ``tables:`` (x and y column units, the
points, a doc); an instance may replace the points in its modifications. In
equations, ``interp(name, x)`` interpolates linearly between the points and
holds the end values outside them (clamped), and ``interp_periodic(name, x,
period)`` first wraps x into [x_0, x_0 + period) (port plates, cams).

Tables are structural constants. After flattening the table's name in an
``interp`` call is replaced by a `TableData` atom that carries the SI points,
so every later stage sees an ordinary sympy function of x: the reduction can
order it, forward-mode differentiation gets d/dx from `interp.fdiff` (the
companion `interp_slope`, the slope of the segment that holds x, zero
outside the points), and the printer writes ``np.interp`` on module-level
arrays of the generated source.
"""
from __future__ import annotations

import hashlib
import math

import sympy
from sympy.core.expr import AtomicExpr
from sympy.core.function import ArgumentIndexError

from ..errors import Location, SchemaError
from ..units import check_si, to_si

MAX_POINTS = 100_000


class TableData(AtomicExpr):
    """A table's SI points as a sympy atom (no free symbols, derivative 0)."""

    is_number = False
    is_comparable = False
    __slots__ = ("name", "xs", "ys", "units", "location")

    def __new__(cls, name: str, xs, ys, units=("", ""), location: Location | None = None):
        obj = AtomicExpr.__new__(cls)
        obj.name = str(name)
        obj.xs = tuple(float(x) for x in xs)
        obj.ys = tuple(float(y) for y in ys)
        obj.units = tuple(units)
        obj.location = location
        return obj

    def __getnewargs__(self):
        return (self.name, self.xs, self.ys, self.units, self.location)

    def _hashable_content(self):
        return (self.name, self.xs, self.ys)

    def digest(self) -> str:
        """A short hash of the points: part of the printed form, so the text of a
        flat system (the model-cache key) changes when only the points change."""
        text = repr((self.xs, self.ys)).encode()
        return hashlib.sha256(text).hexdigest()[:12]

    def _sympystr(self, printer):
        return f"{self.name}[{len(self.xs)} points {self.digest()}]"

    def slopes(self) -> tuple:
        """Per-segment slopes padded with 0 at both ends: entry k is the slope for
        x in [xs[k-1], xs[k]) (np.searchsorted(xs, x, side='right') == k)."""
        inner = tuple((y1 - y0) / (x1 - x0) for x0, x1, y0, y1
                      in zip(self.xs, self.xs[1:], self.ys, self.ys[1:]))
        return (0.0,) + inner + (0.0,)

    def value(self, x: float) -> float:
        """Linear interpolation, clamped at the ends (the same as np.interp)."""
        xs, ys = self.xs, self.ys
        if x <= xs[0]:
            return ys[0]
        if x >= xs[-1]:
            return ys[-1]
        k = _segment(xs, x)
        return ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k])

    def slope(self, x: float) -> float:
        if x < self.xs[0] or x >= self.xs[-1]:
            return 0.0
        return self.slopes()[_segment(self.xs, x) + 1]


def _segment(xs, x) -> int:
    """k with xs[k] <= x < xs[k+1] (for xs[0] <= x < xs[-1])."""
    low, high = 0, len(xs) - 1
    while high - low > 1:
        middle = (low + high) // 2
        if xs[middle] <= x:
            low = middle
        else:
            high = middle
    return low


def _is_table(argument) -> bool:
    return isinstance(argument, TableData)


class interp(sympy.Function):  # noqa: N801 - printed and parsed under this name
    """interp(table, x): linear in x between the points, the end values outside."""

    nargs = 2
    is_real = True

    @classmethod
    def eval(cls, table, x):
        if _is_table(table) and x.is_Number:
            return sympy.Float(table.value(float(x)))
        return None

    def fdiff(self, argindex=2):
        if argindex == 2:
            return interp_slope(*self.args)
        raise ArgumentIndexError(self, argindex)


class interp_slope(sympy.Function):  # noqa: N801
    """d interp(table, x)/dx: the slope of the segment holding x, 0 outside the
    points. Piecewise constant, so its own derivative is 0 (almost everywhere)."""

    nargs = 2
    is_real = True

    @classmethod
    def eval(cls, table, x):
        if _is_table(table) and x.is_Number:
            return sympy.Float(table.slope(float(x)))
        return None

    def fdiff(self, argindex=2):
        if argindex == 2:
            return sympy.Integer(0)
        raise ArgumentIndexError(self, argindex)


class interp_periodic(sympy.Function):  # noqa: N801
    """interp_periodic(table, x, period): only as parsed; the flattening rewrites it
    as interp(table, x_0 + mod(x - x_0, period)) once the points are known."""

    nargs = 3
    is_real = True


TABLE_FUNCTIONS = {"interp": (2, interp), "interp_periodic": (3, interp_periodic)}


def table_calls(expr) -> list:
    """The interp/interp_periodic calls in an expression, in a fixed order."""
    return sorted(expr.atoms(interp, interp_periodic), key=sympy.default_sort_key)


def build_table(name: str, points, units, location: Location | None, what: str,
                row_lines=None) -> TableData:
    """Validated SI points of a table written as [[x, y], ...] in the given units.

    Cells are numbers (SI, in the column's unit) or quantity text ("12 deg").
    Breakpoints must be finite and strictly increasing, at least two rows.
    """
    def where(row: int) -> Location | None:
        if row_lines is not None and location is not None:
            line = row_lines(row)
            if line:
                return Location(location.file, line)
        return location

    if not isinstance(units, (list, tuple)) or len(units) != 2 \
            or not all(isinstance(u, (str, int)) for u in units):
        raise SchemaError(f"table '{name}' of {what} needs 'unit: [x unit, y unit]', "
                          f"got {units!r}", location=location,
                          fix="write e.g. 'unit: [rad, m^2]' (one unit per column)")
    units = tuple(str(u) for u in units)
    for column, unit in enumerate(units):
        check_si(unit, location, f"{name} column {column + 1}")
    if not isinstance(points, (list, tuple)) or len(points) < 2:
        raise SchemaError(f"table '{name}' of {what} needs at least two rows [x, y], got "
                          f"{points!r:.80}", location=location,
                          fix="write the points as [[x0, y0], [x1, y1], ...]")
    if len(points) > MAX_POINTS:
        raise SchemaError(f"table '{name}' of {what} has more than {MAX_POINTS} rows",
                          location=location, fix="resample the table")
    xs, ys = [], []
    for row, entry in enumerate(points):
        if not isinstance(entry, (list, tuple)) or len(entry) != 2:
            raise SchemaError(f"row {row + 1} of table '{name}' of {what} is {entry!r:.60}, "
                              f"not a pair [x, y]", location=where(row),
                              fix=f"every row holds two cells: x [{units[0] or '1'}] and "
                                  f"y [{units[1] or '1'}]")
        for column, (cell, unit) in enumerate(zip(entry, units)):
            if isinstance(cell, bool) or not isinstance(cell, (int, float, str)):
                raise SchemaError(f"row {row + 1}, column {column + 1} of table '{name}' of "
                                  f"{what} is {cell!r:.40}, not a number or a quantity",
                                  location=where(row), fix="write a number or e.g. '12 deg'")
            value = to_si(cell, unit, location=where(row),
                          name=f"table '{name}' row {row + 1} column {column + 1}")
            if not math.isfinite(value):
                raise SchemaError(f"row {row + 1}, column {column + 1} of table '{name}' of "
                                  f"{what} is not finite", location=where(row),
                                  fix="give finite numbers")
            (xs if column == 0 else ys).append(value)
        if row and not xs[-1] > xs[-2]:
            raise SchemaError(f"the breakpoints of table '{name}' of {what} must increase "
                              f"strictly: row {row + 1} has x = {xs[-1]:g} after {xs[-2]:g} "
                              f"[{units[0] or '1'}]", location=where(row),
                              fix="sort the rows by x and remove repeated x values")
    return TableData(name, xs, ys, units, location)
