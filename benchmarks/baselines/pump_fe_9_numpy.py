"""Hand-written numpy + scipy baseline of the "pump-fe-9" benchmark.

The model (shared/BENCHMARKS.md, constants in ``pump_fe_9_spec.py``), 11
states ``y = [p_0 .. p_8, p1, p2]`` in Pa::

    rho(p)          = rho0 exp((p - p0) / B)
    rr(dp)          = dp / (dp^2 + dp_tr^2)^(1/4)
    mdot(pa, pb, A) = Cd A sqrt(2 rho((pa + pb) / 2)) rr(pa - pb)
    dp_k/dt         = B / V_k (sum of mdot into k / rho(p_k) - dV_k/dt)

    theta_i = omega t + 2 pi i / 9
    V_i     = V_dead + K_V (1 - cos theta_i),   dV_i/dt = K_V omega sin theta_i
    th      = theta mod 2 pi
    A_s(th) = A_max clip(min(th - dth, pi - dth - th) / ramp, 0, 1)
    A_d(th) = A_s((th - pi) mod 2 pi)

    chamber i: in  mdot(p_suction, p_i, A_s(th_i)),  out mdot(p_i, p1, A_d(th_i))
    p1 (V1M):  in  sum of the chambers' delivery flows, out mdot(p1, p2, A_12)
    p2 (V2M):  in  mdot(p1, p2, A_12),                 out mdot(p2, p_tank, A_load)

The right-hand side is vectorised over the 20 orifices (9 suction, 9
delivery, A_12, A_load). The Jacobian is analytic and dense (11 x 11): a
trapped chamber (both ports shut) has an all-zero Jacobian column, which
makes scipy's finite-difference Jacobian probe absurd pressures, so the
analytic one is passed to the solver.

Integration: ``scipy.integrate.solve_ivp(method="BDF")``, rtol 1e-6, atol
1 Pa on every state, t in [0, 0.2] s.

Stable API (imported by the hydronet-side benchmark):

    rhs(t, y) -> ndarray (11,)
    jacobian(t, y) -> ndarray (11, 11)
    start_state() -> ndarray (11,)
    run(t_end=0.2, rtol=1e-6, atol=1.0, n_out=20001) -> dict
    metrics(t, p1, t_end=None) -> dict

Run this file directly to integrate once and print the metrics.
"""

from __future__ import annotations

import math
import time

import numpy as np
from scipy.integrate import solve_ivp

try:  # imported as benchmarks.baselines.pump_fe_9_numpy
    from . import pump_fe_9_spec as spec
except ImportError:  # run as a script, or imported with baselines/ on sys.path
    import pump_fe_9_spec as spec

__all__ = ["rhs", "jacobian", "start_state", "run", "metrics"]

TWO_PI = 2.0 * math.pi

_N = spec.N_PISTONS
_PHASES = np.asarray(spec.PISTON_PHASES, dtype=float)
# sqrt(2 rho(pm)) = _SQRT_2RHO0 * exp((pm - p0) / (2 B))
_SQRT_2RHO0 = math.sqrt(2.0 * spec.RHO_REF)
_DPTR2 = spec.DP_TRANSITION**2
_INV_2B = 1.0 / (2.0 * spec.BULK_MODULUS)
_INV_4B = 1.0 / (4.0 * spec.BULK_MODULUS)

# Orifice k connects pa[k] -> pb[k]:  k = 0..8 suction -> chamber k,
# k = 9..17 chamber k-9 -> p1, k = 18 p1 -> p2, k = 19 p2 -> tank.
_N_ORIFICES = 2 * _N + 2
_I_12 = 2 * _N
_I_LOAD = 2 * _N + 1
_DIAG = np.arange(spec.N_STATES)
_CHAMBERS = np.arange(_N)
_IDX_P1 = spec.IDX_P1
_IDX_P2 = spec.IDX_P2


def start_state() -> np.ndarray:
    """Start values [p_0..p_8, p1, p2] in Pa (chambers 1e5, p1 = p2 = 150e5)."""
    return np.asarray(spec.start_state(), dtype=float)


def _kinematics(t: float):
    """Chamber volumes, their rates and the port areas at time t (arrays of 9)."""
    theta = spec.OMEGA * t + _PHASES
    volume = spec.DEAD_VOLUME + spec.VOLUME_AMPLITUDE * (1.0 - np.cos(theta))
    volume_rate = spec.VOLUME_AMPLITUDE * spec.OMEGA * np.sin(theta)
    th = np.mod(theta, TWO_PI)
    th_delivery = np.mod(th - math.pi, TWO_PI)  # the shifted angle, also mod 2 pi
    dth, ramp = spec.PORT_DEAD_ANGLE, spec.PORT_RAMP_ANGLE
    area_s = spec.PORT_AREA_MAX * np.clip(
        np.minimum(th - dth, math.pi - dth - th) / ramp, 0.0, 1.0
    )
    area_d = spec.PORT_AREA_MAX * np.clip(
        np.minimum(th_delivery - dth, math.pi - dth - th_delivery) / ramp, 0.0, 1.0
    )
    return volume, volume_rate, area_s, area_d


