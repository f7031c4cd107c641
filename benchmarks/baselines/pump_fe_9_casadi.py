"""Hand-written CasADi baseline of the "pump-fe-9" benchmark.

The same model as ``pump_fe_9_numpy.py`` (see its docstring, and
shared/BENCHMARKS.md; constants in ``pump_fe_9_spec.py``), written in
CasADi SX symbolics and integrated with SUNDIALS CVODES (BDF, Newton with a
direct sparse linear solver, the Jacobian derived symbolically by CasADi),
rtol 1e-6, atol 1 Pa on every state. The DAE functions CasADi generates
(RHS and Jacobian) are jit-compiled with the system's gcc through CasADi's
"shell" compiler; if that fails, the integrator is built without jit and a
note is printed (``run()["jit"]`` tells which one ran).

The port-plate areas use ``fmin``/``fmax`` for min/clip, and the angles are
reduced with ``fmod``, which keeps the sign of its argument: the angle is
made non-negative first, and (th - pi) mod 2 pi is taken as
fmod(th + pi, 2 pi), whose argument is never negative.

Stable API (imported by the hydronet-side benchmark):

    build_ode() -> (t, x, ode)          CasADi SX symbols and the RHS expression
    rhs(t, y) -> ndarray (11,)           the RHS evaluated numerically (checks)
    run(t_end=0.2, rtol=1e-6, atol=1.0, n_out=20001, jit=True) -> dict
    metrics(t, p1, t_end=None) -> dict  (the numpy baseline's, re-exported)

Needs ``pip install casadi`` (tested with 3.8.2).
"""

from __future__ import annotations

import math
import os
import sys
import tempfile
import time

import casadi as ca
import numpy as np

try:  # imported as benchmarks.baselines.pump_fe_9_casadi
    from . import pump_fe_9_spec as spec
    from .pump_fe_9_numpy import metrics
except ImportError:  # run as a script, or imported with baselines/ on sys.path
    import pump_fe_9_spec as spec
    from pump_fe_9_numpy import metrics

__all__ = ["build_ode", "rhs", "run", "metrics"]

TWO_PI = 2.0 * math.pi
JIT_FLAGS = ["-O2"]

# Options of the CVODES integrator that do not depend on the call.
CVODES_OPTIONS = {
    "linear_multistep_method": "bdf",
    "nonlinear_solver_iteration": "newton",
    "newton_scheme": "direct",
    "linear_solver": "csparse",
    "max_num_steps": 100000,  # per output interval
}


def _rho(p):
    return spec.RHO_REF * ca.exp((p - spec.P_REF) / spec.BULK_MODULUS)


def _rr(dp):
    """Smooth signed square root dp / (dp^2 + dp_tr^2)^(1/4)."""
    return dp / (dp * dp + spec.DP_TRANSITION**2) ** 0.25


def _mdot(pa, pb, area):
    """Orifice mass flow pa -> pb, density at the mean pressure."""
    return spec.CD * area * ca.sqrt(2.0 * _rho(0.5 * (pa + pb))) * _rr(pa - pb)


def _port_area(th):
    """A_s(th) for th in [0, 2 pi): A_max clip(min(th - dth, pi - dth - th) / ramp, 0, 1)."""
    dth, ramp = spec.PORT_DEAD_ANGLE, spec.PORT_RAMP_ANGLE
    x = ca.fmin(th - dth, math.pi - dth - th) / ramp
    return spec.PORT_AREA_MAX * ca.fmin(ca.fmax(x, 0.0), 1.0)


def build_ode():
    """Symbols ``t`` (scalar), ``x`` (11) and the SX expression dx/dt."""
    t = ca.SX.sym("t")
    x = ca.SX.sym("x", spec.N_STATES)
    n = spec.N_PISTONS
    p = x[:n]
    p1 = x[spec.IDX_P1]
    p2 = x[spec.IDX_P2]

    phases = ca.DM(list(spec.PISTON_PHASES))
    theta = spec.OMEGA * t + phases  # 9 x 1
    volume = spec.DEAD_VOLUME + spec.VOLUME_AMPLITUDE * (1.0 - ca.cos(theta))
    volume_rate = spec.VOLUME_AMPLITUDE * spec.OMEGA * ca.sin(theta)
    # th = theta mod 2 pi in [0, 2 pi), also for a (never used) negative theta
    th = ca.fmod(ca.fmod(theta, TWO_PI) + TWO_PI, TWO_PI)
    th_delivery = ca.fmod(th + math.pi, TWO_PI)  # (th - pi) mod 2 pi
    area_s = _port_area(th)
    area_d = _port_area(th_delivery)

    m_s = _mdot(spec.SUCTION_PRESSURE, p, area_s)  # suction -> chamber i
    m_d = _mdot(p, p1, area_d)  # chamber i -> delivery
    m_12 = _mdot(p1, p2, spec.DELIVERY_TO_HOSE_AREA)
    m_load = _mdot(p2, spec.TANK_PRESSURE, spec.LOAD_AREA)

    bulk = spec.BULK_MODULUS
    dp = bulk / volume * ((m_s - m_d) / _rho(p) - volume_rate)
    dp1 = bulk / spec.DELIVERY_VOLUME * ((ca.sum1(m_d) - m_12) / _rho(p1))
    dp2 = bulk / spec.HOSE_VOLUME * ((m_12 - m_load) / _rho(p2))
    return t, x, ca.vertcat(dp, dp1, dp2)


