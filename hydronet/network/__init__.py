"""The network stage: a circuit Definition -> FlatSystem."""
from .flat import FlatEquation, FlatParameter, FlatSystem, FlatVariable, Origin
from .flatten import flatten

__all__ = ["flatten", "FlatSystem", "FlatEquation", "FlatParameter", "FlatVariable", "Origin"]
