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


def model_key(flat) -> str:
    nominals = ",".join(f"{v.name}:{v.nominal!r}" for v in flat.variables.values())
    text = "\n".join([__version__, _pipeline_digest(), str(flat), nominals,
                      repr(sorted(flat.node_aliases.items()))])
    return hashlib.sha256(text.encode()).hexdigest()


def load_generated(flat):
    """(reduced, generated) from the cache, or None."""
    if os.environ.get("HYDRONET_NO_CACHE"):
        return None
    path = cache_folder() / "models" / f"{model_key(flat)}.pickle"
    try:
        with path.open("rb") as handle:
            reduced, generated = pickle.load(handle)
    except Exception:  # missing, truncated, or written by another version: rebuild
        return None
    reduced.flat = flat
    generated.reduced = reduced
    return reduced, generated


def store_generated(flat, reduced, generated) -> None:
    if os.environ.get("HYDRONET_NO_CACHE"):
        return
    folder = cache_folder() / "models"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        reduced.flat = None  # the caller's own flat system is put back on load
        try:
            payload = pickle.dumps((reduced, generated), protocol=pickle.HIGHEST_PROTOCOL)
        finally:
            reduced.flat = flat
        with tempfile.NamedTemporaryFile(dir=folder, delete=False) as handle:
            handle.write(payload)
        os.replace(handle.name, folder / f"{model_key(flat)}.pickle")
    except Exception:  # an unwritable cache only costs time
        return
