"""The solve stage: a GeneratedModel and a parameter vector -> Result."""
from . import compiled_backend  # noqa: F401  (registers 'compiled'; imports numba lazily)
from . import scipy_backend  # noqa: F401  (registers the reference backend)
from .registry import backend_names, default_backend, get_backend, register_backend

__all__ = ["backend_names", "default_backend", "get_backend", "register_backend"]
