"""The network stage: instances, arrays, hierarchy names, connection sets.

tests/data/pump_bench.yaml holds testparts/Pump (a composite with a
count array of testparts/Chamber composites and a testparts/Leak composite
one level down) delivering into a relief orifice and a tank.
"""
import textwrap
from pathlib import Path

import pytest
import sympy

import hydronet
from hydronet.errors import NetworkError, SchemaError

DATA = Path(__file__).resolve().parents[1] / "data"
BENCH = DATA / "pump_bench.yaml"


def write(folder, text, name="circuit.yaml"):
    path = folder / name
    path.write_text(textwrap.dedent(text).lstrip())
    return path


@pytest.fixture(scope="module")
def bench():
    return hydronet.load(BENCH).flat


def test_hierarchical_names_of_arrays_inside_composites(bench):
    for k in range(4):
        assert f"pump.piston[{k}].p" in bench.variables            # the Chamber's own variable
        assert f"pump.piston[{k}].volume.p" in bench.variables     # its Volume inside
        assert f"pump.piston[{k}].orifice.b.m_flow" in bench.variables
    assert "pump.piston[4].p" not in bench.variables
    assert "pump.leak.gap.dp" in bench.variables
    # composite ports are not variables: they stand for the inner node
    assert not any(name.startswith("pump.outlet") for name in bench.variables)


def test_array_index_and_count_in_modifications(bench):
    values = bench.parameter_values()
    V_piston = 10e-6  # 10 cm^3 from the circuit
    for k in range(4):
        V = values[sympy.Symbol(f"pump.piston[{k}].V", real=True)]
        assert float(V) == pytest.approx(V_piston * (1 + k / 4), rel=1e-14)
        # the Chamber passes V on to its Volume by expression
        inner = values[sympy.Symbol(f"pump.piston[{k}].volume.V", real=True)]
        assert float(inner) == pytest.approx(V_piston * (1 + k / 4), rel=1e-14)


def test_structural_count_override_changes_the_array():
    flat = hydronet.load(BENCH, {"pump.pistons": 2}).flat
    chambers = sorted(n for n in flat.variables if n.endswith("].p") and ".volume" not in n)
    assert chambers == ["pump.piston[0].p", "pump.piston[1].p"]


def test_nodes_merge_across_levels_into_one_connection_set(bench):
    # delivery (circuit) = pump.manifold = pump.piston[k].exit = pump.leak.entry
    names = ["delivery.p", "pump.manifold.p", "pump.leak.entry.p"] + [
        f"pump.piston[{k}].exit.p" for k in range(4)]
    targets = {bench.node_aliases[name] for name in names}
    assert len(targets) == 1
    leaves = ([f"pump.piston[{k}].orifice.b" for k in range(4)]
              + ["pump.leak.gap.a", "relief.a"])
    through = {sympy.Symbol(f"{leaf}.m_flow", real=True) for leaf in leaves}
    sums = [e for e in bench.equations
            if e.origin.component == "node" and e.residual.free_symbols == through]
    assert len(sums) == 1 and sums[0].residual == sum(through)
    across = [e for e in bench.equations if e.origin.component == "node"
              and e.residual.free_symbols <= {sympy.Symbol(f"{leaf}.p", real=True)
                                              for leaf in leaves}]
    assert len(across) == len(leaves) - 1   # n - 1 equalities for n ports


def test_every_flat_equation_keeps_its_origin(bench):
    for equation in bench.equations:
        assert equation.origin.location.file and equation.origin.location.line
        assert equation.origin.item
    mass_balance = [e for e in bench.equations if e.origin.instance == "pump.piston[2].volume"
                    and e.origin.item == "mass_balance"]
    assert len(mass_balance) == 1
    origin = mass_balance[0].origin
    assert origin.component == "hydraulic/Volume"
    assert origin.location.file.endswith("Volume.yaml") and "der(p)" in origin.text
    own = [e for e in bench.equations if e.origin.instance == "pump.piston[3]"
           and e.origin.component != "node"]
    assert [e.origin.item for e in own] == ["chamber_pressure"]
    assert own[0].origin.location.file.endswith("Chamber.yaml")
    assert own[0].origin.location.line == 22
    node = [e for e in bench.equations if e.origin.item == "node pump.manifold"
            or e.origin.item == "node delivery"]
    assert node and all(e.origin.location.file for e in node)


