"""Quantities at the edges: pint parses what users write, hydronet keeps SI.

Every quantity in a file ("150 bar", "84.7 cm^3", "1500 rpm") goes through
`to_si`, which checks its dimension against the declared unit and returns the
SI magnitude. Declared units must be coherent SI (``Pa``, ``m^3/s``,
``kg/m^3``), so that inside hydronet a number never needs a unit attached.
"""
from __future__ import annotations

import functools
import re

import pint

from .errors import Location, UnitError

registry = pint.UnitRegistry(autoconvert_offset_to_baseunit=False)
registry.formatter.default_format = "~"

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_QUANTITY = re.compile(rf"^\s*(?P<number>{_NUMBER})?\s*(?P<unit>[^\s].*?)?\s*$")
_UNIT_CHARACTERS = re.compile(r"^[A-Za-z_µμΩ°%0-9*/^(). -]*$")
_LONG_EXPONENT = re.compile(r"(\^|\*\*)\s*[-+]?\d{3,}")
MAX_TEXT = 200


def _check_unit_text(text: str, location: Location | None, name: str) -> None:
    if len(text) > MAX_TEXT or not _UNIT_CHARACTERS.match(text) or _LONG_EXPONENT.search(text):
        raise UnitError(f"'{text[:60]}' is not a unit hydronet can read for '{name}'",
                        location=location,
                        fix="write a unit such as 'Pa', 'bar', 'm^3/s', 'L/min', 'rpm' or 'deg'")


@functools.lru_cache(maxsize=2048)
def parse_unit(text: str, location: Location | None = None, name: str = "unit") -> pint.Unit:
    """A pint unit from its text; '' or '1' is dimensionless."""
    text = (text or "").strip()
    if text in ("", "1", "-"):
        return registry.dimensionless
    _check_unit_text(text, location, name)
    try:
        return registry.parse_units(text)
    except Exception as error:  # pint raises several types for bad text
        raise UnitError(f"unknown unit '{text}' for '{name}' ({error})", location=location,
                        fix="use a pint unit name such as Pa, bar, m^3, L/min, rpm, deg") from None


def check_si(unit_text: str, location: Location | None, name: str) -> pint.Unit:
    """A declared unit, which must be coherent SI (its SI factor is exactly 1)."""
    unit = parse_unit(unit_text, location, name)
    if (1 * unit).to_base_units().magnitude != 1:
        base = (1 * unit).to_base_units().units
        raise UnitError(f"'{name}' declares unit '{unit_text}', which is not coherent SI",
                        location=location,
                        fix=f"declare '{base:~}' in the component file; users may still write "
                            f"'{unit_text}' when they give a value")
    return unit


def looks_like_quantity(text: str) -> bool:
    """True when text is a number with an optional unit ("150 bar", "2e-5")."""
    match = _QUANTITY.match(text)
    if not match or match.group("number") is None:
        return False
    unit = match.group("unit") or ""
    if not unit:
        return True
    if not _UNIT_CHARACTERS.match(unit):
        return False
    try:
        parse_unit(unit)
        return True
    except UnitError:
        return False


def to_si(value, unit_text: str, *, location: Location | None = None, name: str = "value") -> float:
    """SI magnitude of value (number or "number unit"), checked against unit_text.

    A bare number is taken as already SI in the declared unit.
    """
    declared = parse_unit(unit_text, location, name)
    if isinstance(value, bool):
        raise UnitError(f"'{name}' must be a number, got {value!r}", location=location)
    if isinstance(value, (int, float)):
        return float(value) * (1 * declared).to_base_units().magnitude
    if not isinstance(value, str):
        raise UnitError(f"'{name}' must be a number or a quantity like '150 bar', got {value!r}",
                        location=location)
    match = _QUANTITY.match(value)
    if not match or match.group("number") is None:
        raise UnitError(f"'{value}' is not a quantity for '{name}'", location=location,
                        fix="write a number followed by a unit, e.g. '150 bar'")
    number = float(match.group("number"))
    if not match.group("unit"):
        # Text without a unit is a bare number, SI in the declared unit like a YAML
        # number (fix: YAML 1.1 reads 2e-7 as the text '2e-7', which was then taken
        # as dimensionless and refused for every unit but '1').
        return number * (1 * declared).to_base_units().magnitude
    given = parse_unit(match.group("unit"), location, name)
    quantity = registry.Quantity(number, given)
    if quantity.dimensionality != (1 * declared).dimensionality:
        raise UnitError(
            f"'{name}' = '{value}' has dimension {quantity.dimensionality}, "
            f"but '{name}' is declared in '{unit_text or '1'}' ({(1 * declared).dimensionality})",
            location=location,
            fix=f"give '{name}' in a unit compatible with '{unit_text or '1'}'")
    return float(quantity.to_base_units().magnitude)


def format_unit(unit_text: str) -> str:
    return unit_text if unit_text not in ("", None) else "1"
