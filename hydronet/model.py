"""The public API: load a circuit, compile it, simulate it.

    model = hydronet.load("circuits/examples/orifice_discharge.yaml")
    print(model.flat)                      # the flat equations
    compiled = model.compile()
    print(compiled.reduced)                # the reduced system
    print(compiled.source)                 # the generated module
    result = compiled.simulate(t_end=0.2, params={"chamber.V": "1 L"})
"""
from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from . import load_cache
from .cache import load_generated, model_key, store_generated
from .codegen import GeneratedModel, generate
from .errors import AlgebraicLoopError, Location, ParameterError, SimulationError, did_you_mean
from .lang import file_log
from .lang.library import Library, builtin_library
from .network import FlatSystem, flatten
from .network.flat import FlatSummary
from .reduce import ImplicitBlock, ReducedSystem, reduce_system
from .results import Result
from .solve import default_backend, get_backend
from .units import to_si


def load(path, overrides: dict | None = None, library_paths=()) -> Model:
    """Parse, validate and flatten a circuit file.

    overrides: {"instance.parameter": value} applied before flattening (values
    are numbers in SI or quantity text such as "150 bar"); library_paths: extra
    library folders searched before the circuit's folder and HYDRONET_PATH.
    A circuit whose files have not changed since an earlier load is flattened
    only when something asks for its flat system (load_cache.py).
    """
    path = Path(path)
    folders = Library(library_paths, circuit_folder=path.parent).folders
    key = load_cache.entry_key(path, overrides, folders)
    entry = load_cache.lookup(key)
    if entry is not None:
        return Model(path, None, None, cached=entry,
                     reload=functools.partial(_parse_and_flatten, path, overrides, library_paths))
    with file_log.recording() as log:
        library, flat = _parse_and_flatten(path, overrides, library_paths)
    model = Model(path, library, flat)
    load_cache.store(key, load_cache.LoadEntry(log, model.model_key, flat.summary()))
    return model


def _parse_and_flatten(path: Path, overrides, library_paths) -> tuple:
    """(library, flat system) of a circuit file."""
    library = Library(library_paths, circuit_folder=path.parent)
    definition = library.load_file(path, path.stem)
    return library, flatten(definition, library, overrides)


class Model:
    """A parsed, validated and flattened circuit.

    ``flat`` is the flat system; ``summary`` what simulating needs of it (the
    flat system itself, or the load cache's copy, which spares the flattening).
    """

    def __init__(self, path: Path, library: Library | None, flat: FlatSystem | None,
                 cached: load_cache.LoadEntry | None = None, reload=None):
        self.path = path
        self._library = library
        self._flat = flat
        self._cached = cached
        self._reload = reload
        self._model_key = cached.model_key if cached is not None else None

    def _flatten_if_cached(self) -> None:
        if self._flat is None:   # from the load cache: flatten now (the same files)
            self._library, self._flat = self._reload()

    @property
    def flat(self) -> FlatSystem:
        self._flatten_if_cached()
        return self._flat

    @property
    def library(self) -> Library:
        self._flatten_if_cached()
        return self._library

    @property
    def summary(self) -> FlatSummary:
        return self._flat if self._flat is not None else self._cached.summary

    @property
    def model_key(self) -> str:
        """The model cache's key of the flat system (cache.py)."""
        if self._model_key is None:
            self._model_key = model_key(self.flat)
        return self._model_key

    def describe_file(self, file) -> str:
        """A file name for messages and generated code, independent of the machine."""
        if not file:
            return "?"
        file_path = Path(file)
        try:
            return "components/" + file_path.resolve().relative_to(builtin_library()).as_posix()
        except ValueError:
            pass
        try:
            return file_path.resolve().relative_to(self.path.resolve().parent).as_posix()
        except ValueError:
            return file_path.name

    def reduce(self) -> ReducedSystem:
        return reduce_system(self.flat)

    def compile(self, backend: str | None = None) -> CompiledModel:
        """Reduce and generate (or take both from the cache), then load the backend."""
        cached = load_generated(self.model_key, lambda: self.flat)
        if cached is None:
            reduced = self.reduce()
            generated = generate(reduced, self.describe_file)
            store_generated(self.model_key, self.flat, reduced, generated)
        else:
            reduced, generated = cached
        return CompiledModel(self, reduced, generated, backend or default_backend())


