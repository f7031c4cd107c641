"""Circuit inheritance: ``extends: V1.yaml`` in a circuit file.

A case of a test bench is its base circuit with a few changes, so a circuit
file may name one base circuit file (a path relative to the file) and write
only what differs. The merge happens on the raw YAML, before the grammar is
checked, so everything after it (schema, definitions, flattening, code
generation) sees one ordinary circuit. Every merged key keeps the file and
line of the file that wrote it (`source.Mapping.key_files`), so an error or
a generated-code comment about an inherited instance points at the base
file, and one about an override at the child.

Rules (the child is the file that says ``extends``):

* ``components``, per instance name: an entry without ``type`` or with the
  base's ``type`` is merged over the base's entry key by key (the child wins;
  ``key: null`` drops a modification, so the part's default applies again);
  an entry with another ``type`` replaces the instance; a new name adds an
  instance (it needs a ``type``); ``name: null`` removes the instance.
* ``nodes``, per node name: a list replaces the base's node, a new name adds
  a node, ``name: null`` removes it. A node of the result that still names a
  removed instance is an error at the line that removed it.
* ``fluid``: merged key by key like an instance (a text value is its
  ``type``); another ``type`` replaces it.
* ``simulation``: merged key by key (``key: null`` restores the default).
* ``parameters``, ``tables``, ``variables``, ``functions``: per name, the
  child's entry replaces the base's, ``name: null`` removes it.
  ``equations``: the base's, then the child's.
* ``schema_version``, ``circuit`` (the name) and ``doc`` are the child's.

The base may itself extend another circuit (checked for cycles); one base
per file is enough, so a list is refused.
"""
from __future__ import annotations

from pathlib import Path

from ..errors import Location, SchemaError, did_you_mean
from .source import Mapping, load_yaml

MAX_DEPTH = 16

# sections merged entry by entry, where the child's entry replaces the base's
_BY_NAME = ("parameters", "tables", "variables", "functions")
# keys that belong to the child file alone
_OWN = ("schema_version", "circuit", "doc", "partial", "extends")


def is_circuit_extends(raw: Mapping) -> bool:
    """True when the file is a circuit that extends a base circuit file."""
    if "extends" not in raw:
        return False
    extends = raw["extends"]
    names_file = isinstance(extends, str) and extends.strip().endswith((".yaml", ".yml"))
    return "circuit" in raw or names_file


def merge_circuit_extends(raw: Mapping, _chain: tuple = ()) -> Mapping:
    """The circuit file `raw` with its base circuit merged in (recursively)."""
    here = Path(raw.file).resolve()
    location = raw.location("extends")
    extends = raw["extends"]
    if "circuit" not in raw:
        raise SchemaError(f"'extends: {extends}' names a circuit file, but this file is not a "
                          "circuit", location=location,
                          fix="add 'circuit: NAME' (a component extends partial components by "
                              "their type, e.g. 'extends: [hydraulic/TwoPort]')")
    if isinstance(extends, list):
        raise SchemaError("a circuit extends one base circuit, not a list "
                          f"({len(extends)} entries)", location=location,
                          fix="write one path, e.g. 'extends: V1.yaml'; to build on two "
                              "cases, let one of them extend the other")
    if not isinstance(extends, str) or not extends.strip().endswith((".yaml", ".yml")):
        raise SchemaError(f"a circuit's 'extends' is the path of its base circuit file, "
                          f"got {extends!r}", location=location,
                          fix="write the path relative to this file, e.g. 'extends: V1.yaml'")
    chain = _chain + (here,)
    base_path = (here.parent / extends.strip()).resolve()
    if base_path in chain:
        cycle = " -> ".join(p.name for p in chain[chain.index(base_path):] + (base_path,))
        raise SchemaError(f"'extends' of circuits forms a cycle: {cycle}", location=location,
                          fix="remove the 'extends' that leads back to a file already in "
                              "the chain")
    if len(chain) > MAX_DEPTH:
        raise SchemaError(f"'extends' of circuits is nested more than {MAX_DEPTH} deep",
                          location=location, fix="extend a base circuit directly")
    if not base_path.is_file():
        raise SchemaError(f"the base circuit '{extends}' does not exist (looked for "
                          f"{base_path})", location=location,
                          fix="write the path of an existing circuit file, relative to "
                              f"the folder of {here.name}")
    # read through the path as written (relative stays relative in messages)
    base = load_yaml(Path(raw.file).parent / extends.strip())
    if "circuit" not in base:
        raise SchemaError(f"'{extends}' is not a circuit file (it has no 'circuit:' line), "
                          "so it cannot be extended as one", location=location,
                          fix="extend a circuit file, or use a component as an instance")
    if "extends" in base:
        base = merge_circuit_extends(base, chain)
    from .schema import parse_file_spec  # the base must be a valid circuit on its own
    parse_file_spec(_without(base, "extends"))
    merged = _merge(base, raw)
    # the base files, nearest first: their folders join the library path (lang.library)
    merged.base_files = (base_path,) + getattr(base, "base_files", ())
    return merged


def _new_mapping(like: Mapping) -> Mapping:
    mapping = Mapping()
    mapping.file, mapping.line = like.file, like.line
    mapping.key_lines, mapping.key_files = {}, {}
    return mapping


def _copy_key(target: Mapping, source: Mapping, key) -> None:
    target[key] = source[key]
    target.key_lines[key] = getattr(source, "key_lines", {}).get(key, source.line)
    target.key_files[key] = source.file_of(key)


def _without(mapping: Mapping, key) -> Mapping:
    result = _new_mapping(mapping)
    for name in mapping:
        if name != key:
            _copy_key(result, mapping, name)
    return result


