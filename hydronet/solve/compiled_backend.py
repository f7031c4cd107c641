"""The compiled backend: the generated model as machine code, integrated in machine code.

The default backend where numba is installed (``pip install numba``); without
it the backend reports itself unavailable and everything runs on the ``scipy``
reference backend. Select it with ``model.compile(backend="compiled")``,
``--backend compiled`` or ``HYDRONET_BACKEND``.

How the model becomes machine code, first choice first:

* C: the generated Python translated to C (codegen/c.py, statement by
  statement, the same numbers) and built by the system C compiler
  (c_build.py); the kernel calls its functions by address. A build takes
  seconds where numba takes minutes on the pump, and needs no numba
  compilation at all.
* numba: where there is no C compiler (or ``HYDRONET_NO_C`` is set), the text
  has no C translation, or the compiler fails (a warning says so), numba
  compiles the generated Python itself.

What runs:

* the generated functions ``derivatives``, ``jacobian`` and ``outputs``
  (plain scalar code on ``math``, exactly the text of ``compiled.source``)
  become machine code of one C signature, status = f(t, x, p, w, out)
  (compiled_bdf.MODEL_SIGNATURE), handed to the integrator as function
  pointers;
* method ``BDF`` is integrated by `compiled_bdf.integrate`, scipy's BDF
  algorithm with the whole step loop in machine code, the analytic Jacobian
  from the generated code, and (by default) CVODE's Newton convergence test
  (see that module's docstring);
* methods ``Radau`` and ``LSODA`` keep scipy's Python step loop, calling the
  compiled functions (faster than the reference backend, but the step loop
  is still Python);
* outputs are evaluated over the whole trajectory in one compiled loop.

Compilation cache: the C units and the library go to ``<cache>/c/<key>/``;
on the numba path the generated source, with a footer that wraps its
functions in that signature, is written to
``<cache>/numba/<key>/model_<key>.py`` (key: a hash of the source, this
module's and numba's versions) and compiled with numba's on-disk cache next
to it, so a second ``compile()`` of the same circuit, in this process or a
later one, loads machine code instead of compiling. ``<cache>`` is
``$HYDRONET_CACHE_DIR``, else ``$XDG_CACHE_HOME/hydronet``, else
``~/.cache/hydronet``. Parameters are a run-time vector: changing them never
recompiles. The integrator kernel itself is compiled once per machine (numba
caches it beside hydronet or in numba's user cache).
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import tempfile
import threading
import time
import warnings
from pathlib import Path

import numpy as np

from ..cache import cache_folder
from ..codegen.python import GeneratedModel
from ..results import SolverStatistics
from . import c_build
from .registry import register_backend
from .scipy_backend import ScipyBackend

BACKEND_VERSION = "2"
NEWTON_MODES = ("rate_memory", "scipy")

_COMPILED: dict = {}      # cache key -> compiled functions, for this process
_LOCK = threading.Lock()


def numba_available() -> bool:
    """True when numba can be imported (checked without importing it)."""
    try:
        return importlib.util.find_spec("numba") is not None
    except (ImportError, ValueError):  # a broken or blocked installation
        return False


def cache_key(generated: GeneratedModel) -> str:
    import numba

    from . import compiled_bdf
    text = "\n".join([generated.source_hash, BACKEND_VERSION, compiled_bdf.KERNEL_VERSION,
                      numba.__version__, sys.version.split()[0], c_build.translator_digest()])
    return hashlib.sha256(text.encode()).hexdigest()[:24]


class CompiledFunctions:
    """The machine code of one generated model.

    ``kernel``: (derivatives, jacobian, outputs) as the kernel takes them,
    first-class functions of compiled_bdf.MODEL_SIGNATURE; ``derivatives``,
    ``jacobian``, ``outputs``: the same code callable from Python as
    f(t, x, p, w) -> array (scipy's Radau and LSODA, benchmarks, tests).
    """

    def __init__(self, kernel, python_callables, source_file, seconds, from_cache,
                 technology):
        self.kernel = kernel
        self.derivatives, self.jacobian, self.outputs = python_callables
        self.source_file = source_file
        self.seconds = seconds          # wall time of loading + compiling
        self.from_cache = from_cache    # True when the disk cache had all of it
        self.technology = technology    # "C" (the system compiler) or "numba"
        self.library = None             # the loaded C library, kept while these live


def _kernel_footer(generated: GeneratedModel, use_cache: bool) -> str:
    """Text appended to the generated module on the numba path: the generated
    functions as numba functions (numba's disk cache keeps them with the
    module), each wrapped as a C-callable function of the kernel's signature
    (status = f(t, x, p, w, out); 1 when the model raised)."""
    n = len(generated.state_names)
    shapes = {"derivatives": f"{n}", "jacobian": f"({n}, {n})",
              "outputs": f"{len(generated.output_names)}"}
    types = {"derivatives": "float64[::1]", "jacobian": "float64[:, ::1]",
             "outputs": "float64[::1]"}
    lines = ["", "",
             "# " + "-" * 75,
             "# Added by hydronet/solve/compiled_backend.py for numba, not part of the model:",
             "# the functions above compiled by numba, and as C-callable functions of the",
             "# kernel's signature (compiled_bdf.MODEL_SIGNATURE).",
             "import numba as _numba",
             "from hydronet.solve.compiled_bdf import MODEL_SIGNATURE as _SIGNATURE",
             "",
             # error_model "numpy": x / 0.0 is inf, as in the Python text, whose numbers
             # are numpy float64 (read from x and p), not Python floats that would raise
             f"_OPTIONS = {{'error_model': 'numpy', 'cache': {use_cache}}}"]
    for name in ("derivatives", "jacobian", "outputs"):
        lines += [
            (f"{name}_numba = _numba.njit('{types[name]}(float64, float64[::1], float64[::1], "
             f"float64[::1])', nogil=True, **_OPTIONS)({name})"),
            "",
            "",
            "@_numba.cfunc(_SIGNATURE, **_OPTIONS)",
            f"def {name}_for_kernel(t, x_pointer, p_pointer, w_pointer, out_pointer):",
            f"    x = _numba.carray(x_pointer, {n})",
            f"    p = _numba.carray(p_pointer, {len(generated.parameter_values)})",
            f"    w = _numba.carray(w_pointer, {max(generated.work_size, 1)})",
            f"    out = _numba.carray(out_pointer, {shapes[name]})",
            "    try:",
            f"        out[...] = {name}_numba(t, x, p, w)",
            "    except Exception:  # the model raised: the kernel reports where",
            "        return 1",
            "    return 0",
            ""]
    return "\n".join(lines)


def _write_module(folder: Path, key: str, source: str) -> Path | None:
    """The generated source as a file numba can cache against, or None if unwritable."""
    path = folder / f"model_{key}.py"
    try:
        if path.is_file() and path.read_text() == source:
            return path
        folder.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=folder, suffix=".tmp")
        with os.fdopen(handle, "w") as stream:
            stream.write(source)
        os.replace(temporary, path)  # atomic: concurrent sweep workers see a whole file
        return path
    except OSError:
        return None


def _load_module(path: Path, key: str):
    """The generated module, registered in sys.modules (numba's cache finds it there)."""
    name = f"hydronet_compiled_{key}"
    module = sys.modules.get(name)
    if module is not None:
        return module
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    # registered before it runs, as an import does: its footer compiles with numba,
    # which names the module of each function for its cache (unregistered, numba
    # calls it '<dynamic>' and cannot load the cached functions in a later process)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)  # our own generated text, never user input
    except BaseException:
        del sys.modules[name]
        raise
    return module


def _compile(generated: GeneratedModel) -> CompiledFunctions:
    """Compiled functions of a generated model: from this process, the disk
    cache, or a fresh compilation (C first, numba where there is no C)."""
    key = cache_key(generated)
    process_key = (key, c_build.c_compiler() is not None)   # HYDRONET_NO_C may change
    with _LOCK:
        cached = _COMPILED.get(process_key)
        if cached is None:
            started = time.perf_counter()
            cached = _compile_c(generated, key, started) or _compile_numba(generated, key,
                                                                            started)
            _COMPILED[process_key] = cached
        return cached


def _compile_numba(generated: GeneratedModel, key: str, started: float) -> CompiledFunctions:
    """numba compiles the generated Python text itself, cached on disk beside it."""
    folder = cache_folder() / "numba" / key
    path = _write_module(folder, key, generated.source + _kernel_footer(generated, True))
    if path is not None:
        namespace = vars(_load_module(path, key))
    else:  # no writable cache folder: compile in memory
        from ..codegen.module import load_namespace
        text = generated.source + _kernel_footer(generated, False)
        namespace = load_namespace(generated.name, text, generated.source_hash + "-numba")
    names = ("derivatives", "jacobian", "outputs")
    kernel = tuple(namespace[f"{name}_for_kernel"] for name in names)
    python_callables = tuple(namespace[f"{name}_numba"] for name in names)
    hits = sum(bool(f.stats.cache_hits) for f in python_callables)
    return CompiledFunctions(kernel, python_callables, source_file=path,
                             seconds=time.perf_counter() - started,
                             from_cache=path is not None and hits == 3, technology="numba")


def _compile_c(generated: GeneratedModel, key: str, started: float):
    """The model built by the system C compiler (c_build.py), or None when there
    is no compiler, the cache folder is not writable, or the text has no C
    translation (then numba compiles the Python text itself)."""
    folder = cache_folder() / "c" / key
    built_before = (folder / "model.so").exists()
    try:
        library = c_build.build_library(generated.source, len(generated.state_names), folder)
    except OSError:
        return None
    except RuntimeError as error:   # the compiler refused the text: numba takes over
        warnings.warn(f"hydronet: {error}\nThe compiled backend compiles the Python text with "
                      "numba instead (slower to build).", RuntimeWarning, stacklevel=2)
        return None
    if library is None:
        return None
    *kernel, handle = c_build.load_functions(library)
    python_callables = c_build.python_callables(kernel, len(generated.state_names),
                                                len(generated.output_names))
    compiled = CompiledFunctions(tuple(kernel), python_callables,
                                 source_file=folder / "derivatives.c",
                                 seconds=time.perf_counter() - started,
                                 from_cache=built_before, technology="C")
    compiled.library = handle    # keeps the shared library loaded while the functions live
    return compiled


class CompiledBackend(ScipyBackend):
    """numba-compiled generated functions; BDF integrated by the compiled kernel.

    newton: "rate_memory" (default; CVODE's convergence test) or "scipy"
    (scipy's, which reproduces the reference backend's BDF step by step).
    """

    name = "compiled"

    def __init__(self, generated: GeneratedModel, newton: str = "rate_memory"):
        if newton not in NEWTON_MODES:
            raise ValueError(f"newton must be one of {NEWTON_MODES}, got {newton!r}")
        super().__init__(generated)  # the Python functions: parameters, start values, messages
        self.python_derivatives = self.derivatives
        self.python_jacobian = self.jacobian
        self.python_outputs = self.outputs
        from . import compiled_bdf
        self._kernel = compiled_bdf
        self.newton = newton
        self.kernel_settings = {}  # overrides of compiled_bdf.DEFAULT_OPTIONS (experiments)
        self.functions = _compile(generated)
        self.compile_seconds = self.functions.seconds
        self.derivatives = self.functions.derivatives  # used by the scipy-driven methods
        self.jacobian = self.functions.jacobian
        # the sparse LU's static structure, from the generated JACOBIAN_SPARSITY
        self.pattern = compiled_bdf.elimination_pattern(len(generated.state_names),
                                                        generated.jacobian_sparsity)

    def integrate(self, p, x0, w, t_start, t_end, method, rtol, atol, max_step,
                  output_times=None):
        """Returns (t, X, statistics, failure) where failure is None or (t, x, message)."""
        p = np.ascontiguousarray(p, dtype=float)
        if not (isinstance(w, np.ndarray) and w.dtype == np.float64 and w.flags.c_contiguous):
            w = np.ascontiguousarray(w, dtype=float)
        x0 = np.ascontiguousarray(x0, dtype=float)
        if method != "BDF" or x0.size == 0:
            return super().integrate(p, x0, w, t_start, t_end, method, rtol, atol, max_step,
                                     output_times)
        kernel = self._kernel
        atol_vector = np.array(np.broadcast_to(np.asarray(atol, dtype=float), x0.shape))
        grid = (np.empty(0) if output_times is None
                else np.ascontiguousarray(output_times, dtype=float))
        options = (kernel.kernel_options(newton_mode=kernel.NEWTON_SCIPY) if self.newton == "scipy"
                   else kernel.kernel_options(**self.kernel_settings))
        started = time.perf_counter()
        times, states, count, status, counts, t_failed, y_failed = kernel.integrate(
            *self.functions.kernel[:2], float(t_start), x0,
            float(t_end), p, w, float(rtol), atol_vector,
            np.inf if max_step is None else float(max_step), grid, options, *self.pattern)
        statistics = SolverStatistics(method=method)
        statistics.solve_seconds = time.perf_counter() - started
        statistics.rhs_evaluations = int(counts[0])
        statistics.jacobian_evaluations = int(counts[1])
        statistics.lu_decompositions = int(counts[2])
        statistics.steps = int(counts[3])
        statistics.rejected_steps = int(counts[4])
        failure = None
        if status < 0:
            message = kernel.STATUS_MESSAGES[int(status)]
            raised = None
            if status == kernel.MODEL_ERROR or status == kernel.NOT_FINITE or counts[5]:
                # numba gives NaN where Python raises (math domain error): ask the Python
                # text of the model at the failing point, as the reference backend would
                raised = self._model_error_message(t_failed, y_failed, p, w)
            if raised is not None:
                message = raised
            elif status == kernel.MODEL_ERROR:
                message = "the model raised an exception in its compiled code"
            failure = (float(t_failed), np.array(y_failed), message)
        return times[:count].copy(), states[:count].copy(), statistics, failure

    def _model_error_message(self, t, x, p, w) -> str | None:
        """The exception the Python text of the model raises at (t, x), or None."""
        for function in (self.python_derivatives, self.python_jacobian):
            try:
                function(float(t), np.array(x), p, np.array(w))
            except (ArithmeticError, ValueError) as error:
                return f"the model raised {type(error).__name__}: {error}"
        return None

    def evaluate_outputs(self, t, X, p, w, columns=None) -> np.ndarray:
        """The observables (the given columns, default all) at every row, in one
        compiled loop. As the reference backend, the first row where one cannot
        be computed becomes ``self.output_failure`` (t, x, message); numba gives
        NaN where Python raises (math domain error), so a non-finite row is
        checked with the Python text of the model."""
        from . import compiled_bdf
        n_outputs = len(self.generated.output_names)
        every_column = columns is None or np.array_equal(columns, np.arange(n_outputs))
        columns = np.arange(n_outputs) if columns is None else np.asarray(columns, np.int64)
        p = np.ascontiguousarray(p, dtype=float)
        w = np.ascontiguousarray(w, dtype=float)
        t = np.ascontiguousarray(t, dtype=float)
        X = np.ascontiguousarray(X, dtype=float).reshape(len(t), len(self.generated.state_names))
        result = np.empty((len(t), len(columns)))
        first_bad = compiled_bdf.evaluate_rows(self.functions.kernel[2], t, X, p, w, n_outputs,
                                               columns, every_column, result)
        self.output_failure = None
        if first_bad >= 0:
            k = first_bad
            try:
                self.python_outputs(float(t[k]), np.array(X[k]), p, np.array(w))
            except (ArithmeticError, ValueError) as error:
                self.output_failure = (float(t[k]), np.array(X[k], dtype=float),
                                       f"outputs: the model raised {type(error).__name__}: "
                                       f"{error}")
                result[k] = np.nan
        return result


register_backend("compiled", CompiledBackend, available=numba_available)
