"""The pump bench: speed per simulated second, cold and warm compile, and how
setup grows with the number of pistons (BENCHMARKS.md, "The seed bench").

    python benchmarks/bench_seed.py [--circuit FILE] [--t-end SECONDS] [--runs 3] [--backend NAME]
    python benchmarks/bench_seed.py --cross-check [--circuit FILE] [--t-end SECONDS]

Each pipeline stage (parse + flatten, reduce, codegen, backend compile) is
timed apart, for 9, 18 and 36 pistons, with the caches off, so the growth of
each stage with model size is visible. Cold and warm compile are measured in
fresh processes (empty cache folder, then the same folder again). Figures are
medians; the machine is shared, so read the ratios, not the last digit.

--cross-check runs, instead, the circuit once on the compiled backend and on
independent integrators fed the same compiled model functions, tolerances and
max step (SUNDIALS CVODE through scikit-sundae, scipy BDF, Radau, LSODA), to
tell whether the compiled kernel's step count is what the problem needs.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DEFAULT_CIRCUIT = ROOT / "circuits" / "seed" / "V1.yaml"   # the full seed bench
PISTON_PARAMETERS = ("pump.pistons", "swash.pistons")      # the pump and its swash plate
DELIVERY_STATE = "delivery_hose.p"                         # the cross-check compares it
LAST_REVOLUTIONS = 0.08   # s: the last 2 shaft revolutions at 1500 rpm (cross-check window)
BAR = 1e5

_STAGES = """
import json, sys, time
t0 = time.perf_counter()
import hydronet
from hydronet.codegen import generate
from hydronet.model import CompiledModel
overrides = json.loads(sys.argv[2])
t1 = time.perf_counter()
model = hydronet.load(sys.argv[1], overrides=overrides)
t2 = time.perf_counter()
reduced = model.reduce()
t3 = time.perf_counter()
generated = generate(reduced, model.describe_file)
t4 = time.perf_counter()
CompiledModel(model, reduced, generated, sys.argv[3])
t5 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "parse_flatten": t2 - t1, "reduce": t3 - t2,
                  "codegen": t4 - t3, "backend": t5 - t4,
                  "states": len(generated.state_names), "lines": generated.source.count("\\n")}))
