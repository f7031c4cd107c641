"""Post-processing of simulation results: what users look at."""
from hydronet.analysis.ripple import (
    OrderSpectrum,
    PeriodicSteadyResult,
    RippleMetrics,
    ShaftAngleSamples,
    ShaftWindow,
    SwashAmplitude,
    dominant_frequency,
    order_spectrum,
    periodic_steady,
    reduction,
    resample_on_shaft_angle,
    ripple_metrics,
    shaft_window,
    swash_amplitude,
)

__all__ = [
    "OrderSpectrum",
    "PeriodicSteadyResult",
    "RippleMetrics",
    "ShaftAngleSamples",
    "ShaftWindow",
    "SwashAmplitude",
    "dominant_frequency",
    "order_spectrum",
    "periodic_steady",
    "reduction",
    "resample_on_shaft_angle",
    "ripple_metrics",
    "shaft_window",
    "swash_amplitude",
]
