"""The user cache folder, and the cache of reduced and generated models.

``$HYDRONET_CACHE_DIR``, else ``$XDG_CACHE_HOME/hydronet``, else
``~/.cache/hydronet``. Reduction and code generation (sympy) are the slow
part of `Model.compile`; their result is stored under a hash of everything
it depends on (the flat system as text, the nominal values, the hydronet
version and the source of its reduce and codegen stages, so that an edited
checkout never reads a stale model), so a second compile of the same circuit skips them. A cache entry
that cannot be read is rebuilt, never trusted.
"""
from __future__ import annotations

import functools
import hashlib
import os
import pickle
import tempfile
from pathlib import Path

from .version import __version__


def cache_folder() -> Path:
    explicit = os.environ.get("HYDRONET_CACHE_DIR")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(Path.home(), ".cache")
    return Path(base) / "hydronet"


@functools.cache
def _pipeline_digest() -> str:
    """Hash of the source files that turn a flat system into generated code."""
    digest = hashlib.sha256()
    package = Path(__file__).parent
    for path in sorted([*package.glob("reduce/*.py"), *package.glob("codegen/*.py")]):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def _tree(expression, out: list) -> None:
    """The expression tree as tokens: what str() shows, ten times faster (str(flat)
    printed every equation and was most of a warm compile's key)."""
    out.append(type(expression).__name__)
    if expression.is_Atom:
        out.append(repr(float(expression)) if expression.is_Float else str(expression))
        return
    out.append("(")
    for argument in expression.args:
        _tree(argument, out)
    out.append(")")


def model_key(flat) -> str:
    """Hash of everything the reduced and generated model depend on."""
    parts = [__version__, _pipeline_digest(), flat.name, str(flat.file)]
    for parameter in flat.parameters.values():
        value = (f"{parameter.value!r}" if parameter.value is not None
                 else f"= {parameter.binding}")
        parts.append(f"{parameter.name} {value} [{parameter.unit}] {parameter.structural}")
    for variable in flat.variables.values():
        parts.append(f"{variable.name} [{variable.unit}] {variable.kind} {variable.nominal!r} "
                     f"start {variable.start}")
    for equation in flat.equations:
        tokens: list = []
        _tree(equation.residual, tokens)
        parts.append(" ".join(tokens) + f" # {equation.origin} {equation.origin.text!r}")
    parts.append(repr(sorted(flat.node_aliases.items())))
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def load_generated(key: str, flat_of):
    """(reduced, generated) from the cache, or None. ``reduced`` is a callable
    that reads the reduced system when something asks for it (error messages,
    ``compiled.reduced``): simulating needs only the generated model, and
    unpickling sympy expressions is most of a warm compile. ``flat_of()``
    gives the flat system (which the load cache may not have built yet)."""
    if os.environ.get("HYDRONET_NO_CACHE"):
        return None
    stem = cache_folder() / "models" / key
    try:
        with Path(f"{stem}.generated.pickle").open("rb") as handle:
            generated = pickle.load(handle)
    except Exception:  # missing, truncated, or written by another version: rebuild
        return None

    def reduced():
        flat = flat_of()
        try:
            with Path(f"{stem}.reduced.pickle").open("rb") as handle:
                system = pickle.load(handle)
        except Exception:  # gone since: reduce again (the same flat system, the same result)
            from .reduce import reduce_system
            system = reduce_system(flat)
        system.flat = flat
        generated.reduced = system
        return system

    return reduced, generated


def store_generated(key: str, flat, reduced, generated) -> None:
    if os.environ.get("HYDRONET_NO_CACHE"):
        return
    folder = cache_folder() / "models"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        reduced.flat, generated.reduced = None, None  # put back below and on load
        try:
            payloads = {"reduced": pickle.dumps(reduced, protocol=pickle.HIGHEST_PROTOCOL),
                        "generated": pickle.dumps(generated, protocol=pickle.HIGHEST_PROTOCOL)}
        finally:
            reduced.flat, generated.reduced = flat, reduced
        for kind in ("reduced", "generated"):   # generated last: it marks a whole entry
            with tempfile.NamedTemporaryFile(dir=folder, delete=False) as handle:
                handle.write(payloads[kind])
            os.replace(handle.name, folder / f"{key}.{kind}.pickle")
    except Exception:  # an unwritable cache only costs time
        return