def _net_inflow(mdot: np.ndarray) -> np.ndarray:
    """Net mass inflow [kg/s] of the 11 volumes from the 20 orifice flows."""
    m_s = mdot[:_N]
    m_d = mdot[_N : 2 * _N]
    q = np.empty(spec.N_STATES)
    q[:_N] = m_s - m_d
    q[_IDX_P1] = m_d.sum() - mdot[_I_12]
    q[_IDX_P2] = mdot[_I_12] - mdot[_I_LOAD]
    return q


def _volumes(t: float):
    volume, volume_rate, area_s, area_d = _kinematics(t)
    vol = np.empty(spec.N_STATES)
    dvol = np.zeros(spec.N_STATES)
    vol[:_N] = volume
    vol[_IDX_P1] = spec.DELIVERY_VOLUME
    vol[_IDX_P2] = spec.HOSE_VOLUME
    dvol[:_N] = volume_rate
    return vol, dvol, area_s, area_d


def _evaluate(t: float, y: np.ndarray, want_jac: bool):
    y = np.asarray(y, dtype=float)
    vol, dvol, area_s, area_d = _volumes(t)

    # --- the 20 orifices, vectorised ---
    p = y[:_N]
    p1 = y[_IDX_P1]
    p2 = y[_IDX_P2]
    pa = np.empty(_N_ORIFICES)
    pb = np.empty(_N_ORIFICES)
    area = np.empty(_N_ORIFICES)
    pa[:_N] = spec.SUCTION_PRESSURE
    pb[:_N] = p
    pa[_N : 2 * _N] = p
    pb[_N : 2 * _N] = p1
    pa[_I_12] = p1
    pb[_I_12] = p2
    pa[_I_LOAD] = p2
    pb[_I_LOAD] = spec.TANK_PRESSURE
    area[:_N] = area_s
    area[_N : 2 * _N] = area_d
    area[_I_12] = spec.DELIVERY_TO_HOSE_AREA
    area[_I_LOAD] = spec.LOAD_AREA

    dp = pa - pb
    pm = 0.5 * (pa + pb)
    # g = Cd A sqrt(2 rho(pm)), density at the mean pressure of the orifice
    g = spec.CD * area * _SQRT_2RHO0 * np.exp((pm - spec.P_REF) * _INV_2B)
    s = dp * dp + _DPTR2
    s_m14 = s**-0.25
    rr = dp * s_m14  # smooth signed square root
    mdot = g * rr

    q = _net_inflow(mdot)
    rho = spec.RHO_REF * np.exp((y - spec.P_REF) / spec.BULK_MODULUS)
    c = spec.BULK_MODULUS / vol
    f = c * (q / rho - dvol)
    if not want_jac:
        return f, None

    # --- analytic Jacobian ---
    # d rr / d dp = (dp^2 / 2 + dp_tr^2) / (dp^2 + dp_tr^2)^(5/4)
    drr = (0.5 * dp * dp + _DPTR2) * s_m14 / s
    # d mdot / d pa and d mdot / d pb (pm enters rho, dp enters rr)
    dm_common = mdot * _INV_4B
    dm_dpa = dm_common + g * drr
    dm_dpb = dm_common - g * drr

    dq = np.zeros((spec.N_STATES, spec.N_STATES))  # d q_k / d y_j
    ds_pb = dm_dpb[:_N]  # suction orifice: pb = p_i
    dd_pa = dm_dpa[_N : 2 * _N]  # delivery orifice: pa = p_i
    dd_pb = dm_dpb[_N : 2 * _N]  # delivery orifice: pb = p1
    dq[_CHAMBERS, _CHAMBERS] = ds_pb - dd_pa
    dq[_CHAMBERS, _IDX_P1] = -dd_pb
    dq[_IDX_P1, _CHAMBERS] = dd_pa
    dq[_IDX_P1, _IDX_P1] = dd_pb.sum() - dm_dpa[_I_12]
    dq[_IDX_P1, _IDX_P2] = -dm_dpb[_I_12]
    dq[_IDX_P2, _IDX_P1] = dm_dpa[_I_12]
    dq[_IDX_P2, _IDX_P2] = dm_dpb[_I_12] - dm_dpa[_I_LOAD]
    # f_k = B / V_k (q_k / rho_k - dV_k);  d(1/rho_k)/dp_k = -1 / (B rho_k)
    dq[_DIAG, _DIAG] -= q / spec.BULK_MODULUS
    jac = (c / rho)[:, None] * dq
    return f, jac


def rhs(t: float, y) -> np.ndarray:
    """dy/dt [Pa/s] of the 11 states at time t [s]."""
    return _evaluate(t, y, False)[0]


def jacobian(t: float, y) -> np.ndarray:
    """Exact dense Jacobian d(dy/dt)/dy (11 x 11) at time t."""
    return _evaluate(t, y, True)[1]


