"""Skipping parse and flatten for a circuit whose files have not changed.

Once the reduced and generated model come from the model cache (cache.py),
parsing and flattening the circuit was most of a warm compile: 1.4 s of
2.3 s for the seed bench. So `load` keeps, per circuit, an entry under a hash
of the circuit's path, the overrides, the library folders and hydronet's own
source, holding:

* every file the load read, with a hash of its bytes, and every library path
  it looked for, with whether it existed (lang/file_log.py);
* the model cache key of the flat system;
* the flat system's summary (network/flat.py, `FlatSummary`): what a compiled
  model needs to simulate.

The entry is used only while every one of those files reads the same bytes
and every looked-for path gives the same answer; then `load` returns a model
whose flat system is built only when something asks for it (``model.flat``,
an error message, a reduction the model cache does not have). An entry that
cannot be read is rebuilt, never trusted. ``HYDRONET_NO_CACHE`` turns it off.
"""
from __future__ import annotations

import functools
import hashlib
import os
import pickle
import tempfile
from dataclasses import dataclass
from pathlib import Path

from .cache import cache_folder
from .lang.file_log import FileLog, unchanged
from .network.flat import FlatSummary
from .version import __version__


@dataclass
class LoadEntry:
    log: FileLog
    model_key: str
    summary: FlatSummary


@functools.cache
def _source_digest() -> str:
    """Hash of hydronet's own source: a changed parser or flattener is a new entry."""
    digest = hashlib.sha256(__version__.encode())
    package = Path(__file__).parent
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def entry_key(path: Path, overrides: dict | None, folders) -> str:
    parts = [_source_digest(), str(Path(path).resolve()),
             repr(sorted((str(k), repr(v)) for k, v in (overrides or {}).items())),
             *(str(folder) for folder in folders)]
    return hashlib.sha256("\n".join(parts).encode()).hexdigest()


def _entry_file(key: str) -> Path:
    return cache_folder() / "loads" / f"{key}.pickle"


def lookup(key: str) -> LoadEntry | None:
    """The entry, if there is one and the files it depends on are unchanged."""
    if os.environ.get("HYDRONET_NO_CACHE"):
        return None
    try:
        with _entry_file(key).open("rb") as handle:
            entry = pickle.load(handle)
    except Exception:  # missing, truncated, or written by another version: load afresh
        return None
    if not isinstance(entry, LoadEntry) or not unchanged(entry.log):
        return None
    return entry


def store(key: str, entry: LoadEntry) -> None:
    if os.environ.get("HYDRONET_NO_CACHE"):
        return
    target = _entry_file(key)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        payload = pickle.dumps(entry, protocol=pickle.HIGHEST_PROTOCOL)
        with tempfile.NamedTemporaryFile(dir=target.parent, delete=False) as handle:
            handle.write(payload)
        os.replace(handle.name, target)   # atomic: a concurrent load sees a whole entry
    except Exception:  # an unwritable cache only costs time
        return
