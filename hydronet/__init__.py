"""hydronet: declarative hydraulic networks compiled into fast simulations.

    import hydronet
    model = hydronet.load("circuits/examples/orifice_discharge.yaml")
    compiled = model.compile()
    result = compiled.simulate(t_end=0.2)
    result["chamber.p"], result.t, result.to_dataframe()
"""
import os

# sympy memoises its expression operations in LRU caches of 1000 entries (read
# from SYMPY_CACHE_SIZE when sympy is first imported). A pump's reduction and
# Jacobian revisit far more: with 100000 the seed bench's codegen takes 3.1 s
# instead of 3.6 s, with the same generated text on every circuit. A value the
# user set, or a sympy imported before hydronet, is left as it is.
os.environ.setdefault("SYMPY_CACHE_SIZE", "100000")

from .errors import HydronetError
from .model import CompiledModel, Model, load
from .version import __version__

__all__ = ["load", "Model", "CompiledModel", "HydronetError", "__version__"]
