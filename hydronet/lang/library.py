"""Finding component files, as MODELICAPATH does.

A component's ``type`` is its path inside a library folder:
``hydraulic/Volume`` is ``<library>/hydraulic/Volume.yaml``. Folders are
searched in this order, first match wins:

1. folders given explicitly (``--lib DIR`` on the CLI, ``library_paths=``),
2. the folder of the circuit file being loaded,
3. the folders in the ``HYDRONET_PATH`` environment variable (``os.pathsep``-separated),
4. the folders of the base circuits a circuit file extends (``extends: V1.yaml``,
   lang.circuit_extends), nearest base first,
5. the built-in library that ships with hydronet (``components/`` in the source tree).
"""
from __future__ import annotations

import importlib.resources
import os
import re
from pathlib import Path

from ..errors import LibraryError, Location, SchemaError, did_you_mean
from . import file_log
from .circuit_extends import is_circuit_extends, merge_circuit_extends
from .definitions import Definition, build_definition
from .schema import parse_file_spec
from .source import load_yaml

TYPE_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*$")
MAX_EXTENDS_DEPTH = 16


def builtin_library() -> Path:
    """The folder of the built-in parts, in a checkout and after `pip install`.

    In a source checkout (and an editable install) it is ``components/`` beside
    the ``hydronet/`` package; a regular install ships the same files as the
    package ``hydronet.builtin_components``.
    """
    checkout = Path(__file__).resolve().parents[2] / "components"
    if (checkout / "fluids" / "Liquid.yaml").is_file():
        return checkout
    return Path(str(importlib.resources.files("hydronet.builtin_components")))


class Library:
    """An ordered list of library folders and the definitions read from them."""

    def __init__(self, paths=(), circuit_folder: Path | None = None):
        folders = [Path(p) for p in paths]
        if circuit_folder is not None:
            folders.append(Path(circuit_folder))
        folders += [Path(p) for p in os.environ.get("HYDRONET_PATH", "").split(os.pathsep) if p]
        folders.append(builtin_library())
        self.folders = []
        for folder in folders:
            resolved = folder.resolve()
            if resolved not in self.folders:
                self.folders.append(resolved)
        self._definitions: dict[str, Definition] = {}

    def find(self, type_name: str, requested_at: Location | None = None) -> Path:
        if not isinstance(type_name, str) or not TYPE_NAME.match(type_name):
            raise LibraryError(f"'{type_name}' is not a component type name",
                               location=requested_at,
                               fix="write the path inside the library without '.yaml', "
                                   "e.g. hydraulic/Volume")
        for folder in self.folders:
            candidate = folder / f"{type_name}.yaml"
            if file_log.is_file(candidate):
                return candidate
        known = self.all_types()
        raise LibraryError(
            f"no component '{type_name}' on the library path." + did_you_mean(type_name, known),
            location=requested_at,
            fix="check the spelling, or add its folder with --lib DIR or HYDRONET_PATH "
                f"(searched: {', '.join(str(f) for f in self.folders)})")

    def definition(self, type_name: str, requested_at: Location | None = None,
                   _chain: tuple = ()) -> Definition:
        if type_name in self._definitions:
            return self._definitions[type_name]
        if type_name in _chain or len(_chain) > MAX_EXTENDS_DEPTH:
            raise SchemaError("'extends' forms a cycle: " + " -> ".join(_chain + (type_name,)),
                              location=requested_at, fix="remove one of the extends")
        path = self.find(type_name, requested_at)
        definition = self.load_file(path, type_name, _chain + (type_name,))
        self._definitions[type_name] = definition
        return definition

    def load_file(self, path: Path, type_name: str, _chain: tuple = ()) -> Definition:
        raw = load_yaml(path)
        if is_circuit_extends(raw):  # 'extends: V1.yaml': merge the base circuit in
            raw = merge_circuit_extends(raw)
            for base_file in raw.base_files:  # parts beside a base circuit are found too
                folder = base_file.parent.resolve()
                if folder not in self.folders:
                    self.folders.insert(len(self.folders) - 1, folder)
        spec = parse_file_spec(raw)
        if spec.component is not None and spec.component != Path(path).stem:
            raise SchemaError(f"the file declares component '{spec.component}' but is named "
                              f"'{Path(path).name}'", location=raw.location("component"),
                              fix=f"rename the file to {spec.component}.yaml or fix the name")
        parents = [self.definition(parent, raw.location("extends"), _chain)
                   for parent in spec.extends]
        for parent in parents:
            if not parent.partial:
                raise SchemaError(f"'{parent.type_name}' is not a partial component and cannot "
                                  "be extended", location=raw.location("extends"),
                                  fix="extend a partial (a file with 'partial: true')")
        return build_definition(spec, raw, type_name, parents)

    def all_types(self) -> list[str]:
        """Every component type on the path (first folder wins for duplicates)."""
        types = []
        for folder in self.folders:
            if not folder.is_dir():
                continue
            for file in sorted(folder.rglob("*.yaml")):
                relative = file.relative_to(folder).with_suffix("").as_posix()
                if TYPE_NAME.match(relative) and relative not in types:
                    types.append(relative)
        return types
