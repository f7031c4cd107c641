"""The circuit's fluid functions over a pressure sweep, for Fig. 1 and flow conversion.

A stateless probe circuit (its part written to a temporary folder) has the
circuit's fluid entry as written and evaluates fluid.rho(p) and the tangent
bulk modulus B = fluid.rho(p) * fluid.dp_drho(p) (MixtureOil's
effective_bulk_modulus; rho and dp_drho are the two functions every fluid has,
the continuity equations use them) with p swept geometrically in time from
FLUID_SWEEP's lowest to its highest pressure. So the values are those of the
library's own fluid file and generated code, at the fluid parameter values
given (e.g. a result's). The compiled probe is kept per fluid entry and folder.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import yaml

from .cases import BAR

FLUID_SWEEP = (0.05 * BAR, 400 * BAR, 2001)  # lowest, highest pressure [Pa], points (geometric)

_PROBE = """\
schema_version: 1
component: FluidCurveProbe
doc: >
  Evaluates the circuit fluid's density and tangent bulk modulus along a
  geometric pressure sweep in time (hydronet.plots, Fig. 1).
parameters:
  lowest_pressure: {unit: Pa, default: 5 kPa, min: 1, doc: pressure at time 0}
  highest_pressure: {unit: Pa, default: 400 bar, min: 1, doc: pressure at time duration}
  duration: {unit: s, default: 1, min: 1e-9, doc: time over which the sweep runs}
variables:
  p: {unit: Pa, doc: swept pressure}
  rho: {unit: kg/m^3, doc: fluid.rho(p)}
  bulk_modulus: {unit: Pa, doc: 'tangent bulk modulus rho dp/drho (every fluid has both)'}
equations:
  - p == lowest_pressure * (highest_pressure / lowest_pressure) ** (time / duration)
  - rho == fluid.rho(p)
  - bulk_modulus == fluid.rho(p) * fluid.dp_drho(p)
"""
_probes: dict = {}


def _fluid_spec(circuit):
    from ..lang.source import load_yaml
    return load_yaml(Path(circuit)).get("fluid") or "fluids/Liquid"   # flatten's default


def fluid_type(circuit) -> str:
    """The `fluid:` type of a circuit file (fluids/Liquid when it names none, as flatten does)."""
    spec = _fluid_spec(circuit)
    return str(spec["type"] if isinstance(spec, dict) else spec)


def _probe(circuit: Path):
    """The compiled probe with the circuit's `fluid:` entry as written (type and modifications)."""
    import hydronet
    spec = _fluid_spec(circuit)
    spec = {str(k): v for k, v in spec.items()} if isinstance(spec, dict) else {"type": str(spec)}
    text = yaml.safe_dump(spec, default_flow_style=True, sort_keys=True).strip()
    key = (text, str(circuit.parent))
    if key not in _probes:
        with tempfile.TemporaryDirectory(prefix="hydronet_fluid_probe_") as folder:
            (Path(folder) / "FluidCurveProbe.yaml").write_text(_PROBE)
            (Path(folder) / "fluid_curve.yaml").write_text(
                f"schema_version: 1\ncircuit: fluid_curve\nfluid: {text}\n"
                "components:\n  probe: {type: FluidCurveProbe}\n"
                f"simulation: {{t_end: 1 s, output_interval: {1 / (FLUID_SWEEP[2] - 1)!r} s}}\n")
            _probes[key] = hydronet.load(Path(folder) / "fluid_curve.yaml",
                                         library_paths=[folder, circuit.parent]).compile("scipy")
    return _probes[key]


def fluid_curves(circuit, parameters=None) -> dict:
    """{'p', 'rho', 'bulk_modulus'} arrays (SI) of the fluid of `circuit` over FLUID_SWEEP.

    parameters: {'fluid.name': value} to use, e.g. Result.parameters (names
    of other parts, and fluid parameters computed from others, are ignored);
    the fluid file's defaults and the circuit's modifications otherwise.
    """
    probe = _probe(Path(circuit).resolve())
    free = {name for name, parameter in probe.model.summary.parameters.items()
            if name.startswith("fluid.") and parameter.binding is None}
    params = {name: value for name, value in (parameters or {}).items() if name in free}
    params.update({"probe.lowest_pressure": FLUID_SWEEP[0],
                   "probe.highest_pressure": FLUID_SWEEP[1]})
    result = probe.simulate(params=params)
    return {name: np.asarray(result[f"probe.{name}"]) for name in ("p", "rho", "bulk_modulus")}


def density(circuit, parameters, pressure) -> np.ndarray:
    """fluid.rho at `pressure` [Pa] (array), interpolated linearly in log p on the sweep.

    rho is smooth in log p and the sweep's step is 0.45 % in p, so the
    interpolation error is below 1e-6 relative above 1 bar. Pressures outside
    the sweep take its end values.
    """
    curves = fluid_curves(circuit, parameters)
    return np.interp(np.log(np.maximum(pressure, FLUID_SWEEP[0])), np.log(curves["p"]),
                     curves["rho"])
