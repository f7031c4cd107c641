"""Solver backends by name. A backend turns a GeneratedModel into something
that integrates it; `scipy` is the reference and is always there."""
from __future__ import annotations

import os

from ..errors import HydronetError, did_you_mean

_BACKENDS: dict = {}


def register_backend(name: str, factory, available=lambda: True) -> None:
    """factory(generated_model) -> an object with .integrate(...); see scipy_backend."""
    _BACKENDS[name] = (factory, available)


def backend_names() -> list[str]:
    return [name for name, (_, available) in _BACKENDS.items() if available()]


def get_backend(name: str):
    if name not in _BACKENDS:
        raise HydronetError(f"unknown backend '{name}'." + did_you_mean(name, _BACKENDS),
                            fix="available backends: " + ", ".join(backend_names()))
    factory, available = _BACKENDS[name]
    if not available():
        raise HydronetError(f"the backend '{name}' is not installed on this machine",
                            fix="use backend='scipy', or install its dependencies")
    return factory


def default_backend() -> str:
    """HYDRONET_BACKEND if set, else ``compiled`` where it is installed (numba; it
    builds the model with the system C compiler, or numba alone without one),
    else ``scipy``, the reference, which is always there."""
    explicit = os.environ.get("HYDRONET_BACKEND")
    if explicit:
        return explicit
    compiled = _BACKENDS.get("compiled")
    return "compiled" if compiled is not None and compiled[1]() else "scipy"
