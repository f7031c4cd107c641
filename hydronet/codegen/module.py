"""Turning generated source into callable functions.

The source is compiled under a ``<hydronet:NAME:HASH>`` file name that is
registered in `linecache`, so a traceback from inside a model shows the
generated line (with its origin comment). Compiled namespaces are cached by
the hash of the source text, in this process, and their code objects in the
user cache.
"""
from __future__ import annotations

import importlib.util
import linecache
import marshal
import math
import os
import tempfile

import numpy as np

from ..cache import cache_folder

_CACHE: dict[str, dict] = {}


def filename(name: str, source_hash: str) -> str:
    return f"<hydronet:{name}:{source_hash[:12]}>"


def load_namespace(name: str, source: str, source_hash: str) -> dict:
    """The generated module's globals (functions and name tables), cached."""
    cached = _CACHE.get(source_hash)
    if cached is not None:
        return cached
    file = filename(name, source_hash)
    linecache.cache[file] = (len(source), None, source.splitlines(True), file)
    code = _compiled(source, file, source_hash)
    namespace = {"__name__": f"hydronet_generated_{source_hash[:12]}", "math": math, "np": np}
    exec(code, namespace)  # our own generated text, never user input
    _CACHE[source_hash] = namespace
    return namespace


def _compiled(source: str, file: str, source_hash: str):
    """The code object of the source: from the user cache (marshal, keyed by the
    source hash and the interpreter's bytecode version) or compiled and stored.
    Compiling the seed bench's 3000 lines takes 0.13 s, a quarter of a warm
    compile; reading them back takes milliseconds."""
    if os.environ.get("HYDRONET_NO_CACHE"):
        return compile(source, file, "exec")
    path = cache_folder() / "code" / f"{source_hash}-{importlib.util.MAGIC_NUMBER.hex()}.marshal"
    try:
        code = marshal.loads(path.read_bytes())
        if code.co_filename == file:
            return code
    except Exception:  # missing, or unreadable: compile again
        pass
    code = compile(source, file, "exec")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=path.parent, delete=False) as handle:
            handle.write(marshal.dumps(code))
        os.replace(handle.name, path)   # atomic: a concurrent reader sees a whole file
    except OSError:  # an unwritable cache only costs time
        pass
    return code
