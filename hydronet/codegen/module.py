"""Turning generated source into callable functions.

The source is compiled under a ``<hydronet:NAME:HASH>`` file name that is
registered in `linecache`, so a traceback from inside a model shows the
generated line (with its origin comment). Compiled namespaces are cached by
the hash of the source text.
"""
from __future__ import annotations

import linecache
import math

import numpy as np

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
    code = compile(source, file, "exec")
    namespace = {"__name__": f"hydronet_generated_{source_hash[:12]}", "math": math, "np": np}
    exec(code, namespace)  # our own generated text, never user input
    _CACHE[source_hash] = namespace
    return namespace
