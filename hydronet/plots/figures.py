"""The figure functions: each draws one PNG from PlotCase objects and returns its data.

Each takes {case name: PlotCase} and the file path, raises Skip when its cases
or signals are missing, and returns {series label: arrays plotted} (SI
pressures in Pa are shown in bar, angles in deg, flows in L/min).
"""
from __future__ import annotations

import re
import textwrap
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from ..analysis import ripple
from .cases import BAR, LITRE_PER_MINUTE, PlotCase, Skip
from .fluid import density, fluid_curves, fluid_type

SIZE = (10.0, 6.5)                    # inches
DPI = 100
METADATA = {"Software": None}         # no version stamp: same data, same bytes
POINTS_PER_REVOLUTION = 1024
GAS_MASS_FRACTIONS = (0.0, 1e-5, 1e-4, 1e-3)  # the Fig. 1 family beside the circuit's value
VALIDATION, STEP, ACTIVE = re.compile(r"^V\d"), re.compile(r"^S\d"), re.compile(r"^A(\d+)")


def _figure(rows: int, columns: int, title: str):
    figure = Figure(figsize=SIZE, dpi=DPI, layout="constrained")
    figure.suptitle(textwrap.fill(title, 110))
    return figure, figure.subplots(rows, columns, squeeze=False)


def _save(figure, path: Path) -> None:
    figure.savefig(path, format="png", dpi=DPI, metadata=METADATA)


def _one_revolution(case: PlotCase, values) -> tuple:
    """(shaft angle within the revolution [deg], 0 to 360 excluded, values) of the last
    whole revolution, resampled uniformly on theta_sh = omega t."""
    angle, resampled = ripple.resample_on_shaft_angle(
        case.result.t, values, case.shaft_speed, revolutions=1,
        points_per_revolution=POINTS_PER_REVOLUTION)
    degrees = np.degrees(np.mod(angle, 2 * np.pi))
    order = np.argsort(degrees, kind="stable")
    return degrees[order], resampled[order]


def _delivered_flow(case: PlotCase) -> np.ndarray:
    """Q_1M = m_1M / rho(p_1M) [m^3/s], rho from the circuit's fluid at the result's parameters."""
    mass_flow = case.signal("delivery_mass_flow")
    pressure = case.signal("delivery_cavity_pressure")
    if case.circuit is None:
        raise Skip(f"case {case.name} has no circuit file (its fluid gives rho_1M)")
    return mass_flow / density(case.circuit, case.result.parameters, pressure)


def _style(axes, xlabel: str, ylabel: str, legend: bool = True) -> None:
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    axes.grid(True, alpha=0.3)
    if legend:
        axes.legend(loc="best", fontsize="small")


def _revolution_style(axes, ylabel: str, legend: bool = True) -> None:
    axes.margins(y=0.2)   # room for the legend above and below the trace
    axes.set_xlim(0, 360)
    axes.set_xticks(np.arange(0, 361, 45))
    _style(axes, "shaft angle [deg]", ylabel, legend)


def _missing(axes, ylabel: str, reason) -> None:
    """A panel whose signal the result lacks: the reason in place of the curves."""
    axes.text(0.5, 0.5, f"{ylabel}: not drawn,\n{textwrap.fill(str(reason), 60)}",
              ha="center", va="center", transform=axes.transAxes)
    axes.set_axis_off()


def _rpm(case: PlotCase) -> str:
    return f"{case.shaft_speed * 60 / (2 * np.pi):.0f} r/min"


