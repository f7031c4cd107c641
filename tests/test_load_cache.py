"""The load cache (hydronet/load_cache.py): a circuit whose files are unchanged
is not parsed and flattened again, and any change to what the load read (a
part's text, a file that now shadows a part, the overrides) loads afresh."""
import pytest

import hydronet
import hydronet.model as model_module
from hydronet.errors import ParameterError

CIRCUIT = """\
schema_version: 1
circuit: discharge
doc: A chamber discharging through a part of the circuit's own folder.
fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
components:
  chamber: {type: hydraulic/Volume, V: 0.5 L, p0: 100 bar}
  orifice: {type: LocalOrifice}
  tank:    {type: hydraulic/PressureSource, p: 1 bar}
nodes:
  outlet: [chamber.port, orifice.a]
  drain:  [orifice.b, tank.port]
simulation: {t_end: 0.01 s, rtol: 1e-8, atol: 1e-6}
"""

PART = """\
schema_version: 1
component: LocalOrifice
doc: A laminar orifice with its conductance as the default.
extends: hydraulic/PartialTwoPort
parameters:
  G: {unit: m^3/(s*Pa), default: CONDUCTANCE, min: 0, doc: laminar conductance}
equations:
  - {name: laminar_law, eq: "m_flow == fluid.rho(max(a.p, b.p)) * G * dp"}
"""


@pytest.fixture
def circuit(tmp_path, monkeypatch):
    monkeypatch.setenv("HYDRONET_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("HYDRONET_NO_CACHE", raising=False)
    (tmp_path / "LocalOrifice.yaml").write_text(PART.replace("CONDUCTANCE", "1e-11"))
    path = tmp_path / "discharge.yaml"
    path.write_text(CIRCUIT)
    return path


def _no_flattening(monkeypatch):
    def flatten(*args, **kwargs):
        raise AssertionError("the circuit was parsed and flattened again")
    monkeypatch.setattr(model_module, "flatten", flatten)


def test_a_second_load_neither_parses_nor_flattens_and_simulates_the_same(circuit,
                                                                           monkeypatch):
    first = hydronet.load(circuit)
    expected = first.compile(backend="scipy").simulate()
    with monkeypatch.context() as patch:
        _no_flattening(patch)
        second = hydronet.load(circuit)
        result = second.compile(backend="scipy").simulate()
        assert (result["chamber.p"] == expected["chamber.p"]).all()     # the same bits
        with pytest.raises(ParameterError, match="no parameter 'orifice.g'"):
            second.compile(backend="scipy").simulate(params={"orifice.g": 1.0})
    # asked for, the flat system is built, and it is the one a fresh load gives
    assert str(second.flat) == str(first.flat)


def test_an_edited_part_is_loaded_afresh(circuit):
    hydronet.load(circuit).compile(backend="scipy")
    (circuit.parent / "LocalOrifice.yaml").write_text(PART.replace("CONDUCTANCE", "2e-11"))
    model = hydronet.load(circuit)
    assert model.summary.parameters["orifice.G"].value == 2e-11
    compiled = model.compile(backend="scipy")
    index = compiled.generated.parameter_names.index("orifice.G")
    assert compiled.parameter_vector()[index] == 2e-11


def test_a_file_that_now_shadows_a_part_is_loaded_afresh(circuit):
    # the circuit's folder comes before the built-in library: a new
    # hydraulic/Volume.yaml there is the chamber's type from now on
    hydronet.load(circuit)
    shadow = circuit.parent / "hydraulic" / "Volume.yaml"
    shadow.parent.mkdir()
    shadow.write_text("schema_version: 1\ncomponent: Volume\ndoc: [not, a, part]\n")
    with pytest.raises(hydronet.HydronetError, match="Volume.yaml"):
        hydronet.load(circuit)


def test_overrides_are_part_of_the_key_and_a_broken_entry_is_rebuilt(circuit, tmp_path):
    plain = hydronet.load(circuit)
    bigger = hydronet.load(circuit, overrides={"chamber.V": "1 L"})
    assert plain.summary.parameters["chamber.V"].value == pytest.approx(0.5e-3, rel=1e-12)
    assert bigger.summary.parameters["chamber.V"].value == pytest.approx(1e-3, rel=1e-12)
    entries = sorted((tmp_path / "cache" / "loads").glob("*.pickle"))
    assert len(entries) == 2
    for entry in entries:
        entry.write_bytes(b"not a pickle")
    again = hydronet.load(circuit)
    assert again.summary is again.flat          # loaded afresh: the summary is the flat system
    assert again.compile(backend="scipy").simulate().success