def _overlay(base: Mapping, child: Mapping) -> Mapping:
    """`child` over `base`, key by key, in the base's order; a null child value
    removes the key."""
    result = _new_mapping(child)
    for key in base:
        _copy_key(result, base, key)
    for key in child:
        if child[key] is None:
            result.pop(key, None)
            result.key_lines.pop(key, None)
            result.key_files.pop(key, None)
        else:
            _copy_key(result, child, key)
    return result


def _section(raw: Mapping, key: str) -> Mapping:
    value = raw.get(key)
    if isinstance(value, Mapping):
        return value
    if value is not None:
        raise SchemaError(f"'{key}' must be a mapping (name: entry lines)",
                          location=raw.location(key))
    return _new_mapping(raw)


def _describe(location: Location) -> str:
    return f"{Path(location.file).name}:{location.line}" if location.file else "?"


def _merge(base: Mapping, child: Mapping) -> Mapping:
    result = _new_mapping(child)
    for key in base:  # inherited keys first, in the base's order
        if key not in _OWN:
            _copy_key(result, base, key)
    removed: dict = {}
    for key in child:
        if key == "extends":
            continue
        if key in _OWN or key not in base:
            if key == "components" or key == "nodes" or key in _BY_NAME:
                _check_nothing_to_remove(child, key)
            _copy_key(result, child, key)
            continue
        if key == "components":
            merged, removed = _merge_components(_section(base, key), _section(child, key))
        elif key == "nodes" or key in _BY_NAME:
            merged, _ = _merge_by_name(_section(base, key), _section(child, key), key)
        elif key == "fluid":
            merged = _merge_fluid(base, child)
        elif key == "simulation":
            merged = _overlay(_section(base, key), _section(child, key))
        elif key == "equations" and isinstance(base[key], list) and isinstance(child[key], list):
            merged = base[key] + child[key]
        else:
            merged = child[key]
        result[key] = merged
        result.key_lines[key] = child.key_lines.get(key, child.line)
        result.key_files[key] = child.file_of(key)
    if removed:
        _check_removed_instances(result, removed)
    return result


def _check_nothing_to_remove(child: Mapping, key: str) -> None:
    """A null entry in a section the base does not have removes nothing."""
    section = child.get(key)
    if isinstance(section, Mapping):
        for name, value in section.items():
            if value is None:
                raise SchemaError(f"'{name}: null' under '{key}' removes an entry, but the base "
                                  f"circuit has no '{key}' at all", location=section.location(name),
                                  fix=f"remove the line, or give '{name}' an entry")


def _merge_by_name(base: Mapping, child: Mapping, section: str):
    """Entries by name: the child's replaces, null removes, a new name adds."""
    result = _new_mapping(child)
    for name in base:
        _copy_key(result, base, name)
    removed = {}
    for name, value in child.items():
        if value is None:
            if name not in base:
                raise SchemaError(
                    f"'{name}: null' removes the {section[:-1]} '{name}', but the base circuit "
                    f"has none." + did_you_mean(name, base), location=child.location(name),
                    fix=f"name one of the base's {section}, or remove the line")
            del result[name]
            removed[name] = child.location(name)
        else:
            _copy_key(result, child, name)
    return result, removed


def _merge_components(base: Mapping, child: Mapping):
    result = _new_mapping(child)
    for name in base:
        _copy_key(result, base, name)
    removed = {}
    for name, entry in child.items():
        location = child.location(name)
        if entry is None:
            if name not in base:
                raise SchemaError(
                    f"'{name}: null' removes the instance '{name}', but the base circuit has "
                    f"no such instance." + did_you_mean(name, base), location=location,
                    fix="name an instance of the base circuit, or remove the line")
            del result[name]
            removed[name] = location
            continue
        inherited = base.get(name)
        if isinstance(entry, Mapping) and isinstance(inherited, Mapping) and (
                "type" not in entry or entry["type"] == inherited.get("type")):
            result[name] = _overlay(inherited, entry)
        elif isinstance(entry, Mapping) and "type" not in entry:
            raise SchemaError(
                f"'{name}' is not an instance of the base circuit, so it needs a 'type'."
                + did_you_mean(name, base), location=location,
                fix="fix the name to change an inherited instance, or add e.g. "
                    "'type: hydraulic/Volume' to add one")
        else:  # a new instance, or a new type: the child's entry replaces the base's
            result[name] = entry
        result.key_lines[name] = child.key_lines.get(name, child.line)
        result.key_files[name] = child.file_of(name)
    return result, removed


def _merge_fluid(base: Mapping, child: Mapping):
    def as_mapping(raw: Mapping):
        value = raw["fluid"]
        if isinstance(value, str):
            mapping = _new_mapping(raw)
            mapping["type"] = value
            mapping.key_lines["type"] = raw.key_lines.get("fluid", raw.line)
            mapping.key_files["type"] = raw.file_of("fluid")
            return mapping
        return value

    inherited, own = as_mapping(base), as_mapping(child)
    if not isinstance(inherited, Mapping) or not isinstance(own, Mapping):
        return child["fluid"]  # not a mapping: the grammar check reports it
    if "type" in own and own["type"] != inherited.get("type"):
        return own
    return _overlay(inherited, own)


def _check_removed_instances(result: Mapping, removed: dict) -> None:
    nodes = result.get("nodes")
    if not isinstance(nodes, Mapping):
        return
    for node_name, members in nodes.items():
        for member in members if isinstance(members, list) else ():
            head = str(member).split(".")[0].split("[")[0]
            if head in removed:
                raise SchemaError(
                    f"instance '{head}' is removed here, but node '{node_name}' "
                    f"({_describe(nodes.location(node_name))}) still names '{member}'",
                    location=removed[head],
                    fix=f"in this file, give node '{node_name}' a new list of members, or "
                        f"remove it with '{node_name}: null'")
