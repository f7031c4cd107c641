"""Circuit inheritance (`extends: base.yaml` in a circuit file, lang.circuit_extends):
merging instances, nodes, fluid and simulation; errors at the child's line;
locations of merged entries in the file that wrote them; and a child that
overrides one parameter simulates exactly as the base file edited by hand."""
import textwrap
from pathlib import Path

import numpy as np
import pytest

import hydronet
from hydronet.errors import FileFormatError, SchemaError

# A chamber discharging through a laminar orifice (circuits/examples/orifice_discharge.yaml,
# with a second orifice in parallel so that removing one still leaves a valid circuit).
BASE = """
    schema_version: 1
    circuit: base
    doc: base circuit
    fluid: {type: fluids/Liquid, bulk_modulus: 1.6 GPa}
    components:
      chamber: {type: hydraulic/Volume, V: 0.5 L, p0: 100 bar}
      orifice: {type: hydraulic/LaminarOrifice, G: 1e-11 m^3/(s*Pa)}
      bypass: {type: hydraulic/LaminarOrifice, G: 2e-11 m^3/(s*Pa)}
      tank: {type: hydraulic/PressureSource, p: 1 bar}
    nodes:
      outlet: [chamber.port, orifice.a, bypass.a]
      drain: [orifice.b, bypass.b, tank.port]
    simulation: {t_end: 0.05 s, method: BDF, rtol: 1e-8, atol: 1e-6}
    """


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text).lstrip())
    return path


def line_of(path: Path, text: str) -> int:
    """The 1-based line of the first line of `path` that contains `text`."""
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if text in line:
            return number
    raise AssertionError(f"{text!r} not in {path}")


def child(folder: Path, body: str, name: str = "child.yaml", base: str = "base.yaml") -> Path:
    write(folder, base, BASE)
    head = f"schema_version: 1\ncircuit: child\nextends: {base}\n"
    path = folder / name
    path.write_text(head + textwrap.dedent(body).lstrip())
    return path


def parameter(model, name):
    return model.flat.parameters[name]


# ------------------------------------------------------------------------ merging
def test_modification_merges_over_the_base_entry(tmp_path):
    path = child(tmp_path, """
        components:
          chamber: {V: 2 L}
        """)
    model = hydronet.load(path)
    assert parameter(model, "chamber.V").value == pytest.approx(2e-3)      # the child's
    assert parameter(model, "chamber.p0").value == pytest.approx(100e5)    # the base's
    assert parameter(model, "orifice.G").value == pytest.approx(1e-11)
    assert model.flat.name == "child"


def test_same_type_merges_and_null_restores_the_default(tmp_path):
    path = child(tmp_path, """
        components:
          chamber: {type: hydraulic/Volume, p0: null, V: 1 L}
        """)
    model = hydronet.load(path)
    assert parameter(model, "chamber.V").value == pytest.approx(1e-3)
    default = hydronet.load(write(tmp_path, "plain.yaml", BASE.replace(", p0: 100 bar", "")))
    assert parameter(model, "chamber.p0").value == parameter(default, "chamber.p0").value


def test_other_type_replaces_the_instance(tmp_path):
    # a TurbulentOrifice has no G: had the entry been merged, G would be an unknown
    # modification of it
    path = child(tmp_path, """
        components:
          bypass: {type: hydraulic/TurbulentOrifice, area: 1 mm^2}
        """)
    model = hydronet.load(path)
    assert "bypass.area" in model.flat.parameters
    assert "bypass.G" not in model.flat.parameters


def test_new_instance_and_new_node_are_added(tmp_path):
    path = child(tmp_path, """
        components:
          spare: {type: hydraulic/Volume, V: 0.1 L, p0: 50 bar}
          spare_orifice: {type: hydraulic/LaminarOrifice, G: 1e-12 m^3/(s*Pa)}
        nodes:
          spare_line: [spare.port, spare_orifice.a]
          drain: [orifice.b, bypass.b, tank.port, spare_orifice.b]
        """)
    model = hydronet.load(path)
    assert "spare.V" in model.flat.parameters
    result = model.compile().simulate(t_end=0.01)
    # the new volume drains into the tank through the new orifice: p - p_t decays as
    # exp(-t B G / V), tau = 1e-4 / (1.6e9 * 1e-12) = 0.0625 s; within 1e-3 (liquid
    # density nearly constant over 50 bar)
    expected = 1e5 + 49e5 * np.exp(-0.01 / 0.0625)
    assert result["spare.p"][-1] == pytest.approx(expected, rel=1e-3)


def test_null_removes_an_instance_and_a_node_list_replaces(tmp_path):
    path = child(tmp_path, """
        components:
          bypass: null
        nodes:
          outlet: [chamber.port, orifice.a]
          drain: [orifice.b, tank.port]
        """)
    model = hydronet.load(path)
    assert not any(name.startswith("bypass.") for name in model.flat.parameters)


