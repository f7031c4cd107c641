"""The reference backend: scipy's BDF, Radau or LSODA on the generated module.

The solver is stepped here rather than through ``solve_ivp`` so that every
accepted step is kept: a failed run still returns everything computed up to
the failure, and a non-finite state stops the run at once instead of being
carried on as NaN.
"""
from __future__ import annotations

import time

import numpy as np
from scipy.integrate import BDF, LSODA, Radau

from ..codegen.module import load_namespace
from ..codegen.python import GeneratedModel
from ..results import SolverStatistics
from .registry import register_backend

METHODS = {"BDF": BDF, "Radau": Radau, "LSODA": LSODA}


class ModelFunctionError(Exception):
    """An exception raised inside the generated code, with where it happened."""

    def __init__(self, t, x, error):
        super().__init__(str(error))
        self.t, self.x, self.error = t, x, error


class ScipyBackend:
    name = "scipy"

    def __init__(self, generated: GeneratedModel):
        self.generated = generated
        namespace = load_namespace(generated.name, generated.source, generated.source_hash)
        self.derivatives = namespace["derivatives"]
        self.jacobian = namespace["jacobian"]
        self.outputs = namespace["outputs"]
        self.derived_parameters = namespace["derived_parameters"]
        self.initial_state = namespace["initial_state"]
        self.initial_work = namespace["initial_work"]

    def integrate(self, p, x0, w, t_start, t_end, method, rtol, atol, max_step,
                  output_times=None):
        """Returns (t, X, statistics, failure) where failure is None or (t, x, message).

        Non-finite values are detected and reported here, so numpy's warnings
        about them are silenced."""
        with np.errstate(all="ignore"):
            return self._integrate(p, x0, w, t_start, t_end, method, rtol, atol, max_step,
                                   output_times)

    def _integrate(self, p, x0, w, t_start, t_end, method, rtol, atol, max_step, output_times):
        derivatives, jacobian = self.derivatives, self.jacobian

        def fun(t, x):
            try:
                return derivatives(t, x, p, w)
            except (ArithmeticError, ValueError) as error:
                raise ModelFunctionError(t, x.copy(), error) from None

        def jac(t, x):
            try:
                return jacobian(t, x, p, w)
            except (ArithmeticError, ValueError) as error:
                raise ModelFunctionError(t, x.copy(), error) from None

        options = {"rtol": rtol, "atol": atol, "jac": jac}
        if max_step is not None:
            options["max_step"] = max_step
        started = time.perf_counter()
        times, values = [t_start], [np.array(x0, dtype=float)]
        failure = None
        solver = None
        statistics = SolverStatistics(method=method)
        try:
            start = fun(t_start, np.array(x0, dtype=float))
            if not np.all(np.isfinite(start)):
                bad = [self.generated.state_names[k] for k in np.flatnonzero(~np.isfinite(start))]
                failure = (t_start, np.array(x0, dtype=float),
                           "the derivatives at the start are not finite for "
                           f"{', '.join(bad[:5])} (a zero volume, mass or inertia?)")
                return np.array(times), np.array(values), statistics, failure
            solver = METHODS[method](fun, t_start, np.array(x0, dtype=float), t_end, **options)
            next_output = 1
            while solver.status == "running":
                message = solver.step()
                if solver.status == "failed":
                    failure = (solver.t, solver.y.copy(), message or "step size became too small")
                    break
                if not np.all(np.isfinite(solver.y)):
                    failure = (solver.t, solver.y.copy(), "a state became infinite or NaN")
                    break
                statistics.steps += 1
                if output_times is None:
                    times.append(solver.t)
                    values.append(solver.y.copy())
                else:
                    dense = None
                    while next_output < len(output_times) and output_times[next_output] <= solver.t:
                        dense = dense or solver.dense_output()
                        times.append(output_times[next_output])
                        values.append(dense(output_times[next_output]))
                        next_output += 1
        except ModelFunctionError as error:
            failure = (error.t, error.x, f"the model raised {type(error.error).__name__}: "
                                         f"{error.error}")
        except ValueError as error:  # scipy's LU refuses a non-finite Jacobian
            failure = (solver.t if solver else t_start,
                       solver.y.copy() if solver else np.array(x0, dtype=float),
                       f"the solver could not continue: {error}")
        statistics.solve_seconds = time.perf_counter() - started
        if solver is not None:
            statistics.rhs_evaluations = solver.nfev
            statistics.jacobian_evaluations = solver.njev
            statistics.lu_decompositions = solver.nlu
        return np.array(times), np.array(values), statistics, failure

    def evaluate_outputs(self, t, X, p, w, columns=None) -> np.ndarray:
        """The observables (the given columns, default all) at every row; every
        observable is computed, so a row where one cannot be is found anyway."""
        with np.errstate(all="ignore"):
            table = self._evaluate_outputs(t, X, p, w)
        return table if columns is None else table[:, columns]

    def _evaluate_outputs(self, t, X, p, w) -> np.ndarray:
        outputs = self.outputs
        n = len(self.generated.output_names)
        result = np.empty((len(t), n))
        # The first point where an observable cannot be computed, as a failure
        # (t, x, message) for the caller (fix: since derivatives() skips the
        # observables it does not need, outputs() can fail where the integration did
        # not, and the run "succeeded" with NaN columns).
        self.output_failure = None
        for k in range(len(t)):
            try:
                result[k] = outputs(t[k], X[k], p, w)
            except (ArithmeticError, ValueError) as error:
                result[k] = np.nan
                if self.output_failure is None:
                    self.output_failure = (float(t[k]), np.array(X[k], dtype=float),
                                           f"outputs: the model raised {type(error).__name__}: "
                                           f"{error}")
        return result


register_backend("scipy", ScipyBackend)
