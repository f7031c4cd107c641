"""PNG figures of a report's results, analogous to the seed paper's figures.

`write_figures(cases, folder)` writes every figure whose cases are present and
notes the others as skipped (never an error). A case is a `PlotCase`: a name,
a hydronet Result and the shaft window of its report (speed, pistons, whole
revolutions evaluated). Cases are recognised by name, as in PUMP_MODEL.md
section 14: V1, V2 (ripple validation), S1, S2 (step tests), A1, A2 ...
(active control: any name of A and a digit, e.g. A1_real, whose uncontrolled
reference is the V case of the same digit, A1 -> V1).

    fig01_fluid.png                 Fig. 1: density and bulk modulus vs pressure of the
                                    first case's fluid, for several gas mass fractions
    fig08_delivery_pressure.png     Fig. 8: p_d over one shaft revolution, V1 and V2
    fig09_step_response.png         Fig. 9: swash angle, p_d and load-valve opening vs
                                    time, S1 and S2
    fig11-20_<case>.png             Figs. 11-16, 19-20: an active-control case against its
                                    reference: swash angle, delivered flow and p_d over one
                                    revolution, order spectrum of p_d
    fig14-18_swash_oscillation.png  Figs. 14, 17, 18: swash angle minus its mean over one
                                    revolution, every active-control case and reference

The signals read are in plots.cases (SIGNALS); "over one revolution" is the
last whole revolution, resampled on the shaft angle theta_sh = omega t (piston
1 at BDC at t = 0) by hydronet.analysis.ripple, and spectra are taken over the
report's window. Fluid properties are the circuit's own fluid functions,
evaluated by a stateless probe circuit (plots.fluid). Figures are drawn on
matplotlib's Agg canvas (no display) at a fixed size and dpi without the
Software stamp, so the same data and matplotlib version give the same bytes.
"""
from __future__ import annotations

from pathlib import Path

from .cases import SIGNALS, Figures, PlotCase, Skip, signal_names
from .figures import (
    ACTIVE,
    active_control_figure,
    delivery_pressure_figure,
    fluid_figure,
    step_response_figure,
    swash_oscillation_figure,
)
from .fluid import FLUID_SWEEP, density, fluid_curves


def _no_active_control(cases: dict, path: Path) -> dict:
    raise Skip("no active-control case (A1 ...)")


def write_figures(cases, folder) -> Figures:
    """Write every figure the cases allow into `folder`; the others are skipped with a note."""
    cases = {case.name: case for case in cases}
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    jobs = [("fig01_fluid.png", fluid_figure),
            ("fig08_delivery_pressure.png", delivery_pressure_figure),
            ("fig09_step_response.png", step_response_figure)]
    active = [name for name in sorted(cases) if ACTIVE.match(name)]
    jobs += [(f"fig11-20_{name}.png",
              lambda c, p, n=name: active_control_figure(c, n, p)) for name in active]
    if not active:
        jobs.append(("fig11-20_<case>.png", _no_active_control))
    jobs.append(("fig14-18_swash_oscillation.png", swash_oscillation_figure))
    figures = Figures()
    for file_name, draw in jobs:
        try:
            figures.data[file_name] = draw(cases, folder / file_name)
        except Skip as reason:
            figures.skipped.append(f"{file_name}: skipped, {reason}")
        except ValueError as error:   # ripple's checks, e.g. a record shorter than a revolution
            figures.skipped.append(f"{file_name}: skipped, {str(error).splitlines()[0]}")
        else:
            figures.written.append(folder / file_name)
    return figures


__all__ = [
    "FLUID_SWEEP",
    "SIGNALS",
    "Figures",
    "PlotCase",
    "Skip",
    "active_control_figure",
    "delivery_pressure_figure",
    "density",
    "fluid_curves",
    "fluid_figure",
    "signal_names",
    "step_response_figure",
    "swash_oscillation_figure",
    "write_figures",
]