def fluid_figure(cases: dict, path: Path) -> dict:
    """Fig. 1: density and tangent bulk modulus vs pressure of the first case's fluid, at the
    result's fluid parameters, and (for a fluid with a gas mass fraction) the family of
    GAS_MASS_FRACTIONS."""
    case = next((c for _, c in sorted(cases.items()) if c.circuit is not None), None)
    if case is None:
        raise Skip("no case has a circuit file")
    own = {k: v for k, v in case.result.parameters.items() if k.startswith("fluid.")}
    variants = [None]
    if "fluid.gas_mass_fraction" in own:
        variants += [y for y in GAS_MASS_FRACTIONS if y != own["fluid.gas_mass_fraction"]]
    temperature = own.get("fluid.gas_temperature")
    figure, axes = _figure(1, 2, f"Fluid of case {case.name}: {fluid_type(case.circuit)}"
                           + (f", T_G = {temperature:g} K" if temperature else "")
                           + " (seed Fig. 1)")
    data = {}
    for fraction in variants:
        parameters = own if fraction is None else {**own, "fluid.gas_mass_fraction": fraction}
        curves = fluid_curves(case.circuit, parameters)
        y = parameters.get("fluid.gas_mass_fraction")
        label = (f"y = {y:g}" if y is not None else "") + \
            (f" (case {case.name})" if fraction is None else "")
        style = {"linewidth": 2.2, "zorder": 3} if fraction is None else {"linewidth": 1.0}
        axes[0, 0].plot(curves["p"] / BAR, curves["rho"], label=label, **style)
        axes[0, 1].plot(curves["p"] / BAR, curves["bulk_modulus"] / 1e6, label=label, **style)
        data[label] = curves
    for column, ylabel in enumerate(("density rho [kg/m^3]", "tangent bulk modulus B_eff [MPa]")):
        axes[0, column].set_xscale("log")
        _style(axes[0, column], "absolute pressure [bar] (log scale)", ylabel)
    axes[0, 1].set_yscale("log")
    _save(figure, path)
    return data


def delivery_pressure_figure(cases: dict, path: Path) -> dict:
    """Fig. 8: p_d over the last shaft revolution of each ripple-validation case (V1, V2)."""
    chosen = [c for name, c in sorted(cases.items()) if VALIDATION.match(name)]
    if not chosen:
        raise Skip("no ripple-validation case (V1, V2)")
    figure, axes = _figure(1, len(chosen), "Delivery pressure p_d over one shaft revolution: "
                           + ", ".join(f"case {c.name}" for c in chosen) + " (seed Fig. 8)")
    data = {}
    for k, case in enumerate(chosen):
        angle, pressure = _one_revolution(case, case.signal("delivery_pressure") / BAR)
        try:
            _, swash = _one_revolution(case, np.degrees(case.signal("swash_angle")))
            swash_text = f", mean swash angle {swash.mean():.2f} deg"
        except Skip:
            swash_text = ""
        axes[0, k].plot(angle, pressure, label=f"{case.name}: p_d, mean {pressure.mean():.1f} bar")
        axes[0, k].set_title(f"({chr(ord('a') + k)}) {case.name}, {_rpm(case)}{swash_text}",
                             fontsize="medium")
        _revolution_style(axes[0, k], "delivery pressure p_d [bar]")
        data[case.name] = (angle, pressure)
    _save(figure, path)
    return data


def step_response_figure(cases: dict, path: Path) -> dict:
    """Fig. 9: swash angle and p_d against time in the step tests (S1, S2)."""
    chosen = [c for name, c in sorted(cases.items()) if STEP.match(name)]
    if not chosen:
        raise Skip("no step-test case (S1, S2)")
    figure, axes = _figure(3, len(chosen), "Load-valve step tests: "
                           + ", ".join(f"case {c.name}" for c in chosen) + " (seed Fig. 9)")
    data = {}
    for k, case in enumerate(chosen):
        t = case.result.t
        angle = np.degrees(case.signal("swash_angle"))
        pressure = case.signal("delivery_pressure") / BAR
        axes[0, k].plot(t, angle, label=f"{case.name}: swash angle")
        axes[0, k].set_title(f"({chr(ord('a') + k)}) case {case.name}, {_rpm(case)}")
        axes[1, k].plot(t, pressure, color="C1", label=f"{case.name}: p_d")
        _style(axes[0, k], "time [s]", "swash angle [deg]")
        _style(axes[1, k], "time [s]", "p_d [bar]")
        try:
            opening = case.signal("load_valve_opening") * 1e6
            axes[2, k].plot(t, opening, color="C2", label=f"{case.name}: load-valve opening")
            _style(axes[2, k], "time [s]", "Omega_2M [mm^2]")
        except Skip as reason:
            _missing(axes[2, k], "Omega_2M [mm^2]", reason)
            opening = None
        data[case.name] = (t, angle, pressure, opening)
    _save(figure, path)
    return data


