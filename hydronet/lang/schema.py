"""The grammar of hydronet files, as pydantic models.

One grammar serves component files (``component:``), fluid files
(``fluid:``) and circuit files (``circuit:``, a top-level composite with
``fluid`` and ``simulation``). Values stay as written here (numbers, quantity
text, expression text); `definitions` turns them into sympy and SI numbers.
"""
from __future__ import annotations

from typing import Any, Literal, Union

import pydantic
from pydantic import BaseModel, ConfigDict, Field

from ..errors import Location, SchemaError, did_you_mean
from .source import Mapping

SCHEMA_VERSION = 1

Value = Union[float, int, str]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    @pydantic.field_validator("unit", mode="before", check_fields=False)
    @classmethod
    def _unit_text(cls, value):
        """'unit: 1' (dimensionless) arrives from YAML as the number 1."""
        return str(value) if isinstance(value, (int, float)) and not isinstance(value, bool) \
            else value


class PortSpec(_Strict):
    domain: Literal["hydraulic", "translational", "rotational", "input", "output"]
    unit: str = ""
    doc: str = ""


class ParameterSpec(_Strict):
    unit: str = ""
    default: Value | None = None
    min: float | None = None
    max: float | None = None
    doc: str = ""
    structural: bool = False


class TableSpec(_Strict):
    """A 1-D table: unit [x unit, y unit] and points [[x, y], ...] (see lang.tables)."""

    unit: list[Union[str, int]]
    points: list[Any]
    doc: str = ""


class VariableSpec(_Strict):
    unit: str = ""
    start: Value | None = None
    nominal: float | None = Field(default=None, gt=0)
    doc: str = ""


class EquationSpec(_Strict):
    eq: str
    name: str | None = None
    doc: str = ""


class FunctionSpec(_Strict):
    args: list[str]
    expr: str
    unit: str = ""
    doc: str = ""


class SimulationSpec(_Strict):
    t_start: Value = 0.0
    t_end: Value
    method: Literal["BDF", "Radau", "LSODA"] = "BDF"
    rtol: float = Field(default=1e-6, gt=0, lt=1)
    atol: float = Field(default=1e-6, gt=0)
    max_step: Value | None = None
    output_interval: Value | None = None
    outputs: list[str] | None = None


class FileSpec(_Strict):
    """Everything a hydronet file may hold; which keys apply depends on its kind."""

    schema_version: Literal[1]
    component: str | None = None
    circuit: str | None = None
    fluid: Union[str, dict[str, Any], None] = None
    partial: bool = False
    doc: str = ""
    extends: list[str] = []
    ports: dict[str, Union[PortSpec, str]] = {}
    parameters: dict[str, ParameterSpec] = {}
    tables: dict[str, TableSpec] = {}
    variables: dict[str, VariableSpec] = {}
    equations: list[Union[EquationSpec, str]] = []
    components: dict[str, dict[str, Any]] = {}
    nodes: dict[str, list[str]] = {}
    functions: dict[str, FunctionSpec] = {}
    simulation: SimulationSpec | None = None


def _line_of(data: Mapping, loc: tuple) -> Location:
    """The most precise line for a pydantic error location inside raw YAML."""
    node, location = data, data.location()
    for key in loc:
        if isinstance(node, Mapping) and key in node:
            location = node.location(key)
            node = node[key]
        elif isinstance(node, list) and isinstance(key, int) and key < len(node):
            node = node[key]
            if isinstance(node, Mapping):
                location = node.location()
        else:
            break
    return location


def _normalise(data: Mapping) -> dict:
    raw = dict(data)
    if isinstance(raw.get("extends"), str):
        raw["extends"] = [raw["extends"]]
    return raw


def parse_file_spec(data: Mapping) -> FileSpec:
    """Validate raw YAML against the grammar; errors name file, line and key."""
    if "schema_version" not in data:
        raise SchemaError("the file has no 'schema_version'", location=data.location(),
                          fix=f"add 'schema_version: {SCHEMA_VERSION}' as the first line")
    if data["schema_version"] != SCHEMA_VERSION:
        raise SchemaError(f"schema_version {data['schema_version']!r} is not supported "
                          f"(this hydronet reads version {SCHEMA_VERSION})",
                          location=data.location("schema_version"),
                          fix=f"write 'schema_version: {SCHEMA_VERSION}'")
    known = FileSpec.model_fields
    for key in data:
        if key not in known:
            raise SchemaError(f"unknown key '{key}'." + did_you_mean(key, known),
                              location=data.location(key),
                              fix="allowed keys: " + ", ".join(sorted(known)))
    try:
        return FileSpec.model_validate(_normalise(data))
    except pydantic.ValidationError as error:
        first = error.errors()[0]
        loc = tuple(first["loc"])
        path = ".".join(str(part) for part in loc
                        if not str(part).startswith(("function-", "union", "str", "float",
                                                     "int", "PortSpec", "EquationSpec")))
        message = first["msg"]
        if first["type"] == "extra_forbidden":
            message = f"unknown key '{loc[-1]}'"
        raise SchemaError(f"{path}: {message}", location=_line_of(data, loc),
                          fix="see components/README.md for the file grammar") from None
