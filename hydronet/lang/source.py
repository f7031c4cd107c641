"""Reading YAML files safely, keeping the line of every key.

`load_yaml` returns plain dicts and lists whose mappings are `Mapping`
objects: a dict that also knows the file and the line of each key, so later
stages can say "Volume.yaml:12". Anchors and aliases are refused (they allow
exponential "billion laughs" files and hydronet has ``extends`` instead), and
so are files over a size limit.
"""
from __future__ import annotations

import re
from pathlib import Path

import yaml

from ..errors import FileFormatError, Location
from . import file_log

MAX_FILE_BYTES = 1_000_000


class Mapping(dict):
    """A YAML mapping that remembers where it and each of its keys were written."""

    file: str | None = None
    line: int | None = None
    key_lines: dict
    # file of each key written in another file than the mapping itself (a circuit's
    # merged `extends`, lang.circuit_extends); None for a mapping read from one file
    key_files: dict | None = None

    def file_of(self, key) -> str | None:
        """The file that wrote `key` (the mapping's own file unless merged from another)."""
        return (self.key_files or {}).get(key, self.file)

    def location(self, key=None) -> Location:
        if key is None:
            return Location(self.file, self.line)
        key_lines = getattr(self, "key_lines", {})
        return Location(self.file_of(key), key_lines.get(key, self.line))


class _Loader(yaml.SafeLoader):
    pass


def _compose_node(self, parent, index):
    if self.check_event(yaml.AliasEvent):
        event = self.peek_event()
        raise FileFormatError("YAML aliases (*name) are not allowed in hydronet files",
                              location=Location(self.name, event.start_mark.line + 1),
                              fix="write the value out, or share it with 'extends' or a parameter")
    event = self.peek_event()
    anchor = getattr(event, "anchor", None)
    if anchor is not None:
        raise FileFormatError("YAML anchors (&name) are not allowed in hydronet files",
                              location=Location(self.name, event.start_mark.line + 1),
                              fix="write the value out, or share it with 'extends' or a parameter")
    return yaml.SafeLoader.compose_node(self, parent, index)


def _construct_mapping(self, node, deep=False):
    mapping = Mapping()
    mapping.file = self.name
    mapping.line = node.start_mark.line + 1
    mapping.key_lines = {}
    for key_node, value_node in node.value:
        key = self.construct_object(key_node, deep=True)
        if not isinstance(key, (str, int, float, bool)) or isinstance(key, bool):
            raise FileFormatError(f"mapping keys must be names, got {key!r}",
                                  location=Location(self.name, key_node.start_mark.line + 1))
        key = str(key)
        if key in mapping:
            raise FileFormatError(f"key '{key}' appears twice",
                                  location=Location(self.name, key_node.start_mark.line + 1),
                                  fix="keep one of the two entries")
        mapping[key] = self.construct_object(value_node, deep=True)
        mapping.key_lines[key] = key_node.start_mark.line + 1
    return mapping


class Sequence(list):
    """A YAML sequence that remembers the line of each item."""

    item_lines: list

    def line_of(self, position: int) -> int | None:
        return self.item_lines[position] if position < len(self.item_lines) else None


def _construct_sequence(self, node, deep=False):
    sequence = Sequence(self.construct_object(child, deep=True) for child in node.value)
    sequence.item_lines = [child.start_mark.line + 1 for child in node.value]
    return sequence


_Loader.compose_node = _compose_node
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
# Timestamps and other implicit types beyond numbers/bools/null are not hydronet values.
# Numbers follow YAML 1.2 rather than PyYAML's YAML 1.1 (fix: '1:30' was the base-60
# integer 90, and '2e-7', with no dot, was text rather than a number).
_INT = re.compile(r"^[-+]?(?:0|[1-9][0-9_]*)$")
_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*\.[0-9_]*(?:[eE][-+]?[0-9]+)?"
                    r"|\.[0-9][0-9_]*(?:[eE][-+]?[0-9]+)?|[0-9][0-9_]*[eE][-+]?[0-9]+)$")
_NUMBERS = {"tag:yaml.org,2002:int": _INT, "tag:yaml.org,2002:float": _FLOAT}
_Loader.yaml_implicit_resolvers = {
    key: [(tag, _NUMBERS.get(tag, regexp)) for tag, regexp in resolvers
          if tag in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:int",
                     "tag:yaml.org,2002:float", "tag:yaml.org,2002:null")]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


def load_yaml_text(text: str, name: str) -> Mapping:
    """Parse YAML text whose top level must be a mapping."""
    if len(text.encode("utf-8", "replace")) > MAX_FILE_BYTES:
        raise FileFormatError(f"file is larger than {MAX_FILE_BYTES} bytes",
                              location=Location(name),
                              fix="split it into component files")
    loader = _Loader(text)
    loader.name = name
    try:
        data = loader.get_single_data()
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line = mark.line + 1 if mark else None
        raise FileFormatError(f"not valid YAML: {error.problem or error}",
                              location=Location(name, line),
                              fix="check the indentation and the ':' after each key") from None
    except yaml.YAMLError as error:
        raise FileFormatError(f"not valid YAML: {error}", location=Location(name)) from None
    except RecursionError:
        raise FileFormatError("the YAML is nested too deeply", location=Location(name),
                              fix="hydronet files need only a few levels of nesting") from None
    finally:
        loader.dispose()
    if not isinstance(data, Mapping):
        raise FileFormatError("the file must be a YAML mapping (key: value lines)",
                              location=Location(name, 1))
    return data


def load_yaml(path: str | Path) -> Mapping:
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise FileFormatError(f"file '{path}' does not exist", location=Location(str(path)),
                              fix="check the path") from None
    except OSError as error:
        raise FileFormatError(f"cannot read '{path}': {error.strerror}",
                              location=Location(str(path))) from None
    if len(raw) > MAX_FILE_BYTES:
        raise FileFormatError(f"file is larger than {MAX_FILE_BYTES} bytes",
                              location=Location(str(path)), fix="split it into component files")
    file_log.record_read(path, raw)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        raise FileFormatError(f"file is not UTF-8 text (byte {error.start})",
                              location=Location(str(path)), fix="save it as UTF-8") from None
    return load_yaml_text(text, str(path))
