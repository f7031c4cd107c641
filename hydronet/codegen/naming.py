"""Python identifiers for hierarchical names, unique and readable.

``pump.piston[3].p`` becomes ``pump_piston3_p``; ``der(chamber.p)`` becomes
``der_chamber_p``. Names are handed out in a deterministic order, and a clash
gets a numbered suffix, so the same model always gets the same identifiers.
"""
from __future__ import annotations

import keyword
import re

RESERVED = {"math", "np", "t", "x", "p", "w", "dx", "jac", "y", "step", "residual",
            "slope", "iteration", "i", "float", "min", "max", "abs", "range"}


def _base(name: str) -> str:
    text = name
    if text.startswith("der(") and text.endswith(")"):
        text = "der_" + text[4:-1]
    if text.startswith("d(") and ")/d(" in text:
        numerator, denominator = text[2:-1].split(")/d(")
        text = f"d_{_base(numerator)}__d_{_base(denominator)}"
    text = re.sub(r"\[(\d+)\]", r"\1", text)
    text = re.sub(r"[^0-9A-Za-z_]", "_", text)
    text = re.sub(r"_+", "_", text).strip("_") or "v"
    if text[0].isdigit():
        text = "v_" + text
    if keyword.iskeyword(text) or text in RESERVED:
        text = "v_" + text
    return text


class Namer:
    def __init__(self):
        self.by_name: dict[str, str] = {}
        self.taken: set[str] = set(RESERVED)

    def __call__(self, name: str, suffix: str = "") -> str:
        """The identifier of a name; with a suffix, of something derived from it
        (``pump.piston[i].p`` and "elements" give ``pump_piston_i_p_elements``)."""
        key = f"{name}\0{suffix}" if suffix else name
        if key in self.by_name:
            return self.by_name[key]
        base = _base(name) + (f"_{suffix}" if suffix else "")
        candidate, k = base, 2
        while candidate in self.taken:
            candidate = f"{base}_{k}"
            k += 1
        self.taken.add(candidate)
        self.by_name[key] = candidate
        return candidate
