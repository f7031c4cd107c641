"""Parameter studies: one compiled model, many parameter sets, all cores.

    from hydronet.sweep import grid, sweep
    runs = sweep("circuits/examples/orifice_discharge.yaml",
                 grid({"orifice.G": [1e-11, 2e-11], "tank.p": ["1 bar", "5 bar"]}),
                 t_end=0.1, outputs=["chamber.p"])
    runs[0].parameters, runs[0].values["chamber.p"], runs[0].error

The circuit is compiled once per worker process (the second and later
compiles come from the model cache) and every case only changes the run-time
parameter vector, so nothing is regenerated between runs. A case that fails
keeps its error (errors pickle) and the others go on. Workers are processes,
not threads: the scipy backend's step loop holds the GIL.

A `statistic` (a top-level function of a Result, so that it pickles) turns each
run into what the study needs — a ripple figure, a final value — so that whole
trajectories need not travel back between processes.
"""
from __future__ import annotations

import itertools
import os
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from .errors import HydronetError


@dataclass
class SweepRun:
    index: int
    parameters: dict
    t: np.ndarray | None = None
    values: dict = field(default_factory=dict)     # output name -> array over t
    statistic: object = None                        # what `statistic(result)` returned
    error: HydronetError | None = None

    @property
    def success(self) -> bool:
        return self.error is None


def grid(axes: dict) -> list[dict]:
    """Every combination of the values of each parameter (the last varies fastest)."""
    names = list(axes)
    return [dict(zip(names, values)) for values in itertools.product(*(axes[n] for n in names))]


_WORKER: dict = {}


def _start_worker(path, overrides, library_paths, backend) -> None:
    from .model import load
    _WORKER["compiled"] = load(path, overrides, library_paths).compile(backend=backend)


def _run_case(index, parameters, options, outputs, statistic) -> SweepRun:
    run = SweepRun(index, dict(parameters))
    try:
        result = _WORKER["compiled"].simulate(params=parameters, **options)
    except HydronetError as error:
        if hasattr(error, "partial"):
            error.partial = None  # keep the message and figures, not the trajectory
        run.error = error
        return run
    if outputs:
        run.t = result.t
        run.values = {name: result[name] for name in outputs}
    if statistic is not None:
        run.statistic = statistic(result)
    return run


def sweep(path, cases: list[dict], *, outputs=(), statistic=None, overrides=None,
          library_paths=(), backend=None, workers: int | None = None, **options) -> list:
    """Simulate every case (a dict of run-time parameter values); SweepRuns in order.

    options go to CompiledModel.simulate (t_end, rtol, max_step, observables,
    ...; without a statistic, observables defaults to outputs); workers
    defaults to the number of cores (1 runs in this process).
    """
    cases = [dict(case) for case in cases]
    if outputs and statistic is None and "observables" not in options:
        # only these come back: the others need not be kept (a statistic may read any)
        options["observables"] = list(outputs)
    workers = workers or os.cpu_count() or 1
    workers = max(1, min(workers, len(cases)))
    setup = (str(path), overrides, tuple(library_paths), backend)
    _start_worker(*setup)  # here first: a mistake in the circuit is reported once, clearly,
    # and the workers then take the reduced model from the cache
    if workers == 1:
        return [_run_case(k, case, options, tuple(outputs), statistic)
                for k, case in enumerate(cases)]
    with ProcessPoolExecutor(max_workers=workers, initializer=_start_worker,
                             initargs=setup) as pool:
        futures = [pool.submit(_run_case, k, case, options, tuple(outputs), statistic)
                   for k, case in enumerate(cases)]
        return [future.result() for future in futures]
