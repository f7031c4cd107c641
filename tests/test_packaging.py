"""The built-in library ships with a regular (non-editable) install.

Builds a wheel of this checkout, installs it into a fresh virtual
environment (reusing this interpreter's dependencies), and simulates an
example circuit from outside the checkout with it.
"""
import os
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    folder = tmp_path_factory.mktemp("wheel")
    completed = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q",
                                "-w", str(folder), str(ROOT)], capture_output=True, text=True,
                               timeout=600)
    if completed.returncode != 0:
        pytest.fail(f"pip wheel failed:\n{completed.stderr[-2000:]}")
    (built,) = folder.glob("hydronet-*.whl")
    return built


def test_wheel_holds_every_subpackage_and_the_library(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for init in sorted((ROOT / "hydronet").rglob("__init__.py")):
        relative = init.relative_to(ROOT).as_posix()
        assert relative in names, f"{relative} is missing from the wheel: list its package " \
                                  "in pyproject.toml [tool.setuptools] packages"
    for part in sorted((ROOT / "components").rglob("*.yaml")):
        relative = "hydronet/builtin_components/" + part.relative_to(ROOT / "components").as_posix()
        assert relative in names, f"{relative} is missing from the wheel"


def test_installed_wheel_finds_the_builtin_library(wheel, tmp_path):
    environment = tmp_path / "env"
    venv.EnvBuilder(system_site_packages=True, with_pip=False).create(environment)
    python = environment / "bin" / "python"
    install = subprocess.run([str(python), "-m", "pip", "install", "--no-deps", "-q",
                              "--force-reinstall", str(wheel)], capture_output=True, text=True,
                             timeout=600)
    assert install.returncode == 0, install.stderr[-2000:]
    circuit = tmp_path / "drain.yaml"
    circuit.write_text((ROOT / "circuits/examples/orifice_discharge.yaml").read_text())
    script = (
        "import hydronet, sys\n"
        "from hydronet.lang.library import builtin_library\n"
        "assert 'env' in hydronet.__file__, hydronet.__file__\n"
        "print(builtin_library())\n"
        f"result = hydronet.load({str(circuit)!r}).compile().simulate(t_end=0.01)\n"
        "print(result.final('chamber.p'))\n")
    clean = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    completed = subprocess.run([str(python), "-c", script], capture_output=True, text=True,
                               cwd=tmp_path, timeout=600, env=clean)
    assert completed.returncode == 0, completed.stderr[-3000:]
    library_folder, final_pressure = completed.stdout.split()
    assert "site-packages" in library_folder and "builtin_components" in library_folder
    # p(t) = p_tank + (p0 - p_tank) exp(-t B G / V), see tests/physics: 7.289e6 Pa at 10 ms
    exact = 1e5 + (1e7 - 1e5) * __import__("math").exp(-0.01 * 1.6e9 * 1e-11 / 0.5e-3)
    assert abs(float(final_pressure) - exact) / exact < 1e-4