def reference_of(cases: dict, name: str) -> PlotCase:
    """The uncontrolled reference of active-control case `name`: A1... -> V1, A2... -> V2."""
    reference = "V" + ACTIVE.match(name).group(1)
    if reference not in cases:
        raise Skip(f"case {name} has no uncontrolled reference case {reference}")
    return cases[reference]


def active_control_figure(cases: dict, name: str, path: Path) -> dict:
    """Figs. 11-16, 19-20: case `name` (active control) against its uncontrolled reference:
    swash angle, delivered flow and p_d over one revolution, order spectrum of p_d."""
    controlled, reference = cases[name], reference_of(cases, name)
    runs = ((reference, "without control"), (controlled, "with control"))
    figure, axes = _figure(2, 2, f"Active control: case {name} against case {reference.name} "
                           f"without control, {_rpm(controlled)} (seed Figs. 11-20)")
    panels = ((axes[0, 0], "swash angle alpha [deg]",
               lambda c: np.degrees(c.signal("swash_angle"))),
              (axes[0, 1], "delivered flow Q_1M [L/min]",
               lambda c: _delivered_flow(c) / LITRE_PER_MINUTE),
              (axes[1, 0], "delivery pressure p_d [bar]",
               lambda c: c.signal("delivery_pressure") / BAR))
    data = {}
    for panel, ylabel, values in panels:
        try:
            traces = [(case, label, *_one_revolution(case, values(case))) for case, label in runs]
        except Skip as reason:   # e.g. a circuit without the pump's delivery orifice
            _missing(panel, ylabel, reason)
            data[f"not drawn: {ylabel}"] = str(reason)
            continue
        for case, label, angle, trace in traces:
            panel.plot(angle, trace, label=f"{case.name}: {label}")
            data[f"{ylabel}, {case.name}"] = (angle, trace)
        _revolution_style(panel, ylabel, legend=False)
    spectrum_axes = axes[1, 1]
    for shift, (case, label) in zip((-0.2, 0.2), runs):
        spectrum = ripple.order_spectrum(case.result.t, case.signal("delivery_pressure") / BAR,
                                         case.shaft_speed, case.revolutions,
                                         max_order=4 * controlled.pistons)
        spectrum_axes.bar(spectrum.orders[1:] + shift, spectrum.amplitude[1:], width=0.4,
                          label=f"{case.name}: {label}")
        data[f"p_d order spectrum, {case.name}"] = (spectrum.orders[1:], spectrum.amplitude[1:])
    pistons = controlled.pistons
    spectrum_axes.set_xticks([h * pistons for h in range(1, 5)],
                             [f"{h * pistons} ({h if h > 1 else ''}f_r)" for h in range(1, 5)])
    _style(spectrum_axes, f"shaft order (last {controlled.revolutions} revolution(s))",
           "p_d amplitude [bar]", legend=False)
    drawn = next(a for a in (axes[0, 0], axes[0, 1], axes[1, 0], spectrum_axes)
                 if a.get_legend_handles_labels()[0])
    figure.legend(*drawn.get_legend_handles_labels(), loc="outside lower center", ncols=2)
    _save(figure, path)
    return data


def swash_oscillation_figure(cases: dict, path: Path) -> dict:
    """Figs. 14, 17, 18: swash angle minus its mean over one revolution, every active-control
    case and the references present."""
    controlled = [name for name in sorted(cases) if ACTIVE.match(name)]
    if not controlled:
        raise Skip("no active-control case (A1 ...)")
    references = sorted({"V" + ACTIVE.match(name).group(1) for name in controlled} & set(cases))
    figure, axes = _figure(1, 1, "Swash angle about its mean over one revolution: "
                           + ", ".join(f"case {n}" for n in references + controlled)
                           + " (seed Figs. 14, 17, 18)")
    data = {}
    for name in references + controlled:
        angle, trace = _one_revolution(cases[name], np.degrees(cases[name].signal("swash_angle")))
        label = f"{name}: " + ("without control" if name in references else "with control")
        axes[0, 0].plot(angle, trace - trace.mean(), label=label)
        data[name] = (angle, trace - trace.mean())
    _revolution_style(axes[0, 0], "swash angle alpha - mean [deg]", legend=False)
    figure.legend(loc="outside lower center", ncols=min(3, len(data)))
    _save(figure, path)
    return data