class CompiledModel:
    """A reduced, generated and loaded model, ready to simulate many times."""

    def __init__(self, model: Model, reduced: ReducedSystem, generated: GeneratedModel,
                 backend: str):
        self.model = model
        self._reduced = reduced          # or a callable that reads it (the model cache)
        self.generated = generated
        self.backend_name = backend
        self.backend = get_backend(backend)(generated)
        self._parameter_index = {name: k for k, name in enumerate(generated.parameter_names)}

    @property
    def reduced(self) -> ReducedSystem:
        if callable(self._reduced):
            self._reduced = self._reduced()
        return self._reduced

    def _check_outputs(self, outputs) -> None:
        """The circuit's simulation.outputs must name variables the model has."""
        if not outputs:
            return
        known = (set(self.generated.state_names) | set(self.generated.output_names)
                 | set(self.generated.aliases) | set(self.model.summary.node_aliases))
        for name in outputs:
            if name not in known:
                raise ParameterError(f"simulation.outputs names '{name}', which the model does "
                                     "not have." + did_you_mean(name, known),
                                     location=Location(self.model.summary.file),
                                     fix="'hydronet codegen FILE --stage reduced' lists them")

    def _observable_columns(self, observables) -> list[int]:
        """The output columns the names need (states need none), in the given order."""
        if isinstance(observables, str):
            observables = [observables]
        index = {name: k for k, name in enumerate(self.generated.output_names)}
        states = set(self.generated.state_names)
        columns = []
        for name in observables:
            variable = self.model.summary.node_aliases.get(name, name)
            variable = self.generated.aliases.get(variable, (1.0, variable))[1]
            if variable in index:
                if index[variable] not in columns:
                    columns.append(index[variable])
            elif variable not in states:
                raise ParameterError(f"observables names '{name}', which the model does not "
                                     "have." + did_you_mean(name, [*index, *states]),
                                     location=Location("simulate()"),
                                     fix="'hydronet codegen FILE --stage reduced' lists them")
        return columns

    @property
    def source(self) -> str:
        return self.generated.source

    @property
    def state_names(self) -> tuple:
        return self.generated.state_names

    def parameter_vector(self, params: dict | None = None) -> np.ndarray:
        """The full parameter vector with run-time overrides applied and bound
        parameters derived from them."""
        values = np.array(self.generated.parameter_values, dtype=float)
        flat = self.model.summary
        for name, value in (params or {}).items():
            if name not in self._parameter_index:
                raise ParameterError(f"there is no parameter '{name}'."
                                     + did_you_mean(name, self._parameter_index),
                                     location=Location(flat.file),
                                     fix="'hydronet check FILE' lists the parameters")
            parameter = flat.parameters[name]
            if parameter.binding is not None:
                raise ParameterError(
                    f"'{name}' is computed from other parameters ({parameter.binding})",
                    location=parameter.location,
                    fix="set the parameters it is computed from, or pass it as an override "
                        "to hydronet.load() (which makes it free; that recompiles)")
            if parameter.structural:
                raise ParameterError(f"'{name}' changes the structure of the model",
                                     location=parameter.location,
                                     fix="pass it as an override to hydronet.load()")
            number = to_si(value, parameter.unit, location=Location("params"), name=name)
            if not np.isfinite(number):
                raise ParameterError(f"parameter '{name}' must be finite, got {value!r}",
                                     location=Location("params"))
            _check_range(parameter, number)
            values[self._parameter_index[name]] = number
        try:
            self.backend.derived_parameters(values)
        except (ArithmeticError, ValueError) as error:
            # fix: an overflow in a computed parameter escaped as a bare OverflowError
            raise ParameterError(f"a parameter computed from others cannot be evaluated: "
                                 f"{type(error).__name__}: {error}",
                                 location=Location(flat.file),
                                 fix="check the expressions of the computed parameters "
                                     "('hydronet check FILE' lists them) and the values "
                                     "given") from None
        bad = [self.generated.parameter_names[k] for k in np.flatnonzero(~np.isfinite(values))]
        if bad:
            raise ParameterError(f"parameter '{bad[0]}' evaluates to {values[self._parameter_index[bad[0]]]}",
                                 location=flat.parameters[bad[0]].location,
                                 fix="check the expression it is computed from")
        return values

    def simulate(self, t_end=None, rtol=None, atol=None, method=None, params=None,
                 t_start=None, max_step=None, output_interval=None, x0=None,
                 observables=None) -> Result:
        """One run. observables: names of the computed variables the result keeps
        (default: every one; states are always kept). Every one is still computed,
        so a run whose observables cannot be computed fails either way; keeping
        few spares their memory (the seed bench: 377 columns, 90 MB for 0.3 s)
        and the time of writing it."""
        settings = self.model.summary.simulation
        columns = None if observables is None else self._observable_columns(observables)
        t_start = settings.t_start if t_start is None else _seconds(t_start, "t_start")
        t_end = settings.t_end if t_end is None else _seconds(t_end, "t_end")
        rtol = settings.rtol if rtol is None else float(rtol)
        atol = settings.atol if atol is None else float(atol)
        method = method or settings.method
        max_step = settings.max_step if max_step is None else _seconds(max_step, "max_step")
        interval = (settings.output_interval if output_interval is None
                    else _seconds(output_interval, "output_interval"))
        if t_end <= t_start:
            raise ParameterError(f"t_end ({t_end:g} s) must be after t_start ({t_start:g} s)",
                                 location=Location(self.model.summary.file))
        self._check_outputs(settings.outputs)
        p = self.parameter_vector(params)
        x = self.backend.initial_state(p) if x0 is None else np.asarray(x0, dtype=float)
        w = self.backend.initial_work(p)
        output_times = None
        if interval:
            count = int(np.floor((t_end - t_start) / interval + 1e-9)) + 1
            output_times = t_start + interval * np.arange(count)
            # rounding may put the last point a hair beyond t_end (0.6000000000000001),
            # where the solver never gets: it is t_end itself
            output_times[-1] = min(output_times[-1], t_end)
            if output_times[-1] < t_end - 1e-12 * max(1.0, abs(t_end)):
                output_times = np.append(output_times, t_end)
        # Absolute tolerance per state, scaled by its nominal magnitude (1e5 for pressures).
        atol_vector = atol * np.array(self.generated.state_nominals, dtype=float)
        t, X, statistics, failure = self.backend.integrate(
            p, x, w, t_start, t_end, method, rtol, atol_vector, max_step, output_times)
        outputs = self.backend.evaluate_outputs(t, X, p, w, columns)
        if failure is None:  # an observable that failed on the way is a failure too
            failure = getattr(self.backend, "output_failure", None)
        names = self.generated.output_names
        kept = names if columns is None else tuple(names[k] for k in columns)
        result = Result(t=t, states=X, outputs=outputs, state_names=self.generated.state_names,
                        output_names=kept, aliases=self.generated.aliases,
                        node_aliases=self.model.summary.node_aliases,
                        parameters=dict(zip(self.generated.parameter_names, p.tolist())),
                        statistics=statistics, selected=settings.outputs,
                        not_kept=frozenset(names) - frozenset(kept))
        if failure is not None:
            result.status, result.message = "failed", failure[2]
            raise _failure(self, result, failure)
        return result


