"""The lang stage: hydronet files -> validated Definitions."""
from .library import Library, builtin_library

__all__ = ["Library", "builtin_library"]