def test_fluid_and_simulation_merge_per_key(tmp_path):
    path = child(tmp_path, """
        fluid: {density: 900}
        simulation: {t_end: 0.01 s}
        """)
    model = hydronet.load(path)
    assert parameter(model, "fluid.density").value == pytest.approx(900)
    assert parameter(model, "fluid.bulk_modulus").value == pytest.approx(1.6e9)   # the base's
    assert model.flat.simulation.t_end == pytest.approx(0.01)
    assert model.flat.simulation.rtol == pytest.approx(1e-8)                       # the base's


def test_a_chain_of_bases_merges_in_order(tmp_path):
    child(tmp_path, "components:\n  chamber: {V: 2 L}\n", name="middle.yaml")
    path = write(tmp_path, "leaf.yaml", """
        schema_version: 1
        circuit: leaf
        extends: middle.yaml
        components:
          chamber: {p0: 50 bar}
        """)
    model = hydronet.load(path)
    assert parameter(model, "chamber.V").value == pytest.approx(2e-3)
    assert parameter(model, "chamber.p0").value == pytest.approx(50e5)


def test_base_in_another_folder_with_a_relative_path(tmp_path):
    write(tmp_path / "cases", "base.yaml", BASE)
    path = write(tmp_path / "variants", "child.yaml", """
        schema_version: 1
        circuit: child
        extends: ../cases/base.yaml
        components:
          chamber: {V: 3 L}
        """)
    assert parameter(hydronet.load(path), "chamber.V").value == pytest.approx(3e-3)


# --------------------------------------------------------------- locations of entries
def test_each_merged_entry_keeps_the_file_and_line_that_wrote_it(tmp_path):
    path = child(tmp_path, """
        components:
          chamber: {V: 2 L}
        """)
    base = tmp_path / "base.yaml"
    model = hydronet.load(path)
    overridden = parameter(model, "chamber.V").location
    inherited = parameter(model, "orifice.G").location
    assert (Path(overridden.file).name, overridden.line) == ("child.yaml",
                                                             line_of(path, "chamber: {V: 2 L}"))
    assert (Path(inherited.file).name, inherited.line) == ("base.yaml", line_of(base, "orifice:"))


# ------------------------------------------------------------------------- errors
def test_removing_an_instance_the_base_does_not_have_names_the_child_line(tmp_path):
    path = child(tmp_path, """
        components:
          bypas: null
        """)
    with pytest.raises(SchemaError) as error:
        hydronet.load(path)
    assert Path(error.value.location.file).name == "child.yaml"
    assert error.value.location.line == line_of(path, "bypas: null")
    assert "bypass" in str(error.value)  # did you mean


def test_a_node_that_still_names_a_removed_instance_is_an_error_at_the_removal(tmp_path):
    path = child(tmp_path, """
        components:
          bypass: null
        """)
    with pytest.raises(SchemaError) as error:
        hydronet.load(path)
    message = str(error.value)
    assert Path(error.value.location.file).name == "child.yaml"
    assert error.value.location.line == line_of(path, "bypass: null")
    assert "outlet" in message and f"base.yaml:{line_of(tmp_path / 'base.yaml', 'outlet:')}" \
        in message


def test_a_modification_of_an_unknown_parameter_points_at_the_child_line(tmp_path):
    path = child(tmp_path, """
        components:
          chamber: {volume: 2 L}
        """)
    with pytest.raises(hydronet.errors.HydronetError) as error:
        hydronet.load(path)
    assert Path(error.value.location.file).name == "child.yaml"
    assert error.value.location.line == line_of(path, "chamber: {volume")


def test_a_new_name_without_type_is_an_error_with_a_suggestion(tmp_path):
    path = child(tmp_path, """
        components:
          chambre: {V: 2 L}
        """)
    with pytest.raises(SchemaError) as error:
        hydronet.load(path)
    assert error.value.location.line == line_of(path, "chambre:")
    assert "'chamber'" in str(error.value)


def test_cycle_is_an_error_naming_the_chain(tmp_path):
    write(tmp_path, "a.yaml", "schema_version: 1\ncircuit: a\nextends: b.yaml\n")
    write(tmp_path, "b.yaml", "schema_version: 1\ncircuit: b\nextends: a.yaml\n")
    with pytest.raises(SchemaError) as error:
        hydronet.load(tmp_path / "a.yaml")
    assert "cycle" in str(error.value) and "a.yaml -> b.yaml -> a.yaml" in str(error.value)
    assert Path(error.value.location.file).name == "b.yaml"
    assert error.value.location.line == 3


def test_missing_base_file_names_the_child_line(tmp_path):
    path = write(tmp_path, "child.yaml", """
        schema_version: 1
        circuit: child
        # the bench
        extends: no_such_base.yaml
        """)
    with pytest.raises(SchemaError) as error:
        hydronet.load(path)
    assert "no_such_base.yaml" in str(error.value) and "does not exist" in str(error.value)
    assert (Path(error.value.location.file).name, error.value.location.line) == ("child.yaml", 4)


def test_a_list_of_bases_is_refused(tmp_path):
    path = child(tmp_path, "")
    path.write_text(path.read_text().replace("extends: base.yaml", "extends: [base.yaml, x.yaml]"))
    with pytest.raises(SchemaError, match="one base circuit, not a list") as error:
        hydronet.load(path)
    assert error.value.location.line == 3