def _check_range(parameter, value: float) -> None:
    low, high = parameter.minimum, parameter.maximum
    if (low is not None and value < low) or (high is not None and value > high):
        bounds = f"[{'-inf' if low is None else f'{low:g}'}, {'inf' if high is None else f'{high:g}'}]"
        raise ParameterError(f"parameter '{parameter.name}' = {value:g} is outside its range "
                             f"{bounds} [{parameter.unit or '1'}]", location=Location("params"),
                             fix=f"give a value inside the range ({parameter.doc})")


def _seconds(value, name) -> float:
    return to_si(value, "s", location=Location("simulate()"), name=name)


def _failure(compiled: CompiledModel, result: Result, failure) -> SimulationError:
    t_failed, x_failed, message = failure
    names = compiled.generated.state_names
    nominals = np.array(compiled.generated.state_nominals)
    x_failed = np.asarray(x_failed, dtype=float)
    size = np.where(np.isfinite(x_failed), np.abs(x_failed) / nominals, np.inf)
    worst = [(names[k], float(x_failed[k])) for k in np.argsort(-size)[:5]]
    # A nonlinear loop that did not converge: name its residual equation (fix:
    # AlgebraicLoopError existed but was never raised).
    for step in compiled.reduced.steps:
        if not isinstance(step, ImplicitBlock) or step.linear:
            continue
        if f"nonlinear loop in {', '.join(str(t) for t in step.tearing)} did" not in message:
            continue
        origin = step.residuals[0][1]
        return AlgebraicLoopError(
            f"at t = {t_failed:.6g} s: {message.removeprefix('outputs: ')}; the loop's "
            "residual is "
            f"{origin.item}{(' ' + repr(origin.text)) if origin.text else ''} of "
            f"{origin.instance or 'the circuit'}",
            t_reached=float(result.t[-1]), worst_states=worst, partial=result,
            location=origin.location, instance=origin.instance or None,
            fix="the partial result is in error.partial; check that the loop's equations have "
                "a real solution for these parameters, and give its variables start values "
                "near it (they are Newton's first guess)")
    what = (f"the outputs could not be computed at t = {t_failed:.6g} s: "
            f"{message.removeprefix('outputs: ')}" if message.startswith("outputs: ")
            else f"the solver stopped at t = {t_failed:.6g} s: {message}")
    return SimulationError(
        what,
        t_reached=float(result.t[-1]), worst_states=worst, partial=result,
        location=Location(compiled.model.summary.file),
        fix="the partial result is in error.partial; look at the states above, check the "
            "parameters and start values, or try a smaller max_step or another method")
