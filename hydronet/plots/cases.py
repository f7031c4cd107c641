"""What the figures read of a case: its result, shaft window and signal names.

Signals are looked up by role, the first name present in the result winning
(PUMP_MODEL.md section 14 names; the seed circuits' node names first):
p_d = delivery.p (the hose, p_2M), swash angle = swash_plate.phi, the delivered
mass flow m_1M = pump.delivery_passage.m_flow (outlet orifice Omega_1M, positive
out of the pump), the delivery-cavity pressure p_1M = pump.delivery_cavity.p and
the load-valve opening Omega_2M = load_opening (m^2, the step tests' input).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

BAR = 1e5                       # Pa
LITRE_PER_MINUTE = 1e-3 / 60    # m^3/s
SIGNALS = {"delivery_pressure": ("delivery.p", "delivery_hose.p"),
           "swash_angle": ("swash_plate.phi", "swash.plate.phi"),
           "delivery_mass_flow": ("pump.delivery_passage.m_flow",),
           "delivery_cavity_pressure": ("pump.delivery_cavity.p",),
           "load_valve_opening": ("load_opening", "load_valve.area")}


class Skip(Exception):
    """A figure cannot be drawn (its cases or signals are missing); the reason is noted."""


@dataclass
class PlotCase:
    """One simulated case of a report, with what the figures need to read it."""

    name: str
    result: object               # hydronet.results.Result (values SI)
    shaft_speed: float           # rad/s
    pistons: int
    revolutions: int = 2         # whole revolutions of the report window (spectra)
    circuit: Path | None = None  # circuit file (its fluid: Fig. 1 and the delivered flow)
    doc: str = ""

    def signal(self, role: str) -> np.ndarray:
        """The values (SI) of a role of SIGNALS; Skip when the result has none of its names."""
        for name in SIGNALS[role]:
            if name in self.result:
                return np.asarray(self.result[name], dtype=float)
        raise Skip(f"case {self.name} has none of {', '.join(SIGNALS[role])}")


@dataclass
class Figures:
    """What write_figures did: files written, figures skipped (with why), plotted data."""

    written: list = field(default_factory=list)
    skipped: list = field(default_factory=list)
    data: dict = field(default_factory=dict)   # file name -> {series label: arrays plotted}


def signal_names(result) -> list:
    """The names of `result` that the figures read, the first present of each role of
    SIGNALS (what to keep of a large result)."""
    found = (next((name for name in names if name in result), None) for names in SIGNALS.values())
    return [name for name in found if name is not None]
