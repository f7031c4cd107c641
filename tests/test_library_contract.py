"""Every part of the built-in library: parses, is documented, declares a unit
and a doc for every parameter, is locally balanced (checked when it is
loaded), and is used by at least one circuit under circuits/."""
from pathlib import Path

import pytest

from hydronet.lang.library import Library, builtin_library
from hydronet.lang.source import load_yaml

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = Library()
TYPES = [t for t in LIBRARY.all_types() if t.split("/")[0] in
         {"fluids", "hydraulic", "mechanical", "valves", "control", "pumps"}]


def _types_used_by(definition, seen, library):
    for instance in definition.components.values():
        if instance.type not in seen:
            seen.add(instance.type)
            child = library.definition(instance.type)
            seen.update(child.extends)
            _types_used_by(child, seen, library)


def _used_types() -> set:
    used = {"fluids/Liquid"}  # the default fluid of every circuit without 'fluid:'
    for path in sorted((ROOT / "circuits").rglob("*.yaml")):
        raw = load_yaml(path)
        if "circuit" not in raw:
            continue
        library = Library(circuit_folder=path.parent)
        definition = library.load_file(path, path.stem)
        fluid = definition.fluid
        if fluid is not None:
            used.add(fluid if isinstance(fluid, str) else fluid["type"])
        for instance in definition.components.values():
            used.add(instance.type)
            child = library.definition(instance.type)
            used.update(child.extends)
            _types_used_by(child, used, library)
    return used


USED = _used_types()


def test_the_library_is_found_and_not_empty():
    assert (builtin_library() / "hydraulic" / "Volume.yaml").is_file()
    assert len(TYPES) >= 8


@pytest.mark.parametrize("type_name", TYPES)
def test_part_is_documented_and_has_units(type_name):
    definition = LIBRARY.definition(type_name)  # parses, checks names and balance
    assert len(definition.doc) >= 20, f"{type_name}: the doc must say what the part models"
    raw = load_yaml(LIBRARY.find(type_name))
    for name, parameter in (raw.get("parameters") or {}).items():
        assert "unit" in parameter, f"{type_name}: parameter '{name}' declares no unit " \
                                    "(write unit: 1 for dimensionless)"
        assert parameter.get("doc"), f"{type_name}: parameter '{name}' has no doc"
    for name, variable in (raw.get("variables") or {}).items():
        assert "unit" in variable, f"{type_name}: variable '{name}' declares no unit"
    for name, port in (raw.get("ports") or {}).items():
        assert isinstance(port, dict) and port.get("doc"), f"{type_name}: port '{name}' has no doc"


@pytest.mark.parametrize("type_name", TYPES)
def test_part_is_used_by_a_circuit(type_name):
    definition = LIBRARY.definition(type_name)
    if definition.partial:
        extended = any(type_name in LIBRARY.definition(t).extends for t in USED
                       if t in TYPES)
        assert extended, f"partial {type_name} is not extended by any part a circuit uses"
        return
    assert type_name in USED, f"{type_name} is not used by any circuit under circuits/"
