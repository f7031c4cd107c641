"""Which files a load read, and which library paths it looked for.

The load cache (hydronet/load_cache.py) may skip parsing and flattening only
while a circuit's inputs are unchanged. Those inputs are exactly the YAML
files `load_yaml` read and the answers `Library.find` got when it looked for
a component file along the library path (a file added to an earlier folder
would shadow the one used). Both go through here, and while a `recording()`
is open they are written down.
"""
from __future__ import annotations

import contextlib
import contextvars
import hashlib
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class FileLog:
    reads: dict = field(default_factory=dict)    # resolved path -> sha256 of its bytes
    probes: dict = field(default_factory=dict)   # resolved path -> it was a file


_ACTIVE: contextvars.ContextVar[FileLog | None] = contextvars.ContextVar("file_log",
                                                                         default=None)


@contextlib.contextmanager
def recording():
    """A FileLog of every read and probe inside the block."""
    log = FileLog()
    token = _ACTIVE.set(log)
    try:
        yield log
    finally:
        _ACTIVE.reset(token)


def record_read(path: Path, data: bytes) -> None:
    log = _ACTIVE.get()
    if log is not None:
        log.reads[str(Path(path).resolve())] = digest(data)


def is_file(path: Path) -> bool:
    """path.is_file(), written down as a probe."""
    exists = path.is_file()
    log = _ACTIVE.get()
    if log is not None:
        log.probes.setdefault(str(path.resolve()), exists)
    return exists


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def unchanged(log: FileLog) -> bool:
    """True when every file of the log reads the same bytes and every probe
    gives the same answer."""
    try:
        for name, expected in log.probes.items():
            if Path(name).is_file() != expected:
                return False
        for name, expected in log.reads.items():
            if digest(Path(name).read_bytes()) != expected:
                return False
    except OSError:  # unreadable now: a fresh load says what is wrong with it
        return False
    return True