def test_the_bench_simulates_and_names_resolve():
    compiled = hydronet.load(BENCH).compile()
    result = compiled.simulate(t_end=0.01)
    assert result.success
    # composite variable, its alias inside, and the node name all answer
    assert result["pump.piston[3].p"][0] == pytest.approx(50e5)
    assert (result["pump.piston[3].p"] == result["pump.piston[3].volume.p"]).all()
    assert (result["delivery.p"] == result["pump.manifold.p"]).all()


# ---------------------------------------------------------------- user errors
CHAMBER_TO_TANK = """
schema_version: 1
circuit: test
components:
  chamber: {{type: hydraulic/Volume, V: 1 L}}
  orifice: {{type: hydraulic/LaminarOrifice, G: 1e-11}}
  tank: {{type: hydraulic/PressureSource}}
nodes:
  outlet: [{outlet}]
  drain: [orifice.b, tank.port]
"""


def test_unknown_port_suggests_the_right_one(tmp_path):
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet="chamber.prot, orifice.a"))
    with pytest.raises(NetworkError) as caught:
        hydronet.load(path)
    error = caught.value
    assert error.location.file == str(path) and error.location.line == 8
    assert error.instance == "chamber"
    assert "has no port 'prot'" in str(error) and "Did you mean 'port'" in str(error)


def test_unknown_instance_in_a_node_suggests_the_right_one(tmp_path):
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet="chamber.port, orifise.a"))
    with pytest.raises(SchemaError) as caught:  # found when the circuit file is checked alone
        hydronet.load(path)
    assert caught.value.location.line == 8
    assert "'orifise.a'" in str(caught.value) and "Did you mean 'orifice'" in str(caught.value)


@pytest.mark.parametrize("member, words", [
    ('"chamber[1].port"', "is not an array"),
    ("chamber", "is not a port"),
    ("chamber.port.p", "is not a port reference"),
])
def test_malformed_members_are_network_errors(tmp_path, member, words):
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet=f"{member}, orifice.a"))
    with pytest.raises(NetworkError, match=words) as caught:
        hydronet.load(path)
    assert caught.value.location.line == 8


def test_unconnected_port_names_instance_port_and_the_plug(tmp_path):
    path = write(tmp_path, """
        schema_version: 1
        circuit: test
        components:
          chamber: {type: hydraulic/Volume, V: 1 L}
          orifice: {type: hydraulic/LaminarOrifice, G: 1e-11}
        nodes:
          outlet: [chamber.port, orifice.a]
        """)
    with pytest.raises(NetworkError) as caught:
        hydronet.load(path)
    error = caught.value
    assert error.instance == "orifice" and error.location.line == 5
    assert "port 'b' of 'orifice'" in str(error) and "is not connected" in str(error)
    assert "hydraulic/Plug" in error.fix


def test_unconnected_port_inside_an_array_element_is_named(tmp_path):
    (tmp_path / "parts").mkdir()
    write(tmp_path / "parts", """
        schema_version: 1
        component: Bank
        doc: test composite that forgets its orifices' b ports
        ports: {inlet: hydraulic}
        components:
          orifice: {type: hydraulic/LaminarOrifice, count: 3, G: 1e-11}
        nodes:
          feed: [inlet, "orifice[*].a"]
        """, "Bank.yaml")
    path = write(tmp_path, """
        schema_version: 1
        circuit: test
        components:
          bank: {type: parts/Bank}
          tank: {type: hydraulic/PressureSource}
        nodes:
          n: [bank.inlet, tank.port]
        """)
    with pytest.raises(NetworkError) as caught:
        hydronet.load(path)
    assert caught.value.instance == "bank.orifice[0]"
    assert caught.value.location.file.endswith("Bank.yaml")
    assert "port 'b'" in str(caught.value)


def test_a_plug_closes_a_port_on_purpose(tmp_path):
    path = write(tmp_path, """
        schema_version: 1
        circuit: test
        components:
          chamber: {type: hydraulic/Volume, V: 1 L, p0: 10 bar}
          orifice: {type: hydraulic/LaminarOrifice, G: 1e-11}
          plug: {type: hydraulic/Plug}
        nodes:
          outlet: [chamber.port, orifice.a]
          dead_end: [orifice.b, plug.port]
        simulation: {t_end: 0.01}
        """)
    result = hydronet.load(path).compile().simulate()
    # the closed orifice carries no flow, so the chamber keeps its pressure exactly
    assert (result["chamber.p"] == 10e5).all()
    assert (result["orifice.m_flow"] == 0).all()