def rhs(t: float, y) -> np.ndarray:
    """dy/dt [Pa/s] at time t, evaluated through CasADi (for cross-checks)."""
    ts, xs, ode = build_ode()
    f = ca.Function("pump_fe_9_rhs", [ts, xs], [ode])
    return np.asarray(f(t, np.asarray(y, dtype=float))).ravel()


def _make_integrator(dae, grid, rtol, atol, jit):
    opts = dict(CVODES_OPTIONS, reltol=rtol, abstol=atol)
    if not jit:
        return ca.integrator("pump_fe_9", "cvodes", dae, 0.0, grid, opts), False, None
    jit_dir = tempfile.TemporaryDirectory(prefix="pump_fe_9_casadi_jit_")
    jit_opts = dict(
        opts,
        jit=True,
        compiler="shell",
        jit_options={"flags": JIT_FLAGS, "directory": jit_dir.name, "verbose": False},
    )
    # CasADi writes the generated C source into the working directory (and
    # the object and library into jit_options "directory"): build from
    # inside the temporary folder so that nothing is left behind.
    cwd = os.getcwd()
    try:
        os.chdir(jit_dir.name)
        return ca.integrator("pump_fe_9", "cvodes", dae, 0.0, grid, jit_opts), True, jit_dir
    except Exception as exc:  # no compiler, or it failed
        os.chdir(cwd)
        jit_dir.cleanup()
        print(
            f"note: CasADi jit failed ({str(exc).strip().splitlines()[-1]}); running without jit",
            file=sys.stderr,
        )
        return ca.integrator("pump_fe_9", "cvodes", dae, 0.0, grid, opts), False, None
    finally:
        os.chdir(cwd)


def run(
    t_end: float = spec.T_END,
    rtol: float = spec.RTOL,
    atol: float = spec.ATOL,
    n_out: int = 20001,
    jit: bool = True,
) -> dict:
    """Integrate pump-fe-9 with CasADi's CVODES (BDF).

    Returns a dict with the same keys as ``pump_fe_9_numpy.run``:
      t              the uniform output grid, ``n_out`` points over [0, t_end] [s]
                     (CVODES's own interpolation at each grid point)
      p1             delivery pressure [Pa] at ``t``
      y_end          the 11 states at t_end [Pa]
      solve_seconds  wall time of the integrator call (the whole grid)
      setup_seconds  wall time of building the symbolic model, creating the
                     integrator, CasADi's code generation and the gcc
                     jit compilation (cold: no cache)
      nfev           CVODES RHS evaluations (stats "nfevals")
      njev           Jacobian evaluations (stats "n_call_jacF"), or None
      nlu            linear-solver setups (stats "nlinsetups")
      steps          CVODES's own count of internal steps (stats "nsteps")
      jit            whether the jit-compiled integrator ran
      backend        "casadi-cvodes-jit" or "casadi-cvodes"
    """
    t_setup = time.perf_counter()
    ts, xs, ode = build_ode()
    dae = {"t": ts, "x": xs, "ode": ode}
    grid = np.linspace(0.0, t_end, n_out)
    integ, used_jit, jit_dir = _make_integrator(dae, list(grid[1:]), rtol, atol, jit)
    y0 = np.asarray(spec.start_state(), dtype=float)
    setup_seconds = time.perf_counter() - t_setup

    try:
        t0 = time.perf_counter()
        out = integ(x0=y0)
        solve_seconds = time.perf_counter() - t0
        stats = integ.stats()
    finally:
        if jit_dir is not None:
            del integ  # release the compiled library before removing it
            jit_dir.cleanup()
    if not stats.get("success", True):
        raise RuntimeError(f"CVODES failed: {stats.get('return_status')}")

    xf = np.asarray(out["xf"])  # 11 x (n_out - 1)
    if not np.all(np.isfinite(xf)):
        raise RuntimeError("CVODES returned non-finite states")
    y = np.hstack([y0[:, None], xf])

    def stat(name):
        v = stats.get(name)
        return None if v is None else int(v)

    return {
        "t": grid,
        "p1": y[spec.IDX_P1].copy(),
        "y_end": y[:, -1].copy(),
        "solve_seconds": solve_seconds,
        "setup_seconds": setup_seconds,
        "nfev": stat("nfevals"),
        "njev": stat("n_call_jacF"),
        "nlu": stat("nlinsetups"),
        "steps": stat("nsteps"),
        "jit": used_jit,
        "backend": "casadi-cvodes-jit" if used_jit else "casadi-cvodes",
    }


if __name__ == "__main__":
    res = run()
    m = metrics(res["t"], res["p1"])
    print(
        f"{res['backend']}: setup {res['setup_seconds']:.3f} s, solve {res['solve_seconds']:.3f} s, "
        f"nfev {res['nfev']}, njev {res['njev']}, steps {res['steps']}; "
        f"mean p1 {m['mean_p1'] / 1e5:.4f} bar, ptp {m['ptp_p1'] / 1e5:.4f} bar, "
        f"f {m['f_dominant']:.1f} Hz"
    )
