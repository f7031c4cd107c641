"""The compiled backend's C path: build the translated model, call it from numba.

The generated Python is translated to C (hydronet/codegen/c.py), compiled
once into a shared library by the system C compiler (``$CC``, else ``cc`` or
``gcc``) and kept in the user cache folder under the model's cache key. The
BDF kernel (compiled_bdf.py) takes the model as three first-class numba
functions of fixed signatures; here each is a few-line numba adapter that
calls the library through ctypes. The adapters are the only numba
compilation per model, so a new circuit costs the C compiler's seconds
instead of numba's minutes (benchmarks/README.md has the figures).
"""
from __future__ import annotations

import ctypes
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from ..codegen.c import FUNCTIONS, Untranslatable, translate

C_FLAGS = ("-O2", "-fPIC", "-fno-math-errno")   # no errno: sqrt and friends inline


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


def adapters(library: Path, state_count: int, output_count: int):
    """(derivatives, jacobian, outputs) as numba functions of the kernel's signatures."""
    import numba

    from .compiled_bdf import JACOBIAN_SIGNATURE, RHS_SIGNATURE
    handle = ctypes.CDLL(str(library))
    functions = []
    for name in FUNCTIONS:
        function = getattr(handle, name)
        function.argtypes = [ctypes.c_double] + [ctypes.c_void_p] * 4
        function.restype = ctypes.c_int
        functions.append(function)
    shapes = {"derivatives": (state_count,), "jacobian": (state_count, state_count),
              "outputs": (output_count,)}
    signatures = {"derivatives": RHS_SIGNATURE, "jacobian": JACOBIAN_SIGNATURE,
                  "outputs": RHS_SIGNATURE}
    derivatives, jacobian, outputs = (
        _adapter(numba, function, shapes[name], signatures[name], name)
        for name, function in zip(FUNCTIONS, functions))
    return derivatives, jacobian, outputs, handle


def _adapter(numba, c_function, shape, signature, name):
    """A numba function of the kernel's signature that calls one C function."""
    address = _address()
    message = f"the model's {name} raised (a nonlinear loop did not converge)"

    @numba.njit(signature, error_model="numpy", nogil=True)
    def call(t, x, p, w):
        out = np.empty(shape)
        if c_function(t, address(x), address(p), address(w), address(out)) != 0:
            raise ArithmeticError(message)
        return out

    return call


_ADDRESS = None


def _address():
    """A numba intrinsic: the data pointer of a contiguous array, as void*."""
    global _ADDRESS
    if _ADDRESS is None:
        from numba import types
        from numba.core import cgutils
        from numba.extending import intrinsic

        @intrinsic
        def address(typingctx, array):
            def codegen(context, builder, signature, arguments):
                view = context.make_array(signature.args[0])(context, builder, arguments[0])
                return builder.bitcast(view.data, cgutils.voidptr_t)
            return types.voidptr(array), codegen

        _ADDRESS = address
    return _ADDRESS
