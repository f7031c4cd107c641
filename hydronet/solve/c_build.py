"""The compiled backend's C path: build the translated model, call it from numba.

The generated Python is translated to C (hydronet/codegen/c.py), compiled
once into a shared library by the system C compiler (``$CC``, else ``cc`` or
``gcc``) and kept in the user cache folder under the model's cache key. The
BDF kernel (compiled_bdf.py) takes the model as three C function pointers
of one signature (`CFunction`), so a new circuit costs the C compiler's
seconds and no numba compilation at all (benchmarks/README.md has the
figures).
"""
from __future__ import annotations

import ctypes
import functools
import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from ..codegen.c import FUNCTIONS, Untranslatable, translate

# no errno: sqrt and friends inline; no contraction into fused multiply-adds, which
# some targets would do by default and which would round differently from Python
C_FLAGS = ("-O2", "-fPIC", "-fno-math-errno", "-ffp-contract=off")


@functools.cache
def translator_digest() -> str:
    """Hash of the C translator and the compiler flags: part of the cache key, so
    that a changed translation never runs a library built by an older one."""
    from ..codegen import c
    text = Path(c.__file__).read_text() + " ".join(C_FLAGS)
    return hashlib.sha256(text.encode()).hexdigest()


def c_compiler() -> str | None:
    """The C compiler to use, or None (then the backend uses numba alone)."""
    if os.environ.get("HYDRONET_NO_C"):
        return None
    explicit = os.environ.get("CC")
    if explicit:
        return shutil.which(explicit)
    return shutil.which("cc") or shutil.which("gcc")


def build_library(source: str, state_count: int, folder: Path) -> Path | None:
    """The shared library of a generated model (built, or found from an earlier
    build); None when the model's text has no C translation or there is no
    compiler. A failed compilation raises RuntimeError with the compiler's words."""
    compiler = c_compiler()
    if compiler is None:
        return None
    library = folder / "model.so"
    if library.exists():
        return library
    try:
        units = translate(source, state_count)
    except Untranslatable:
        return None
    folder.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=folder) as scratch:
        # one translation unit per function, compiled side by side (all cores), then linked
        jobs = []
        for name, text in units.items():
            (folder / f"{name}.c").write_text(text)
            command = [compiler, *C_FLAGS, "-c", "-o", str(Path(scratch) / f"{name}.o"),
                       str(folder / f"{name}.c")]
            jobs.append((name, subprocess.Popen(command, stdout=subprocess.PIPE,
                                                stderr=subprocess.PIPE, text=True)))
        for name, job in jobs:
            _, errors = job.communicate()
            if job.returncode != 0:
                raise RuntimeError(f"{compiler} could not compile {folder / (name + '.c')}:\n"
                                   f"{errors[-2000:]}")
        built = Path(scratch) / "model.so"
        objects = [str(Path(scratch) / f"{name}.o") for name in units]
        done = subprocess.run([compiler, "-shared", "-o", str(built), *objects, "-lm"],
                              capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{compiler} could not link {folder}:\n{done.stderr[-2000:]}")
        os.replace(built, library)   # atomic: a concurrent build never sees half a file
    return library


def load_functions(library: Path):
    """(derivatives, jacobian, outputs, handle): the library's functions as
    first-class numba functions of compiled_bdf.MODEL_SIGNATURE, and the
    loaded library (keep it while they live)."""
    handle = ctypes.CDLL(str(library))
    functions = []
    for name in FUNCTIONS:
        function = getattr(handle, name)
        function.argtypes = [ctypes.c_double] + [ctypes.c_void_p] * 4
        function.restype = ctypes.c_int
        functions.append(_c_function_type()(function, name))
    return (*functions, handle)


def python_callables(functions, state_count: int, output_count: int) -> tuple:
    """(derivatives, jacobian, outputs) of `load_functions` as f(t, x, p, w) -> array."""
    shapes = ((state_count,), (state_count, state_count), (output_count,))
    return tuple(_python_callable(function, shape) for function, shape in zip(functions, shapes))


def _python_callable(function, shape: tuple):
    """A C function as f(t, x, p, w) -> array, for callers in Python (scipy's
    Radau and LSODA, tests); ``w`` is updated in place, as by the Python text."""
    message = f"the model's {function.name} raised (a nonlinear loop did not converge)"
    c_function = function.function

    def call(t, x, p, w):
        x = np.ascontiguousarray(x, dtype=float)
        p = np.ascontiguousarray(p, dtype=float)
        if not (w.dtype == np.float64 and w.flags.c_contiguous):
            raise TypeError("w must be a contiguous float64 array (it is written in place)")
        out = np.empty(shape)
        if c_function(float(t), x.ctypes.data, p.ctypes.data, w.ctypes.data,
                      out.ctypes.data) != 0:
            raise ArithmeticError(message)
        return out

    call.__name__ = function.name
    return call


@functools.cache
def _c_function_type():
    """The class `CFunction`, made on first use: numba is imported only here."""
    from numba.core.types import WrapperAddressProtocol

    from .compiled_bdf import MODEL_SIGNATURE

    class CFunction(WrapperAddressProtocol):
        """One C function of the library, as the kernel takes it: numba calls the
        address directly, so the kernel, compiled once per machine, needs no
        per-model compilation."""

        def __init__(self, function, name: str):
            self.function = function    # keeps the ctypes object, and its library, alive
            self.name = name
            self.address = ctypes.cast(function, ctypes.c_void_p).value

        def __wrapper_address__(self) -> int:
            return self.address

        def signature(self):
            return MODEL_SIGNATURE

    return CFunction