def test_domain_mismatch_names_the_node_and_both_domains(tmp_path):
    path = write(tmp_path, """
        schema_version: 1
        circuit: test
        components:
          chamber: {type: hydraulic/Volume, V: 1 L}
          wall: {type: mechanical/translational/Fixed}
        nodes:
          mixed: [chamber.port, wall.flange]
        """)
    with pytest.raises(NetworkError) as caught:
        hydronet.load(path)
    message = str(caught.value)
    assert caught.value.location.line == 7
    assert "node 'mixed'" in message
    assert "chamber.port (hydraulic)" in message and "wall.flange (translational)" in message


def test_index_out_of_range_and_missing_index(tmp_path):
    (tmp_path / "parts").mkdir()
    bank = """
        schema_version: 1
        component: Bank
        doc: test
        ports: {{inlet: hydraulic, outlet: hydraulic}}
        components:
          orifice: {{type: hydraulic/LaminarOrifice, count: 2, G: 1e-11}}
        nodes:
          feed: [inlet, "orifice[*].a"]
          out: [outlet, {member}]
        """
    circuit = write(tmp_path, """
        schema_version: 1
        circuit: test
        components:
          bank: {type: parts/Bank}
          high: {type: hydraulic/PressureSource}
          low: {type: hydraulic/PressureSource}
        nodes:
          a: [bank.inlet, high.port]
          b: [bank.outlet, low.port]
        """)
    for member, words in [('"orifice[2].b"', "outside orifice"), ("orifice.b", "must say which")]:
        write(tmp_path / "parts", bank.format(member=member), "Bank.yaml")
        with pytest.raises(NetworkError, match=words):
            hydronet.load(circuit)
    write(tmp_path / "parts", bank.format(member='"orifice[*].b"'), "Bank.yaml")
    hydronet.load(circuit).compile()


def test_unknown_parameter_and_missing_value_point_at_the_circuit_line(tmp_path):
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet="chamber.port, orifice.a")
                 .replace("V: 1 L", "V: 1 L, p00: 3 bar"))
    with pytest.raises(SchemaError) as caught:
        hydronet.load(path)
    assert caught.value.location.line == 4 and caught.value.instance == "chamber"
    assert "Did you mean 'p0'" in str(caught.value)
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet="chamber.port, orifice.a")
                 .replace("{type: hydraulic/Volume, V: 1 L}", "{type: hydraulic/Volume}"))
    with pytest.raises(SchemaError) as caught:
        hydronet.load(path)
    assert caught.value.location.file == str(path) and caught.value.location.line == 4
    assert "parameter 'V' of hydraulic/Volume has no value" in str(caught.value)


def test_parameter_cycle_is_reported(tmp_path):
    (tmp_path / "parts").mkdir()
    write(tmp_path / "parts", """
        schema_version: 1
        component: Circular
        doc: test
        ports: {port: hydraulic}
        parameters:
          a: {unit: Pa, default: "b * 2", doc: first}
          b: {unit: Pa, default: "a / 2", doc: second}
        equations: ["port.p == a"]
        """, "Circular.yaml")
    path = write(tmp_path, """
        schema_version: 1
        circuit: test
        components:
          part: {type: parts/Circular}
          plug: {type: hydraulic/Plug}
        nodes:
          n: [part.port, plug.port]
        """)
    with pytest.raises(SchemaError, match="in a circle"):
        hydronet.load(path)


@pytest.mark.parametrize("value, error", [
    ('"sin(exp(pi**100))"', SchemaError),   # constant, too big for floats (and for sympy's patience)
    ('"sqrt(-1)"', hydronet.errors.ExpressionError),
])
def test_parameter_values_must_be_finite_real_numbers(tmp_path, value, error):
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet="chamber.port, orifice.a")
                 .replace("V: 1 L", f"V: {value}"))
    with pytest.raises(error) as caught:
        hydronet.load(path)
    assert caught.value.location.line == 4 and caught.value.instance == "chamber"


def test_constant_expressions_are_evaluated_to_numbers(tmp_path):
    path = write(tmp_path, CHAMBER_TO_TANK.format(outlet="chamber.port, orifice.a")
                 .replace("V: 1 L", 'V: "exp(2) * 1e-4"'))
    parameter = hydronet.load(path).flat.parameters["chamber.V"]
    assert parameter.binding is None and parameter.value == pytest.approx(7.389056e-4)