"""

_COMPILE = """
import sys, time
import hydronet
t0 = time.perf_counter()
compiled = hydronet.load(sys.argv[1]).compile(backend=sys.argv[2])
print(time.perf_counter() - t0)
"""


def _python(code, *args, env=None) -> str:
    completed = subprocess.run([sys.executable, "-c", code, *args], capture_output=True,
                               text=True, env=env, cwd=ROOT, timeout=3600)
    if completed.returncode != 0:
        raise SystemExit(f"benchmark step failed:\n{completed.stderr[-3000:]}")
    return completed.stdout.strip().splitlines()[-1]


def stages(circuit, pistons, parameters, backend, cache_folder) -> dict:
    env = {**os.environ, "HYDRONET_NO_CACHE": "1", "HYDRONET_CACHE_DIR": cache_folder}
    overrides = {name: pistons for name in parameters}
    return json.loads(_python(_STAGES, str(circuit), json.dumps(overrides), backend, env=env))


def compile_times(circuit, backend, runs) -> tuple[float, float]:
    with tempfile.TemporaryDirectory() as folder:
        env = {**os.environ, "HYDRONET_CACHE_DIR": folder}
        env.pop("HYDRONET_NO_CACHE", None)
        cold = float(_python(_COMPILE, str(circuit), backend, env=env))
        warm = statistics.median(float(_python(_COMPILE, str(circuit), backend, env=env))
                                 for _ in range(runs))
    return cold, warm


def solve_speed(circuit, backend, t_end, runs) -> dict:
    """simulate() of the circuit (solve, then every observable on the output grid)."""
    import hydronet
    compiled = hydronet.load(circuit).compile(backend=backend)
    t_end = t_end or compiled.model.summary.simulation.t_end
    compiled.simulate(t_end=min(t_end, 0.005))  # first call: any lazy compilation
    walls, solves, states_only, result = [], [], [], None
    for _ in range(runs):
        started = time.perf_counter()
        result = compiled.simulate(t_end=t_end)
        walls.append(time.perf_counter() - started)
        solves.append(result.statistics.solve_seconds)
        started = time.perf_counter()
        compiled.simulate(t_end=t_end, observables=[])   # every observable computed, none kept
        states_only.append(time.perf_counter() - started)
    wall = statistics.median(walls)
    return {"t_end": t_end, "wall": wall, "solve": statistics.median(solves),
            "states_only": statistics.median(states_only),
            "per_simulated_second": wall / t_end, "real_time_factor": t_end / wall,
            "points": len(result.t), "steps": result.statistics.steps,
            "rhs": result.statistics.rhs_evaluations,
            "jacobians": result.statistics.jacobian_evaluations}


class _Problem:
    """The compiled model as plain callables, with the simulation's settings."""

    def __init__(self, circuit, t_end):
        import hydronet
        self.compiled = hydronet.load(circuit).compile(backend="compiled")
        settings = self.compiled.model.summary.simulation
        backend = self.compiled.backend
        self.t_end = t_end or settings.t_end
        self.rtol, self.max_step = settings.rtol, settings.max_step
        self.atol = settings.atol * np.array(self.compiled.generated.state_nominals, dtype=float)
        self.p = self.compiled.parameter_vector()
        self.x0 = backend.initial_state(self.p)
        self.w = backend.initial_work(self.p)
        self._derivatives = backend.functions.derivatives
        self._jacobian = backend.functions.jacobian
        count = int(np.floor(self.t_end / settings.output_interval + 1e-9)) + 1
        self.grid = np.minimum(settings.output_interval * np.arange(count), self.t_end)
        if self.grid[-1] < self.t_end - 1e-12 * max(1.0, self.t_end):   # as simulate() does
            self.grid = np.append(self.grid, self.t_end)
        self.calls = []   # the time of every RHS call, to count step attempts

    def reset(self):
        """A fresh work vector (the model's Newton start guess) and call log."""
        self.w[:] = self.compiled.backend.initial_work(self.p)
        self.calls = []

    def derivatives(self, t, y):
        self.calls.append(t)
        return self._derivatives(t, y, self.p, self.w)

    def jacobian(self, t, y):
        return self._jacobian(t, y, self.p, self.w)

    def failed_attempts(self) -> int:
        """Step attempts retried from an earlier time (error test or Newton failures),
        read from the RHS call times: every Newton iteration of one attempt is at one
        time t_n + h, and a retry is at t_n + h' < t_n + h. Only for BDF-like methods
        (one RHS time per attempt); includes the few calls of the first-step guess."""
        t = np.asarray(self.calls)
        starts = t[np.flatnonzero(np.r_[True, t[1:] != t[:-1]])]
        return int(np.count_nonzero(starts[1:] < starts[:-1]))

    def attempts(self) -> int:
        t = np.asarray(self.calls)
        return int(np.count_nonzero(np.r_[True, t[1:] != t[:-1]]))


def _delivery(problem, t, y):
    """Mean and peak-to-peak delivery pressure (bar) over the last revolutions, on the grid."""
    column = problem.compiled.state_names.index(DELIVERY_STATE)
    pressure = np.interp(problem.grid, t, y[:, column])
    window = problem.grid >= problem.t_end - LAST_REVOLUTIONS - 1e-12
    return float(pressure[window].mean()) / BAR, float(np.ptp(pressure[window])) / BAR


