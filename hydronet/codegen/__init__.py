"""The codegen stage: ReducedSystem -> GeneratedModel (readable Python source)."""
from .python import GeneratedModel, generate

__all__ = ["GeneratedModel", "generate"]
