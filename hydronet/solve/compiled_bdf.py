"""A variable-order BDF integrator compiled with numba, for the compiled backend.

The whole step loop (prediction, Newton iteration, error test, step-size and
order selection, dense output onto the output grid) runs in machine code,
and it calls the model's ``derivatives`` and ``jacobian`` (built by the C
compiler, or numba cfuncs where there is none) through function pointers of
one signature, MODEL_SIGNATURE. So one compiled kernel serves every model: it
is compiled once per machine and kept in numba's cache, and a new model only
compiles its own generated functions.

The method is scipy's ``BDF`` (scipy/integrate/_ivp/bdf.py; Shampine and
Reichelt, "The MATLAB ODE suite", 1997): the numerical differentiation
formulas (NDF) of orders 1 to 5 with quasi-constant step size kept as a
backward-difference array ``D``, the error estimated from the last
difference, the step and order chosen from the error norms of orders k-1, k
and k+1 after k+1 equal steps, and the same constants. Two things may
differ, chosen by ``newton_mode``:

``NEWTON_SCIPY`` (0)
    scipy's Newton iteration and convergence test, unchanged: at least two
    right-hand-side evaluations per step, since the convergence rate is
    measured inside each step (tolerance ``max(10 eps / rtol, min(0.03,
    sqrt(rtol)))`` on the estimated remaining error). With this mode the
    kernel reproduces scipy's BDF step by step (up to rounding).

``NEWTON_RATE_MEMORY`` (1, the default)
    the Newton iteration of SUNDIALS CVODE (Hindmarsh et al., ACM TOMS 31,
    2005, section 2.1): the rate of convergence ``crate`` is remembered from
    step to step (reset to 1 when the iteration matrix is refactorised), so
    that a step may be accepted after one Newton iteration when
    ``error_const[k] * |dy| * min(1, crate) <= 0.1``, that is when the
    remaining Newton error is a tenth of the local error the step is allowed;
    the iteration diverges when a correction is more than twice the last.
    The matrix ``I - c J`` is not refactorised at every change of h (as
    scipy does) but when c = h / alpha_k moved by more than 30 % or after 20
    steps (CVODE's rules), and a stale c is corrected by CVODE's factor
    2 / (1 + c / c_factorised); each refactorisation takes a fresh Jacobian.
    Accuracy is still controlled by the error test, as in CVODE.

``J`` is always the analytic Jacobian of the generated code (never finite
differences: a trapped chamber has an all-zero column, on which differences
probe absurd pressures). ``I - c J`` is factorised by a sparse LU on the
static pattern of the generated ``JACOBIAN_SPARSITY`` (`elimination_pattern`:
minimum-degree order, fill computed once, no pivoting), or, when a pivot is
small against its column, by the dense LU with partial pivoting.

A model that raises, or whose derivatives are not finite, is handled as the
reference backend does: a non-finite right-hand side inside Newton makes the
step smaller (scipy's answer) and the point is remembered, so that a run that
then fails reports where the model broke; numba returns NaN where the Python
text raises (math domain error), and the backend asks the Python text there.

Status codes returned by `integrate`: 1 finished, -1 step size too small,
-2 a state became infinite or NaN, -3 the model raised an exception, -4 the
derivatives are infinite or NaN at the start.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

__all__ = ["integrate", "evaluate_rows", "elimination_pattern", "kernel_options",
           "DEFAULT_OPTIONS", "MODEL_SIGNATURE", "NEWTON_SCIPY",
           "NEWTON_RATE_MEMORY", "STATUS_MESSAGES", "KERNEL_VERSION"]

KERNEL_VERSION = "2"

NEWTON_SCIPY = 0
NEWTON_RATE_MEMORY = 1

FINISHED = 1
TOO_SMALL_STEP = -1
NOT_FINITE = -2
MODEL_ERROR = -3
NOT_FINITE_AT_START = -4
STATUS_MESSAGES = {
    NOT_FINITE_AT_START: "the derivatives are infinite or NaN at the start",
    TOO_SMALL_STEP: "Required step size is less than spacing between numbers.",
    NOT_FINITE: "a state became infinite or NaN",
    MODEL_ERROR: "the model raised an exception",
}

MAX_ORDER = 5
NEWTON_MAXITER = 4
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
RATE_DECAY = 0.3        # CVODE's CRDOWN
DIVERGENCE_RATIO = 2.0  # CVODE's RDIV
# Settings of the rate-memory Newton iteration (the `options` vector of `integrate`):
OPTION_NAMES = ("newton_mode", "newton_coefficient", "max_gamma_change",
                "steps_between_factorisations", "steps_between_jacobians")
DEFAULT_OPTIONS = {
    "newton_mode": NEWTON_RATE_MEMORY,
    "newton_coefficient": 0.1,          # CVODE's nlscoef
    "max_gamma_change": 0.3,            # CVODE's DGMAX: refactorise when h/alpha moved more
    "steps_between_factorisations": 20,  # CVODE's MSBP
    "steps_between_jacobians": 0,       # fresh Jacobian at every refactorisation (CVODE: 51)
}


def kernel_options(**settings) -> np.ndarray:
    """The options vector of `integrate` from DEFAULT_OPTIONS and keyword overrides."""
    unknown = set(settings) - set(OPTION_NAMES)
    if unknown:
        raise ValueError(f"unknown kernel options {sorted(unknown)}; known: {OPTION_NAMES}")
    values = dict(DEFAULT_OPTIONS, **settings)
    return np.array([float(values[name]) for name in OPTION_NAMES])
EPS = float(np.finfo(float).eps)

_vector = types.float64[::1]
_matrix = types.float64[:, ::1]
_POINTER = types.CPointer(types.float64)
# Every model function, C or numba: status = function(t, x, p, w, out), the C
# signature of codegen/c.py (0: done; otherwise the model raised, e.g. a
# nonlinear loop did not converge). The kernel is typed on this signature
# alone, so it is compiled once per machine whatever the model is.
MODEL_SIGNATURE = types.int32(types.float64, _POINTER, _POINTER, _POINTER, _POINTER)
_MODEL = types.FunctionType(MODEL_SIGNATURE)
_RESULT = types.Tuple((_vector, _matrix, types.int64, types.int64, types.int64[::1],
                       types.float64, _vector))


@njit(cache=True)
def _rms(values, scale):
    total = 0.0
    for i in range(values.size):
        q = values[i] / scale[i]
        total += q * q
    return math.sqrt(total / values.size)


@njit(cache=True)
def _weighted_rms(values, weight):
    """RMS of values * weight (weight = 1 / scale: no division in the hot loop)."""
    total = 0.0
    for i in range(values.size):
        q = values[i] * weight[i]
        total += q * q
    return math.sqrt(total / values.size)


@njit(cache=True)
def _all_finite(values):
    for i in range(values.size):
        if not math.isfinite(values[i]):
            return False
    return True


@intrinsic
def _address(typingctx, array):
    """The data pointer of a contiguous float64 array, as the C functions take it."""
    def codegen(context, builder, signature, arguments):
        return context.make_array(signature.args[0])(context, builder, arguments[0]).data
    return _POINTER(array), codegen


@njit(cache=True)
def _call(function, t, y, p, w, out):
    """function(t, y, p, w) into out; False when the model raised. One place for
    the kernel's exception handling: the kernel reports a raise as MODEL_ERROR
    with where it happened, keeping what it computed. Writing into the
    kernel's own buffers instead of a new array for every call keeps
    allocation and reference counting (atomic instructions) out of the step
    loop."""
    return function(t, _address(y), _address(p), _address(w), _address(out)) == 0


@njit(cache=True)
def _lu_factor(a, pivots):
    """In-place LU with partial pivoting; False when a pivot is exactly zero."""
    n = a.shape[0]
    for k in range(n):
        best = k
        largest = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[i, k]) > largest:
                largest = abs(a[i, k])
                best = i
        pivots[k] = best
        if largest == 0.0:
            return False
        if best != k:
            for j in range(n):
                swap = a[k, j]
                a[k, j] = a[best, j]
                a[best, j] = swap
        inverse = 1.0 / a[k, k]
        for i in range(k + 1, n):
            factor = a[i, k] * inverse
            if factor != 0.0:
                a[i, k] = factor
                for j in range(k + 1, n):
                    a[i, j] -= factor * a[k, j]
            else:
                a[i, k] = 0.0
    return True


@njit(cache=True)
def _lu_solve(lu, pivots, b):
    """Solves in place, b <- (LU)^-1 b. Column (axpy) order: the updates of one
    column are independent of each other, so there is no chain of dependent
    additions to wait for, and a zero entry of b skips its whole column."""
    n = lu.shape[0]
    for k in range(n):
        q = pivots[k]
        if q != k:
            swap = b[k]
            b[k] = b[q]
            b[q] = swap
    for j in range(n):
        bj = b[j]
        if bj != 0.0:
            for i in range(j + 1, n):
                b[i] -= lu[i, j] * bj
    for j in range(n - 1, -1, -1):
        bj = b[j] / lu[j, j]
        b[j] = bj
        if bj != 0.0:
            for i in range(j):
                b[i] -= lu[i, j] * bj


def elimination_pattern(n: int, sparsity) -> tuple:
    """The static structure of the sparse LU of I - c J (Python, once per model).

    sparsity: the (row, column) entries of J that can be non-zero (the generated
    JACOBIAN_SPARSITY). The rows and columns are reordered by minimum degree on
    the symmetrised pattern (so that a hub such as a delivery volume joined to
    nine chambers comes last and makes no fill), the elimination without
    pivoting is simulated, and for every pivot k the rows below it and the
    columns right of it that are structurally non-zero are listed (fill
    included). Returns (order, lower_start, lower_rows, upper_start,
    upper_columns) as int64 arrays: position k of the factorisation is state
    order[k]; the rows under pivot k are lower_rows[lower_start[k]:
    lower_start[k + 1]], and so on.
    """
    pattern = np.eye(n, dtype=bool)
    for row, column in sparsity:
        pattern[row, column] = True
    symmetric = pattern | pattern.T
    remaining = list(range(n))
    order = []
    graph = symmetric.copy()
    while remaining:  # minimum degree, ties to the lowest index: deterministic
        degrees = [int(graph[v, remaining].sum()) for v in remaining]
        v = remaining[int(np.argmin(degrees))]
        neighbours = [u for u in remaining if u != v and graph[v, u]]
        for a in neighbours:
            for b in neighbours:
                graph[a, b] = True
        order.append(v)
        remaining.remove(v)
    order = np.array(order, dtype=np.int64)
    filled = pattern[np.ix_(order, order)].copy()
    for k in range(n):
        rows = np.flatnonzero(filled[k + 1:, k]) + k + 1
        columns = np.flatnonzero(filled[k, k + 1:]) + k + 1
        for i in rows:
            filled[i, columns] = True
    lower = [np.flatnonzero(filled[k + 1:, k]) + k + 1 for k in range(n)]
    upper = [np.flatnonzero(filled[k, k + 1:]) + k + 1 for k in range(n)]

    def packed(lists):
        start = np.zeros(n + 1, dtype=np.int64)
        start[1:] = np.cumsum([len(item) for item in lists])
        flat = (np.concatenate(lists) if n else np.zeros(0)).astype(np.int64)
        return start, flat

    lower_start, lower_rows = packed(lower)
    upper_start, upper_columns = packed(upper)
    return order, lower_start, lower_rows, upper_start, upper_columns


@njit(cache=True)
def _sparse_factor(a, lower_start, lower_rows, upper_start, upper_columns, scale):
    """In-place LU without pivoting on the static pattern (a is already reordered).
    False when a pivot is small against its column (then the dense, pivoted LU
    is used instead). "Small" is judged on the matrix in the units of the error
    test, S^-1 A S with S = diag(scale) (scale in the factorisation's order):
    in SI units a column mixes Pa/s with m/s, and a raw comparison would refuse
    every pivot of a spool position whose column holds pressure rates of 1e8."""
    n = a.shape[0]
    for k in range(n):
        pivot = a[k, k]
        largest = abs(pivot)
        for q in range(lower_start[k], lower_start[k + 1]):
            i = lower_rows[q]
            largest = max(largest, abs(a[i, k]) * scale[k] / scale[i])
        if pivot == 0.0 or abs(pivot) < 1e-3 * largest:
            return False
        inverse = 1.0 / pivot
        for q in range(lower_start[k], lower_start[k + 1]):
            i = lower_rows[q]
            factor = a[i, k] * inverse
            a[i, k] = factor
            if factor != 0.0:
                for r in range(upper_start[k], upper_start[k + 1]):
                    j = upper_columns[r]
                    a[i, j] -= factor * a[k, j]
    return True


@njit(cache=True)
def _sparse_solve(a, lower_start, lower_rows, upper_start, upper_columns, b):
    """b <- (LU)^-1 b on the static pattern (b in the factorisation's order)."""
    n = a.shape[0]
    for k in range(n):
        bk = b[k]
        if bk != 0.0:
            for q in range(lower_start[k], lower_start[k + 1]):
                b[lower_rows[q]] -= a[lower_rows[q], k] * bk
    for k in range(n - 1, -1, -1):
        total = b[k]
        for r in range(upper_start[k], upper_start[k + 1]):
            total -= a[k, upper_columns[r]] * b[upper_columns[r]]
        b[k] = total / a[k, k]


@njit(cache=True)
def _compute_r(order, factor, out):
    """scipy's compute_R: the matrix that rescales the differences by factor."""
    size = order + 1
    for j in range(size):
        out[0, j] = 1.0
    for i in range(1, size):
        out[i, 0] = 0.0
        for j in range(1, size):
            out[i, j] = out[i - 1, j] * (i - 1 - factor * j) / i


@njit(cache=True)
def _change_d(d, order, factor, r, u_table, ru, scratch):
    """D[:order+1] <- (R(factor) U)^T D[:order+1] (scipy's change_D), in place;
    u_table[order] holds U = R(1) of each order, computed once."""
    size = order + 1
    _compute_r(order, factor, r)
    u = u_table[order]
    for i in range(size):
        for j in range(size):
            total = 0.0
            for k in range(size):
                total += r[i, k] * u[k, j]
            ru[i, j] = total
    n = d.shape[1]
    for j in range(size):
        for col in range(n):
            total = 0.0
            for k in range(size):
                total += ru[k, j] * d[k, col]
            scratch[j, col] = total
    for j in range(size):
        for col in range(n):
            d[j, col] = scratch[j, col]


@njit(cache=True)
def _interpolate(t_query, t, h, order, d, out):
    """scipy's BdfDenseOutput at t_query: D[0] + sum_j D[j] prod_{m<j} x_m."""
    n = d.shape[1]
    for col in range(n):
        out[col] = d[0, col]
    product = 1.0
    for j in range(order):
        product *= (t_query - (t - h * j)) / (h * (1 + j))
        for col in range(n):
            out[col] += d[j + 1, col] * product


_INDEX = types.int64[::1]


@njit(_RESULT(_MODEL, _MODEL, types.float64, _vector, types.float64, _vector, _vector,
              types.float64, _vector, types.float64, _vector, _vector,
              _INDEX, _INDEX, _INDEX, _INDEX, _INDEX), cache=True)
def integrate(fun, jac, t0, y0, t_bound, p, w, rtol, atol, max_step, output_times,
              options, order_of, lower_start, lower_rows, upper_start, upper_columns):
    """Integrates dy/dt = fun(t, y, p, w) from t0 to t_bound > t0.

    output_times: increasing times starting at t0 where the solution is
    wanted (dense output), or an empty array to keep every accepted step.
    max_step: np.inf for none. options: see `kernel_options`. order_of ..
    upper_columns: the sparse LU's structure from `elimination_pattern` (empty
    arrays: dense LU with partial pivoting only). Returns (times, states, count, status,
    statistics, t_failed, y_failed): the first ``count`` rows are valid;
    statistics = [rhs evaluations, Jacobian evaluations, LU decompositions,
    accepted steps, rejected steps, 1 if (t_failed, y_failed) is a point where
    the model gave a non-finite derivative]; t_failed, y_failed: where a
    failure happened (status < 0): the model's exception, the non-finite
    state, or (step too small) the last accepted point, or the last point in
    the failing step where the derivatives were not finite.
    """
    n = y0.size
    newton_mode = int(options[0])
    newton_coefficient = options[1]
    max_gamma_change = options[2]
    steps_between_factorisations = int(options[3])
    steps_between_jacobians = int(options[4])
    statistics = np.zeros(6, dtype=np.int64)
    keep_steps = output_times.size == 0
    capacity = 1024 if keep_steps else output_times.size
    times = np.empty(capacity)
    states = np.empty((capacity, n))
    times[0] = t0
    states[0, :] = y0
    count = 1
    next_output = 1
    t_failed = t0
    y_failed = y0.copy()

    kappa = np.array([0.0, -0.1850, -1.0 / 9.0, -0.0823, -0.0415, 0.0])
    gamma = np.zeros(MAX_ORDER + 1)
    for k in range(1, MAX_ORDER + 1):
        gamma[k] = gamma[k - 1] + 1.0 / k
    alpha = (1.0 - kappa) * gamma
    error_const = np.empty(MAX_ORDER + 1)
    for k in range(MAX_ORDER + 1):
        error_const[k] = kappa[k] * gamma[k] + 1.0 / (k + 1)
    newton_tol = max(10.0 * EPS / rtol, min(0.03, math.sqrt(rtol)))

    r = np.empty((MAX_ORDER + 1, MAX_ORDER + 1))
    u_table = np.zeros((MAX_ORDER + 1, MAX_ORDER + 1, MAX_ORDER + 1))
    for k in range(1, MAX_ORDER + 1):
        _compute_r(k, 1.0, u_table[k])
    weight = np.empty(n)
    ru = np.empty((MAX_ORDER + 1, MAX_ORDER + 1))
    scratch = np.empty((MAX_ORDER + 3, n))
    lu = np.empty((n, n))
    pivots = np.empty(n, dtype=np.int64)
    permuted = np.empty(n)
    pivot_scale = np.empty(n)  # the error test's scale in the factorisation's order
    use_pattern = order_of.size == n and n > 0
    sparse_lu = False
    y_predict = np.empty(n)
    y_new = np.empty(n)
    scale = np.empty(n)
    psi = np.empty(n)
    correction = np.empty(n)
    dy = np.empty(n)
    error = np.empty(n)
    dense = np.empty(n)

    t = t0
    y = y0.copy()
    # --- first derivative, Jacobian and step (scipy's select_initial_step) ---
    f = np.empty(n)
    if not _call(fun, t, y, p, w, f):
        return times, states, count, MODEL_ERROR, statistics, t, y.copy()
    statistics[0] += 1
    if not _all_finite(f):
        statistics[5] = 1
        return times, states, count, NOT_FINITE_AT_START, statistics, t, y.copy()
    interval = abs(t_bound - t0)
    for i in range(n):
        scale[i] = atol[i] + abs(y[i]) * rtol
    d0 = _rms(y, scale)
    d1 = _rms(f, scale)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, interval)
    y1 = y + h0 * f
    f1 = np.empty(n)
    if not _call(fun, t + h0, y1, p, w, f1):
        return times, states, count, MODEL_ERROR, statistics, t + h0, y1
    statistics[0] += 1
    d2 = _rms(f1 - f, scale) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** 0.5
    h_abs = min(100.0 * h0, h1, interval, max_step)
    jacobian = np.zeros((n, n))
    if not _call(jac, t, y, p, w, jacobian):
        return times, states, count, MODEL_ERROR, statistics, t, y.copy()
    statistics[1] += 1

    d = np.zeros((MAX_ORDER + 3, n))
    d[0, :] = y
    for i in range(n):
        d[1, i] = f[i] * h_abs
    order = 1
    n_equal_steps = 0
    lu_valid = False
    rate_memory = 1.0
    c_factorised = 1.0
    nonfinite_seen = False
    t_nonfinite = t0
    y_nonfinite = y0.copy()
    steps_since_factorisation = 0
    steps_since_jacobian = 0
    status = 0

    while status == 0:
        if t == t_bound:
            status = FINISHED
            break
        # ------------------------------------------------ one step (scipy _step_impl)
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h_abs > max_step:
            _change_d(d, order, max_step / h_abs, r, u_table, ru, scratch)
            h_abs = max_step
            n_equal_steps = 0
        elif h_abs < min_step:
            _change_d(d, order, min_step / h_abs, r, u_table, ru, scratch)
            h_abs = min_step
            n_equal_steps = 0
        current_jac = False
        step_accepted = False
        n_iter = 0
        error_norm = 0.0
        t_new = t
        model_failed = False
        while not step_accepted:
            if h_abs < min_step:
                status = TOO_SMALL_STEP
                break
            t_new = t + h_abs
            if t_new - t_bound > 0.0:
                t_new = t_bound
                _change_d(d, order, abs(t_new - t) / h_abs, r, u_table, ru, scratch)
                n_equal_steps = 0
                if newton_mode == NEWTON_SCIPY:
                    lu_valid = False
            h = t_new - t
            h_abs = abs(h)
            for i in range(n):
                total = 0.0
                for j in range(order + 1):
                    total += d[j, i]
                y_predict[i] = total
                scale[i] = atol[i] + rtol * abs(total)
                weight[i] = 1.0 / scale[i]
            for i in range(n):
                total = 0.0
                for j in range(1, order + 1):
                    total += d[j, i] * gamma[j]
                psi[i] = total / alpha[order]
            c = h / alpha[order]
            converged = False
            if newton_mode == NEWTON_RATE_MEMORY and lu_valid and (
                    abs(c / c_factorised - 1.0) > max_gamma_change
                    or steps_since_factorisation >= steps_between_factorisations):
                lu_valid = False  # CVODE's rules: h/alpha moved by > 30 %, or 20 steps
            while not converged:
                if (newton_mode == NEWTON_RATE_MEMORY and not lu_valid and not current_jac
                        and steps_since_jacobian >= steps_between_jacobians):
                    if not _call(jac, t_new, y_predict, p, w, jacobian):
                        model_failed = True
                        break
                    statistics[1] += 1
                    steps_since_jacobian = 0
                    current_jac = True
                    if not _all_finite(jacobian.ravel()):
                        nonfinite_seen = True
                        t_nonfinite = t_new
                        y_nonfinite[:] = y_predict
                        current_jac = False  # the next, smaller step evaluates it again
                        lu_valid = False
                        break
                if not lu_valid:
                    statistics[2] += 1
                    sparse_lu = False
                    if use_pattern:  # I - c J reordered, on the static pattern
                        for i in range(n):
                            oi = order_of[i]
                            pivot_scale[i] = scale[oi]
                            for j in range(n):
                                lu[i, j] = -c * jacobian[oi, order_of[j]]
                            lu[i, i] += 1.0
                        sparse_lu = _sparse_factor(lu, lower_start, lower_rows,
                                                   upper_start, upper_columns, pivot_scale)
                    if sparse_lu:
                        lu_valid = True
                    else:
                        for i in range(n):
                            for j in range(n):
                                lu[i, j] = -c * jacobian[i, j]
                            lu[i, i] += 1.0
                        lu_valid = _lu_factor(lu, pivots)
                    c_factorised = c
                    rate_memory = 1.0  # CVODE: a new matrix, a new rate estimate
                    steps_since_factorisation = 0
                    if not lu_valid:
                        break  # singular iteration matrix: treat as no convergence
                # ---- Newton iteration (scipy solve_bdf_system, or CVODE's test)
                for i in range(n):
                    y_new[i] = y_predict[i]
                    correction[i] = 0.0
                dy_norm_old = -1.0
                converged = False
                n_iter = 0
                for k in range(NEWTON_MAXITER):
                    n_iter = k + 1
                    if not _call(fun, t_new, y_new, p, w, f):
                        model_failed = True
                        break
                    statistics[0] += 1
                    if not _all_finite(f):
                        # scipy's answer (no convergence: a smaller step); remembered,
                        # since where Python raises (math domain error) numba gives NaN
                        if _all_finite(y_new):
                            nonfinite_seen = True
                            t_nonfinite = t_new
                            y_nonfinite[:] = y_new
                        break
                    for i in range(n):
                        dy[i] = c * f[i] - psi[i] - correction[i]
                    if sparse_lu:
                        for i in range(n):
                            permuted[i] = dy[order_of[i]]
                        _sparse_solve(lu, lower_start, lower_rows, upper_start, upper_columns,
                                      permuted)
                        for i in range(n):
                            dy[order_of[i]] = permuted[i]
                    else:
                        _lu_solve(lu, pivots, dy)
                    if newton_mode == NEWTON_RATE_MEMORY and c != c_factorised:
                        # CVODE: the matrix was factorised for c_factorised; scale the
                        # correction by 2 / (1 + c / c_factorised)
                        stale = 2.0 / (1.0 + c / c_factorised)
                        for i in range(n):
                            dy[i] *= stale
                    dy_norm = _weighted_rms(dy, weight)
                    if newton_mode == NEWTON_SCIPY:
                        rate = -1.0 if dy_norm_old < 0.0 else dy_norm / dy_norm_old
                        if rate >= 0.0 and (rate >= 1.0 or rate ** (NEWTON_MAXITER - k)
                                            / (1.0 - rate) * dy_norm > newton_tol):
                            break
                        for i in range(n):
                            y_new[i] += dy[i]
                            correction[i] += dy[i]
                        if dy_norm == 0.0 or (rate >= 0.0
                                              and rate / (1.0 - rate) * dy_norm < newton_tol):
                            converged = True
                            break
                    else:
                        if dy_norm_old >= 0.0:
                            if dy_norm > DIVERGENCE_RATIO * dy_norm_old:
                                break
                            rate_memory = max(RATE_DECAY * rate_memory, dy_norm / dy_norm_old)
                        for i in range(n):
                            y_new[i] += dy[i]
                            correction[i] += dy[i]
                        if dy_norm == 0.0 or (error_const[order] * dy_norm
                                              * min(1.0, rate_memory) <= newton_coefficient):
                            converged = True
                            break
                    dy_norm_old = dy_norm
                if model_failed:
                    break
                if not converged:
                    if current_jac:
                        break
                    if not _call(jac, t_new, y_predict, p, w, jacobian):
                        model_failed = True
                        break
                    statistics[1] += 1
                    steps_since_jacobian = 0
                    lu_valid = False
                    current_jac = True
                    if not _all_finite(jacobian.ravel()):
                        nonfinite_seen = True
                        t_nonfinite = t_new
                        y_nonfinite[:] = y_predict
                        current_jac = False
                        break
            if model_failed:
                status = MODEL_ERROR
                t_failed = t_new
                y_failed = y_new.copy()
                break
            if not converged:
                factor = 0.5
                h_abs *= factor
                _change_d(d, order, factor, r, u_table, ru, scratch)
                n_equal_steps = 0
                lu_valid = False
                statistics[4] += 1
                continue
            safety = 0.9 * (2 * NEWTON_MAXITER + 1) / (2 * NEWTON_MAXITER + n_iter)
            for i in range(n):
                scale[i] = atol[i] + rtol * abs(y_new[i])
                weight[i] = 1.0 / scale[i]
                error[i] = error_const[order] * correction[i]
            error_norm = _weighted_rms(error, weight)
            if error_norm > 1.0:
                factor = max(MIN_FACTOR, safety * error_norm ** (-1.0 / (order + 1)))
                h_abs *= factor
                _change_d(d, order, factor, r, u_table, ru, scratch)
                n_equal_steps = 0
                statistics[4] += 1
            else:
                step_accepted = True
        if status != 0:
            if status == TOO_SMALL_STEP:
                t_failed = t
                y_failed = y.copy()
                if nonfinite_seen:  # report where the model gave NaN or inf
                    statistics[5] = 1
                    t_failed = t_nonfinite
                    y_failed = y_nonfinite.copy()
            break
        if not _all_finite(y_new):
            status = NOT_FINITE
            t_failed = t_new
            y_failed = y_new.copy()
            break
        # ------------------------------------------------ accept the step
        nonfinite_seen = False
        statistics[3] += 1
        n_equal_steps += 1
        steps_since_factorisation += 1
        steps_since_jacobian += 1
        t = t_new
        for i in range(n):
            y[i] = y_new[i]
            d[order + 2, i] = correction[i] - d[order + 1, i]
            d[order + 1, i] = correction[i]
        for j in range(order, -1, -1):
            for i in range(n):
                d[j, i] += d[j + 1, i]
        if n_equal_steps >= order + 1:
            if order > 1:
                for i in range(n):
                    error[i] = error_const[order - 1] * d[order, i]
                error_m_norm = _weighted_rms(error, weight)
            else:
                error_m_norm = np.inf
            if order < MAX_ORDER:
                for i in range(n):
                    error[i] = error_const[order + 1] * d[order + 2, i]
                error_p_norm = _weighted_rms(error, weight)
            else:
                error_p_norm = np.inf
            best = -1
            best_factor = -1.0
            for m in range(3):
                norm_m = (error_m_norm, error_norm, error_p_norm)[m]
                candidate = np.inf if norm_m == 0.0 else norm_m ** (-1.0 / (order + m))
                if candidate > best_factor:
                    best_factor = candidate
                    best = m
            order += best - 1
            factor = min(MAX_FACTOR, safety * best_factor)
            h_abs *= factor
            _change_d(d, order, factor, r, u_table, ru, scratch)
            n_equal_steps = 0
            if newton_mode == NEWTON_SCIPY:
                lu_valid = False
        # ------------------------------------------------ outputs
        if keep_steps:
            if count == capacity:
                capacity *= 2
                grown_times = np.empty(capacity)
                grown_states = np.empty((capacity, n))
                grown_times[:count] = times[:count]
                grown_states[:count, :] = states[:count, :]
                times = grown_times
                states = grown_states
            times[count] = t
            states[count, :] = y
            count += 1
        else:
            while next_output < output_times.size and output_times[next_output] <= t:
                _interpolate(output_times[next_output], t, h_abs, order, d, dense)
                times[count] = output_times[next_output]
                states[count, :] = dense
                count += 1
                next_output += 1
        if t - t_bound >= 0.0:
            status = FINISHED
    return times, states, count, status, statistics, t_failed, y_failed


@njit(types.int64(_MODEL, _vector, _matrix, _vector, _vector, types.int64, _INDEX,
                  types.boolean, _matrix), cache=True)
def evaluate_rows(outputs, t, states, p, w, n_outputs, columns, every_column, result):
    """Writes the columns of outputs(t[k], states[k], p, w) into result[k] for
    every row and returns the first row where any output is not finite, or -1.
    every_column: all n_outputs outputs in their order, written straight into
    the rows of result; otherwise each row is computed into a scratch row and
    the columns are picked from it. Every output is computed either way, so a
    row that cannot be is found whichever columns are kept; a row where the
    model raises is NaN (only after a failure, at the failing point). The
    caller allocates result (numpy asks the kernel for huge pages, so a 90 MB
    result takes 512 times fewer page faults than one allocated here)."""
    scratch = np.empty(n_outputs)
    first_bad = -1
    for k in range(t.size):
        row = result[k] if every_column else scratch
        if outputs(t[k], _address(states[k]), _address(p), _address(w), _address(row)) != 0:
            row[:] = np.nan
        if first_bad < 0 and not _all_finite(row):
            first_bad = k
        if not every_column:
            for j in range(columns.size):
                result[k, j] = row[columns[j]]
    return first_bad