def run(
    t_end: float = spec.T_END,
    rtol: float = spec.RTOL,
    atol: float = spec.ATOL,
    n_out: int | None = 20001,
) -> dict:
    """Integrate pump-fe-9 with scipy's BDF and the analytic Jacobian.

    Returns a dict:
      t              output times [s]: a uniform grid of ``n_out`` points over
                     [0, t_end] (BDF's own interpolant, via ``t_eval``), or the
                     solver's accepted step points if ``n_out`` is None
      p1             delivery pressure [Pa] at ``t``
      y_end          the 11 states at t_end [Pa]
      solve_seconds  wall time of the ``solve_ivp`` call (includes the output
                     interpolation onto the grid)
      setup_seconds  wall time to build the model (start values, closures);
                     about zero for a hand-written model
      nfev, njev     RHS and Jacobian evaluations (solve_ivp's counts)
      nlu            LU factorisations
      steps          accepted solver steps: the number of step intervals the
                     solver took (len(sol.ts) - 1 with a grid, len(t) - 1
                     without), not len(t) - 1 of the output grid
      status, message  solve_ivp's
      backend        "scipy-BDF"
    """
    t_setup = time.perf_counter()
    y0 = start_state()

    def fun(t, y):
        return _evaluate(t, y, False)[0]

    def jac(t, y):
        return _evaluate(t, y, True)[1]

    if n_out is None:
        kwargs = {}
    else:
        kwargs = {"t_eval": np.linspace(0.0, t_end, n_out), "dense_output": True}
    setup_seconds = time.perf_counter() - t_setup

    t0 = time.perf_counter()
    sol = solve_ivp(
        fun, (0.0, t_end), y0, method="BDF", jac=jac, rtol=rtol, atol=atol, **kwargs
    )
    solve_seconds = time.perf_counter() - t0
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")

    steps = (len(sol.t) if n_out is None else len(sol.sol.ts)) - 1
    return {
        "t": sol.t,
        "p1": sol.y[_IDX_P1].copy(),
        "y_end": sol.y[:, -1].copy(),
        "solve_seconds": solve_seconds,
        "setup_seconds": setup_seconds,
        "nfev": int(sol.nfev),
        "njev": int(sol.njev),
        "nlu": int(sol.nlu),
        "steps": int(steps),
        "status": int(sol.status),
        "message": sol.message,
        "backend": "scipy-BDF",
    }


def metrics(t, p1, t_end: float | None = None, n_resample: int = 4096) -> dict:
    """Benchmark figures of p1(t); shared by both baselines (and hydronet's).

    ``t`` [s] increasing, ``p1`` [Pa]; ``t_end`` defaults to ``t[-1]``.
    Returns a dict:
      mean_p1     [Pa] mean over the last revolution [t_end - 0.04, t_end):
                  p1 resampled linearly onto ``n_resample`` uniform points
                  (``endpoint=False``, so one whole period)
      ptp_p1      [Pa] max - min of p1 over the last revolution, taken over
                  the given samples inside [t_end - 0.04, t_end] together
                  with the resampled points. Linear resampling alone would
                  cut the peaks: the minimum of p1 is a narrow dip (a
                  chamber's delivery port opening onto p1), and resampling
                  a 1e-5 s grid at 4096 points cut it by ~1e3 Pa (2e-3 of
                  ptp), by a different amount in each of the 9 ripples.
                  ptp therefore depends on the output grid: compare runs on
                  the same grid (20001 points over [0, 0.2] s, dt = 1e-5 s).
      f_dominant  [Hz] largest non-DC FFT bin of p1 over the last two
                  revolutions (2 * ``n_resample`` uniform points; bin width
                  12.5 Hz, so 225 Hz falls on a bin)
    """
    t = np.asarray(t, dtype=float)
    p1 = np.asarray(p1, dtype=float)
    if t_end is None:
        t_end = float(t[-1])
    period = spec.REVOLUTION_PERIOD
    if t_end - 2.0 * period < t[0] - 1e-12:
        raise ValueError("metrics need at least two revolutions of p1")

    tt = np.linspace(t_end - period, t_end, n_resample, endpoint=False)
    last = np.interp(tt, t, p1)
    window = (t >= t_end - period - 1e-12) & (t <= t_end + 1e-12)
    in_window = np.concatenate([last, p1[window]])

    n2 = 2 * n_resample
    tt2 = np.linspace(t_end - 2.0 * period, t_end, n2, endpoint=False)
    two = np.interp(tt2, t, p1)
    spectrum = np.abs(np.fft.rfft(two - two.mean()))
    freqs = np.fft.rfftfreq(n2, d=2.0 * period / n2)
    k = 1 + int(np.argmax(spectrum[1:]))
    return {
        "mean_p1": float(last.mean()),
        "ptp_p1": float(np.ptp(in_window)),
        "f_dominant": float(freqs[k]),
    }


if __name__ == "__main__":
    res = run()
    m = metrics(res["t"], res["p1"])
    print(
        f"numpy/scipy BDF: solve {res['solve_seconds']:.3f} s, nfev {res['nfev']}, "
        f"njev {res['njev']}, steps {res['steps']}; mean p1 {m['mean_p1'] / 1e5:.4f} bar, "
        f"ptp {m['ptp_p1'] / 1e5:.4f} bar, f {m['f_dominant']:.1f} Hz"
    )
