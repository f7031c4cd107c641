"""hydronet: declarative hydraulic networks compiled into fast simulations.

    import hydronet
    model = hydronet.load("circuits/examples/orifice_discharge.yaml")
    compiled = model.compile()
    result = compiled.simulate(t_end=0.2)
    result["chamber.p"], result.t, result.to_dataframe()
"""
from .errors import HydronetError
from .model import CompiledModel, Model, load

from .version import __version__
__all__ = ["load", "Model", "CompiledModel", "HydronetError", "__version__"]