def _cross_hydronet(problem) -> dict:
    """The compiled backend's own BDF kernel (simulate, states only)."""
    compiled = problem.compiled
    compiled.simulate(t_end=min(problem.t_end, 0.005), observables=[])  # any lazy compilation
    result = compiled.simulate(t_end=problem.t_end, observables=[])
    s = result.statistics
    return {"steps": s.steps, "rejected": s.rejected_steps,
            "rhs": s.rhs_evaluations, "jacobians": s.jacobian_evaluations,
            "lu": s.lu_decompositions, "seconds": s.solve_seconds,
            "delivery": _delivery(problem, result.t, result.states)}


def _cross_cvode(problem) -> dict:
    """CVODE (BDF, orders 1-5, dense, analytic Jacobian) through Python callbacks, output on
    the grid. Its result gives RHS and Jacobian counts only: steps and failed attempts
    are read from the RHS call times (see _Problem.failed_attempts)."""
    import sksundae

    def rhs(t, y, yp):
        yp[:] = problem.derivatives(t, np.array(y))

    def jac(t, y, yp, jj):
        jj[:, :] = problem.jacobian(t, np.array(y))

    problem.reset()
    solver = sksundae.cvode.CVODE(rhs, jacfn=jac, method="BDF", rtol=problem.rtol,
                                  atol=problem.atol, max_step=problem.max_step,
                                  max_num_steps=100000)
    started = time.perf_counter()
    solution = solver.solve(problem.grid, problem.x0)
    seconds = time.perf_counter() - started
    if not solution.success:
        raise SystemExit(f"CVODE failed: {solution.message}")
    failed = problem.failed_attempts()
    return {"steps": problem.attempts() - failed, "rejected": failed,
            "rhs": int(solution.nfev), "jacobians": int(solution.njev), "lu": None,
            "seconds": seconds, "delivery": _delivery(problem, solution.t, solution.y)}


def _cross_scipy(problem, method) -> dict:
    """scipy solve_ivp, analytic Jacobian, every accepted step kept (steps = points - 1)."""
    from scipy.integrate import solve_ivp
    problem.reset()
    started = time.perf_counter()
    solution = solve_ivp(problem.derivatives, (0.0, problem.t_end), problem.x0, method=method,
                         rtol=problem.rtol, atol=problem.atol, max_step=problem.max_step,
                         jac=problem.jacobian, dense_output=False, t_eval=None)
    seconds = time.perf_counter() - started
    if not solution.success:
        raise SystemExit(f"scipy {method} failed: {solution.message}")
    steps = len(solution.t) - 1
    rejected = problem.failed_attempts() if method in ("BDF", "LSODA") else None
    return {"steps": steps, "rejected": rejected, "rhs": int(solution.nfev),
            "jacobians": int(solution.njev), "lu": int(solution.nlu), "seconds": seconds,
            "delivery": _delivery(problem, solution.t, solution.y.T)}


def cross_check(circuit, t_end, methods) -> None:
    """One run per integrator; a table of the work each needs and the delivery pressure."""
    problem = _Problem(circuit, t_end)
    print(f"cross-check: t in [0, {problem.t_end:g}] s, {len(problem.x0)} states, rtol "
          f"{problem.rtol:g}, atol {problem.compiled.model.summary.simulation.atol:g} x state "
          f"nominals, max_step {problem.max_step:g} s, {len(problem.grid)} output points; "
          f"{DELIVERY_STATE} over the last {LAST_REVOLUTIONS:g} s")
    runners = [("hydronet compiled (its BDF kernel)", lambda: _cross_hydronet(problem))]
    try:
        import sksundae
        runners.append((f"CVODE BDF (scikit-sundae {sksundae.__version__})",
                        lambda: _cross_cvode(problem)))
    except ImportError:
        print("note: scikit-sundae is not installed (pip install scikit-sundae): no CVODE row")
    runners += [(f"scipy solve_ivp {method}", lambda m=method: _cross_scipy(problem, m))
                for method in methods]
    rows = []
    for label, run in runners:
        print(f"  running {label} ...", flush=True)
        rows.append((label, run()))
        print(f"    {rows[-1][1]['seconds']:.2f} s", flush=True)
    head = (f"{'integrator':<34} {'steps':>6} {'failed':>6} {'RHS':>7} {'Jac':>6} {'LU':>6} "
            f"{'solve s':>8} {'mean p bar':>11} {'ptp p bar':>10} {'d mean %':>9}")
    print(head)
    print("-" * len(head))
    reference = rows[0][1]["delivery"][0]
    for label, r in rows:
        mean, ptp = r["delivery"]
        print(f"{label:<34} {r['steps']:>6d} {_fmt(r['rejected'], 6)} {r['rhs']:>7d} "
              f"{r['jacobians']:>6d} {_fmt(r['lu'], 6)} {r['seconds']:>8.2f} {mean:>11.5f} "
              f"{ptp:>10.5f} {100 * (mean / reference - 1):>9.4f}")
    print("failed: attempts retried (error test or Newton), for CVODE and scipy BDF/LSODA read "
          "from the RHS call times; solve s: CVODE and scipy call the model through Python")


