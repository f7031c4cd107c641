"""Physical domains and the one sign rule.

Every physical port carries an *across* variable (equal at all ports of a
node) and a *through* variable (summing to zero at a node). The through
variable is positive when it flows INTO the component at that port: a pump
delivering oil has a negative ``m_flow`` at its outlet port.

Signal ports are causal: an ``output`` is computed by its component, an
``input`` is taken from the one output it is connected to.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Domain:
    name: str
    across: str | None
    across_unit: str | None
    through: str | None
    through_unit: str | None
    doc: str

    @property
    def is_signal(self) -> bool:
        return self.across is None


DOMAINS = {
    "hydraulic": Domain("hydraulic", "p", "Pa", "m_flow", "kg/s",
                        "absolute pressure p; mass flow rate m_flow into the component"),
    "translational": Domain("translational", "s", "m", "f", "N",
                            "position s; force f acting on the component at the flange"),
    "rotational": Domain("rotational", "phi", "rad", "tau", "N*m",
                         "angle phi; torque tau acting on the component at the flange"),
    "input": Domain("input", None, None, None, None, "causal signal read by the component"),
    "output": Domain("output", None, None, None, None, "causal signal set by the component"),
}