def test_extending_a_component_file_as_a_circuit_is_refused(tmp_path):
    write(tmp_path, "Part.yaml", "schema_version: 1\ncomponent: Part\n")
    path = write(tmp_path, "child.yaml", "schema_version: 1\ncircuit: c\nextends: Part.yaml\n")
    with pytest.raises(SchemaError, match="not a circuit file"):
        hydronet.load(path)


def test_an_error_in_the_base_names_the_base_file(tmp_path):
    path = child(tmp_path, "")
    base = tmp_path / "base.yaml"
    base.write_text(base.read_text().replace("rtol: 1e-8", "rtoll: 1e-8"))
    with pytest.raises(SchemaError) as error:
        hydronet.load(path)
    assert Path(error.value.location.file).name == "base.yaml"


def test_invalid_yaml_in_the_base_names_the_base_file(tmp_path):
    path = child(tmp_path, "")
    (tmp_path / "base.yaml").write_text("schema_version: 1\ncircuit: base\ncomponents: [\n")
    with pytest.raises(FileFormatError) as error:
        hydronet.load(path)
    assert Path(error.value.location.file).name == "base.yaml"


# ------------------------------------------------------------------- same results
def test_a_one_parameter_override_simulates_as_the_base_edited_by_hand(tmp_path):
    """The child changes G of one orifice; the hand-edited copy of the base must give
    the same trajectory to the last bit (same equations, same order), and both follow
    the exponential decay p - p_t = (p0 - p_t) exp(-t B (G1 + G2) / V) of the nearly
    incompressible liquid within 1e-3 of the initial difference."""
    path = child(tmp_path, """
        components:
          orifice: {G: 3e-11 m^3/(s*Pa)}
        """)
    edited = write(tmp_path, "edited.yaml", BASE.replace("G: 1e-11", "G: 3e-11"))
    by_extends = hydronet.load(path).compile().simulate()
    by_hand = hydronet.load(edited).compile().simulate()
    np.testing.assert_array_equal(by_extends.t, by_hand.t)
    np.testing.assert_array_equal(by_extends["chamber.p"], by_hand["chamber.p"])
    # the override took effect: the time constant is V / (B (G1 + G2)) = 0.5e-3 / (1.6e9 * 5e-11)
    tau = 0.5e-3 / (1.6e9 * 5e-11)
    t = by_extends.t
    exact = 1e5 + (100e5 - 1e5) * np.exp(-t / tau)
    assert np.max(np.abs(by_extends["chamber.p"] - exact)) < 1e-3 * 99e5


# ------------------------------------------------------------------ the seed cases
SEED = Path(__file__).resolve().parents[2] / "circuits" / "seed"


def differing_parameters(case: str) -> dict:
    base = hydronet.load(SEED / "V1.yaml").flat.parameters
    child = hydronet.load(SEED / f"{case}.yaml").flat.parameters
    names = set(base) | set(child)
    return {name: (getattr(base.get(name), "value", None), getattr(child.get(name), "value", None))
            for name in sorted(names)
            if getattr(base.get(name), "value", None) != getattr(child.get(name), "value", None)}


def test_seed_case_V2_differs_from_V1_only_where_section_14_says():
    changed = differing_parameters("V2")
    # section 14, V2: 2000 r/min, p_LS 160 bar, Omega_2M 13.3 mm^2; section 10.5 start values
    # at p_ref = 180 bar and 12.8 deg; the flow meter is new (instrumentation)
    assert {name: value for name, (_, value) in changed.items()
            if not name.startswith("delivery_flow_meter.")} == pytest.approx({
                "pump.shaft_speed": 2000 * 2 * np.pi / 60,
                "pump.delivery_start_pressure": 180e5,
                "delivery_hose.p0": 180e5,
                "load_valve_opening.value": 13.3e-6,
                "swash.alpha0": np.radians(12.8),
                "load_sensing_set_point.value": 160e5})


@pytest.mark.parametrize("case, changes", [
    ("S1", {"swash.alpha0": np.radians(6.38)}),
    ("S2", {"swash.alpha0": np.radians(3.36), "pump.shaft_speed": 2000 * 2 * np.pi / 60,
            "pump.delivery_start_pressure": 50e5, "delivery_hose.p0": 50e5,
            "load_sensing_set_point.value": 30e5}),
])
def test_seed_step_cases_differ_from_V1_in_the_load_opening_and_start_values(case, changes):
    changed = differing_parameters(case)
    kept = {name: value for name, (_, value) in changed.items()
            if not name.startswith("load_valve_opening.")}
    assert kept == pytest.approx(changes)
    # the constant opening became a time table (section 14: steps at t0 and t0 + 0.25 s)
    model = hydronet.load(SEED / f"{case}.yaml")
    assert "load_valve_opening.start_time" in model.flat.parameters
    assert "load_valve_opening.value" not in model.flat.parameters
    assert model.flat.simulation.t_end == pytest.approx(0.6)
