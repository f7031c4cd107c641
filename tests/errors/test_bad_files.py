"""Every error class of hydronet/errors.py, triggered by a bad file in
tests/data/bad/, names the right file, line and instance, says what to do,
and survives pickling (sweep workers send errors back across processes)."""
import inspect
import pickle
import warnings
from pathlib import Path

import pytest

import hydronet
from hydronet import errors
from hydronet.errors import (AlgebraicLoopError, ExpressionError, FileFormatError,
                             HighIndexWarning, HydronetError, LibraryError, NetworkError,
                             ParameterError, SchemaError, SimulationError, StructureError,
                             UnitError)

DATA = Path(__file__).resolve().parents[1] / "data"
BAD = DATA / "bad"

# file, error class, stage that raises, (file the location names, line), instance, words
CASES = [
    ("broken_yaml", FileFormatError, "load", ("broken_yaml", 5), None, ["not valid YAML"]),
    ("yaml_alias", FileFormatError, "load", ("yaml_alias", 4), None, ["anchors (&name)"]),
    ("misspelt_key", SchemaError, "load", ("misspelt_key", 3), None,
     ["unknown key 'componets'", "Did you mean 'components'"]),
    ("unknown_parameter", SchemaError, "load", ("unknown_parameter", 4), "chamber",
     ["'p00' is not a parameter of hydraulic/Volume", "Did you mean 'p0'"]),
    ("injection", ExpressionError, "load", ("injection", 8), "orifice",
     ["__import__", "value of 'G'"]),
    ("evil_equation", ExpressionError, "load", ("parts/Evil", 6), "part",
     ["only named functions can be called", "(lambda: 1)()"]),
    ("wrong_unit", UnitError, "load", ("wrong_unit", 4), "chamber",
     ["'V' = '100 bar'", "[mass] / [length] / [time] ** 2", "'m^3' ([length] ** 3)"]),
    ("unknown_type", LibraryError, "load", ("unknown_type", 4), "chamber",
     ["no component 'hydraulic/Volumee'", "Did you mean 'hydraulic/Volume'"]),
    ("unknown_port", NetworkError, "load", ("unknown_port", 7), "chamber",
     ["has no port 'prot'", "Did you mean 'port'"]),
    ("unconnected_port", NetworkError, "load", ("unconnected_port", 5), "orifice",
     ["port 'b' of 'orifice'", "is not connected"]),
    ("domain_mismatch", NetworkError, "load", ("domain_mismatch", 7), None,
     ["node 'mixed'", "chamber.port (hydraulic)", "wall.flange (translational)"]),
    ("unbalanced_part", StructureError, "load", ("parts/Unbalanced", 2), "part",
     ["Unbalanced is not balanced: 1 equations for 2 unknowns"]),
    ("joined_volumes", StructureError, "compile", ("joined_volumes", 7), "second",
     ["first and second are joined directly", "first.p = 1e+06, second.p = 2e+06"]),
    ("singular_loop", StructureError, "compile", ("testparts/DependentEquations", 12), "part",
     ["linearly dependent", "'x + y == 1'"]),
    ("below_minimum", ParameterError, "load", ("below_minimum", 5), "chamber",
     ["'chamber.V' = -0.001 is below its minimum 0"]),
    ("no_real_root", AlgebraicLoopError, "simulate", ("testparts/NoRealRoot", 13), "part",
     ["nonlinear loop in part.y did not converge", "'y * y + c == 0'"]),
    ("sqrt_of_negative", SimulationError, "simulate", ("sqrt_of_negative", None), None,
     ["math domain error", "tank.x = "]),
]


def run(name, stage):
    path = BAD / f"{name}.yaml"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", HighIndexWarning)
        model = hydronet.load(path, library_paths=[DATA])
        compiled = model.compile()
        compiled.simulate()
    raise AssertionError(f"{name}.yaml did not fail at the {stage} stage")


@pytest.mark.parametrize("name, kind, stage, where, instance, words", CASES,
                         ids=[case[0] for case in CASES])
def test_bad_file_gives_a_clear_error(name, kind, stage, where, instance, words):
    with pytest.raises(kind) as caught:
        run(name, stage)
    error = caught.value
    assert type(error) is kind
    file, line = where
    folder = BAD if not file.startswith("testparts/") else DATA
    assert Path(error.location.file) == folder / f"{file}.yaml"
    assert error.location.line == line
    assert error.instance == instance
    message = str(error)
    assert message.startswith(f"{folder / file}.yaml" + (f":{line}" if line else ""))
    if instance:
        assert f"in '{instance}'" in message
    for word in words:
        assert word in message
    assert error.fix, "every user error says what to do"
    again = pickle.loads(pickle.dumps(error))
    assert type(again) is kind and str(again) == message


def test_every_error_class_has_a_bad_file():
    classes = {cls for _, cls in inspect.getmembers(errors, inspect.isclass)
               if issubclass(cls, HydronetError) and cls is not HydronetError}
    assert classes == {case[1] for case in CASES}


def test_errors_are_also_the_matching_builtin():
    assert issubclass(FileFormatError, ValueError) and issubclass(LibraryError, LookupError)
    assert issubclass(ParameterError, KeyError) and issubclass(SimulationError, RuntimeError)
    assert issubclass(AlgebraicLoopError, SimulationError)
    assert issubclass(AlgebraicLoopError, ArithmeticError)


def test_joined_volumes_with_equal_starts_warn_naming_both(tmp_path):
    text = (BAD / "joined_volumes.yaml").read_text().replace("p0: 20 bar", "p0: 10 bar")
    path = tmp_path / "joined_volumes.yaml"
    path.write_text(text)
    with pytest.warns(HighIndexWarning, match="first and second are joined directly"):
        hydronet.load(path).compile()


def test_unknown_backend_is_a_hydronet_error():
    model = hydronet.load(DATA.parents[1] / "circuits/examples/orifice_discharge.yaml")
    with pytest.raises(HydronetError, match="unknown backend 'fortran'"):
        model.compile(backend="fortran")