def _fmt(value, width) -> str:
    return f"{'-':>{width}}" if value is None else f"{value:>{width}d}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--circuit", default=str(DEFAULT_CIRCUIT))
    parser.add_argument("--t-end", type=float, default=None,
                        help="simulated seconds per run (default: the circuit's t_end)")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--pistons", type=int, nargs="*", default=[9, 18, 36])
    parser.add_argument("--piston-parameters", nargs="*", default=list(PISTON_PARAMETERS),
                        help="the parameters that set the number of pistons")
    parser.add_argument("--backend", default=None, help="default: the default backend")
    parser.add_argument("--cross-check", action="store_true",
                        help="instead: the compiled kernel against CVODE and scipy on the "
                             "same model functions and tolerances (V1: about 15 s)")
    parser.add_argument("--scipy-methods", nargs="*", default=["BDF", "Radau", "LSODA"],
                        help="the scipy methods of --cross-check")
    args = parser.parse_args(argv)
    if args.cross_check:
        cross_check(Path(args.circuit), args.t_end, args.scipy_methods)
        return 0
    from hydronet.solve import default_backend
    backend = args.backend or default_backend()
    circuit = Path(args.circuit)
    print(f"pump bench: {circuit.relative_to(ROOT) if circuit.is_relative_to(ROOT) else circuit}"
          f", backend {backend}, median of {args.runs}")

    speed = solve_speed(circuit, backend, args.t_end, args.runs)
    print(f"simulate: {speed['wall']:.3f} s for {speed['t_end']:g} s simulated = "
          f"{speed['per_simulated_second']:.2f} s per simulated second, "
          f"{speed['real_time_factor']:.2f} x real time (solve {speed['solve']:.3f} s, every "
          f"observable on {speed['points']} points {speed['wall'] - speed['solve']:.3f} s); "
          f"{speed['steps']} steps, {speed['rhs']} RHS, {speed['jacobians']} Jacobians")
    print(f"simulate keeping the states only (observables=[]): {speed['states_only']:.3f} s = "
          f"{speed['t_end'] / speed['states_only']:.2f} x real time")
    cold, warm = compile_times(circuit, backend, args.runs)
    print(f"compile (fresh process, load + compile): cold {cold:.2f} s, warm {warm:.2f} s")

    print("setup by stage, caches off (s):")
    header = f"{'pistons':>7} {'states':>6} {'lines':>7} {'parse+flatten':>13} {'reduce':>7} " \
             f"{'codegen':>8} {'backend':>8} {'total':>7}"
    print(header)
    with tempfile.TemporaryDirectory() as folder:
        for pistons in args.pistons:
            s = stages(circuit, pistons, args.piston_parameters, backend, folder)
            total = s["parse_flatten"] + s["reduce"] + s["codegen"] + s["backend"]
            print(f"{pistons:>7} {s['states']:>6} {s['lines']:>7} {s['parse_flatten']:>13.2f} "
                  f"{s['reduce']:>7.2f} {s['codegen']:>8.2f} {s['backend']:>8.2f} {total:>7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
