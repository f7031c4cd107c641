"""The lang stage: reading YAML with its lines, the file grammar, and the
checks a component file can fail on its own (names, balance, extends)."""
import textwrap

import pytest

from hydronet.errors import FileFormatError, LibraryError, SchemaError, StructureError
from hydronet.lang.library import Library
from hydronet.lang.schema import parse_file_spec
from hydronet.lang.source import load_yaml, load_yaml_text


def write(folder, relative, text):
    path = folder / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text).lstrip())
    return path


# ------------------------------------------------------------------- source lines
def test_every_key_and_list_item_keeps_its_line(tmp_path):
    path = write(tmp_path, "Thing.yaml", """
        schema_version: 1
        component: Thing
        parameters:
          V: {unit: m^3, doc: volume}

          p0:
            unit: Pa
        equations:
          - "a == b"
          - {name: second, eq: "c == d"}
        """)
    data = load_yaml(path)
    assert data.location("component").line == 2
    assert data.location("parameters").line == 3
    assert data["parameters"].location("V").line == 4
    assert data["parameters"].location("p0").line == 6
    assert data["parameters"]["p0"].location("unit").line == 7
    assert data["equations"].line_of(0) == 9
    assert data["equations"][1].location().line == 10
    assert data.location().file == str(path)


@pytest.mark.parametrize("text, line, words", [
    ("a: 1\nb: &anchor 2\nc: *anchor\n", 2, "anchors"),       # billion-laughs building block
    ("a: 1\na: 2\n", 2, "appears twice"),
    ("a: 1\nb: [1, 2\n", 3, "not valid YAML"),
    ("a:\n  - 1\n - 2\n", 3, "not valid YAML"),
    ("- just\n- a list\n", 1, "must be a YAML mapping"),
    ("? [1, 2]\n: 3\n", 1, "keys must be names"),
])
def test_bad_yaml_is_refused_with_its_line(text, line, words):
    with pytest.raises(FileFormatError) as caught:
        load_yaml_text(text, "circuit.yaml")
    assert caught.value.location.file == "circuit.yaml"
    assert caught.value.location.line == line
    assert words in str(caught.value)


def test_numbers_follow_yaml_1_2_and_other_types_stay_text():
    data = load_yaml_text("when: 2024-01-01\nratio: 1:30\nG: 2e-7\nV: 1.5\nn: 3\n"
                          "octal: 012\nflag: true\n", "x.yaml")
    assert data["when"] == "2024-01-01"      # no timestamps
    assert data["ratio"] == "1:30"           # not YAML 1.1's base-60 integer 90
    assert data["G"] == 2e-7 and isinstance(data["G"], float)   # YAML 1.1 left this as text
    assert data["V"] == 1.5 and data["n"] == 3 and data["octal"] == "012"
    assert data["flag"] is True


def test_oversized_and_non_utf8_files_are_refused(tmp_path):
    big = tmp_path / "big.yaml"
    big.write_text("a: " + "x" * 1_100_000 + "\n")
    with pytest.raises(FileFormatError, match="larger than"):
        load_yaml(big)
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("doc: caf\xe9\n".encode("latin-1"))
    with pytest.raises(FileFormatError, match="UTF-8"):
        load_yaml(latin)
    with pytest.raises(FileFormatError, match="does not exist"):
        load_yaml(tmp_path / "missing.yaml")


def test_deeply_nested_yaml_is_refused_not_crashing():
    text = "a: " + "[" * 5000 + "]" * 5000 + "\n"
    with pytest.raises(FileFormatError):
        load_yaml_text(text, "deep.yaml")


# ------------------------------------------------------------------------ schema
def spec_error(text):
    with pytest.raises(SchemaError) as caught:
        parse_file_spec(load_yaml_text(textwrap.dedent(text).lstrip(), "Part.yaml"))
    return caught.value


def test_schema_version_is_required_and_checked():
    error = spec_error("component: Part\n")
    assert "schema_version" in str(error) and error.location.line == 1
    error = spec_error("schema_version: 2\ncomponent: Part\n")
    assert "schema_version 2 is not supported" in str(error)


def test_unknown_top_level_key_suggests_the_right_one():
    error = spec_error("""
        schema_version: 1
        component: Part
        paramters: {}
        """)
    assert error.location.line == 3
    assert "unknown key 'paramters'" in str(error) and "Did you mean 'parameters'" in str(error)


def test_unknown_key_inside_a_parameter_names_its_line():
    error = spec_error("""
        schema_version: 1
        component: Part
        parameters:
          V: {unit: m^3, doc: volume}
          p0: {unit: Pa, defualt: 1 bar}
        """)
    assert error.location.line == 5
    assert "parameters.p0" in str(error) and "defualt" in str(error)


def test_wrong_type_and_unknown_method_are_schema_errors():
    error = spec_error("""
        schema_version: 1
        component: Part
        parameters:
          V: {unit: m^3, min: small}
        """)
    assert error.location.line == 4 and "parameters.V.min" in str(error)
    error = spec_error("""
        schema_version: 1
        circuit: c
        simulation: {t_end: 1, method: Euler}
        """)
    assert "simulation.method" in str(error) and error.location.line == 3


# ------------------------------------------------------------ definitions alone
def library_with(tmp_path, files):
    for relative, text in files.items():
        write(tmp_path, relative, text)
    return Library([tmp_path])


def test_file_name_must_match_the_component_name(tmp_path):
    library = library_with(tmp_path, {"parts/Valve.yaml": """
        schema_version: 1
        component: Vlave
        doc: misspelt
        """})
    with pytest.raises(SchemaError) as caught:
        library.definition("parts/Valve")
    assert caught.value.location.line == 2 and "Valve.yaml" in str(caught.value)


def test_equation_with_an_unknown_name_suggests_the_declared_one(tmp_path):
    library = library_with(tmp_path, {"parts/Tank.yaml": """
        schema_version: 1
        component: Tank
        doc: test
        ports: {port: hydraulic}
        parameters:
          pressure: {unit: Pa, doc: held pressure}
        equations:
          - {name: held, eq: "port.p == presure"}
          - {name: free, eq: "port.m_flow == port.m_flow"}
        """})
    with pytest.raises(SchemaError) as caught:
        library.definition("parts/Tank")
    error = caught.value
    assert error.location.file.endswith("Tank.yaml") and error.location.line == 8
    assert "'presure'" in str(error) and "Did you mean 'pressure'" in str(error)


@pytest.mark.parametrize("equations, counted", [
    (['port.p == p_set'], "1 equations for 2 unknowns"),
    (['port.p == p_set', 'x == 1', 'x == 2'], "3 equations for 2 unknowns"),
])
def test_local_balance_counts_variables_and_ports(tmp_path, equations, counted):
    listed = "\n".join(f"  - \"{e}\"" for e in equations)
    library = library_with(tmp_path, {"parts/Unbalanced.yaml": f"""
schema_version: 1
component: Unbalanced
doc: test
ports: {{port: hydraulic}}
parameters:
  p_set: {{unit: Pa, doc: pressure}}
variables:
  x: {{unit: 1, doc: helper}}
equations:
{listed}
"""})
    with pytest.raises(StructureError) as caught:
        library.definition("parts/Unbalanced")
    assert counted in str(caught.value)
    assert "1 variables + 0 signal outputs + 1 physical ports" in str(caught.value)
    assert caught.value.location.file.endswith("Unbalanced.yaml")


def test_extends_merges_the_partial_and_rejects_non_partials_and_cycles(tmp_path):
    library = library_with(tmp_path, {
        "parts/Base.yaml": """
            schema_version: 1
            component: Base
            partial: true
            doc: base
            ports: {port: hydraulic}
            """,
        "parts/Closed.yaml": """
            schema_version: 1
            component: Closed
            doc: closes its port
            extends: parts/Base
            equations: ["port.m_flow == 0"]
            """,
        "parts/Child.yaml": """
            schema_version: 1
            component: Child
            doc: extends a full part
            extends: parts/Closed
            """,
        "parts/Loop.yaml": """
            schema_version: 1
            component: Loop
            partial: true
            doc: extends itself
            extends: parts/Loop
            """,
    })
    closed = library.definition("parts/Closed")
    assert list(closed.ports) == ["port"] and len(closed.equations) == 1
    with pytest.raises(SchemaError, match="is not a partial"):
        library.definition("parts/Child")
    with pytest.raises(SchemaError, match="cycle"):
        library.definition("parts/Loop")


@pytest.mark.parametrize("name", ["time", "der", "index", "_hidden", "2fast"])
def test_reserved_or_malformed_names_are_refused(tmp_path, name):
    library = library_with(tmp_path, {"parts/Named.yaml": f"""
        schema_version: 1
        component: Named
        doc: test
        variables:
          '{name}': {{unit: 1}}
        equations: ["1 == 1"]
        """})
    with pytest.raises(SchemaError, match="cannot be the name"):
        library.definition("parts/Named")


def test_unknown_type_suggests_close_names_and_lists_the_search_path(tmp_path):
    library = Library([tmp_path])
    with pytest.raises(LibraryError) as caught:
        library.definition("hydraulic/Volumee")
    assert "Did you mean 'hydraulic/Volume'" in str(caught.value)
    assert str(tmp_path) in str(caught.value)
    with pytest.raises(LibraryError, match="not a component type name"):
        library.definition("../../etc/passwd")
