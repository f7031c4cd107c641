"""pump-fe-9: hydronet (circuits/validation/pump_fe_9.yaml) against the hand-written baselines.

    python benchmarks/bench_pump_fe_9.py              # median of 5 runs (the spec's)
    python benchmarks/bench_pump_fe_9.py --runs 3 --no-reference --no-numpy

Rows, each integrated over [0, 0.2] s at rtol 1e-6, atol 1 Pa, onto the same
20001-point grid (dt = 1e-5 s), in this process:

  numpy + scipy BDF            benchmarks/baselines/pump_fe_9_numpy.py
  CasADi CVODES jit            benchmarks/baselines/pump_fe_9_casadi.py (needs casadi)
  hydronet compiled            backend "compiled": the model as C (or numba where there is
                               no C compiler), compiled BDF kernel, CVODE's Newton test
                               (the default)
  hydronet compiled, scipy Newton   the same kernel with scipy's Newton test
  hydronet compiled + scipy BDF   scipy's Python step loop calling the compiled functions
  sksundae CVODE + compiled    scikit-sundae's CVODE calling the compiled functions through
                               Python callbacks (if scikit-sundae is installed)
  hydronet scipy (reference)   the reference backend: generated Python + scipy BDF

"solve s" is the integration alone (the median over the runs); "setup s" is
what it takes before it: for the baselines, building the model (CasADi: with
a cold gcc jit every run); for hydronet, parse + flatten + reduce + codegen +
the backend (C build, or numba), measured in fresh processes: "cold" with an
empty compilation cache, "warm" with the cache filled (median of the runs).
"outputs s" is hydronet's evaluation of every observable on the grid, which
the baselines do not do.
The machines are shared and noisy: read the ratios.

Exit status 1 if a hydronet row disagrees with a baseline by more than 0.01 %
in the mean of p1 or 0.1 % in its peak-to-peak, or the dominant frequency is
not 225 Hz.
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

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
CIRCUIT = ROOT / "circuits" / "validation" / "pump_fe_9.yaml"
sys.path.insert(0, str(HERE / "baselines"))
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

import pump_fe_9_numpy  # noqa: E402
import pump_fe_9_spec as spec  # noqa: E402

BAR = 1e5
P1 = "delivery_volume.p"
MEAN_TOLERANCE = 1e-4   # 0.01 %
PTP_TOLERANCE = 1e-3    # 0.1 %


# ----------------------------------------------------------------- setup probe
def _probe_setup() -> None:
    """Run in a fresh process: time hydronet's pipeline stages, print JSON."""
    import hydronet

    started = time.perf_counter()
    model = hydronet.load(CIRCUIT)
    loaded = time.perf_counter()
    reduced = model.reduce()
    reduced_at = time.perf_counter()
    from hydronet.codegen import generate
    generate(reduced, model.describe_file)
    generated_at = time.perf_counter()
    compiled = model.compile(backend="compiled")
    done = time.perf_counter()
    functions = compiled.backend.functions
    print(json.dumps({
        "parse_flatten": loaded - started, "reduce": reduced_at - loaded,
        "codegen": generated_at - reduced_at,
        "backend": functions.seconds, "from_cache": functions.from_cache,
        # compile() repeats reduce + codegen (the core has no cache for them)
        "setup": (loaded - started) + (done - generated_at),
    }))


def _setup_in_fresh_process(cache_dir: str) -> dict:
    environment = dict(os.environ, HYDRONET_CACHE_DIR=cache_dir)
    out = subprocess.run([sys.executable, __file__, "--probe-setup"], capture_output=True,
                         text=True, env=environment, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


# ----------------------------------------------------------------------- rows
def _row(label, results, setup=None, outputs=None):
    first = results[0]
    figures = pump_fe_9_numpy.metrics(first["t"], first["p1"])
    return {"label": label,
            "solve": statistics.median(r["solve_seconds"] for r in results),
            "setup": setup if setup is not None else statistics.median(
                r.get("setup_seconds", 0.0) for r in results),
            "outputs": outputs, "nfev": first.get("nfev"), "njev": first.get("njev"),
            "steps": first.get("steps"), "t": first["t"], "p1": first["p1"], **figures}


def _hydronet_run(compiled, **overrides):
    started = time.perf_counter()
    result = compiled.simulate(**overrides)
    total = time.perf_counter() - started
    st = result.statistics
    return {"t": result.t, "p1": result[P1], "solve_seconds": st.solve_seconds,
            "outputs_seconds": total - st.solve_seconds, "nfev": st.rhs_evaluations,
            "njev": st.jacobian_evaluations, "steps": st.steps}


def _scipy_loop_on_compiled(compiled):
    """scipy's BDF step loop (ScipyBackend.integrate) calling the compiled functions."""
    from hydronet.solve.scipy_backend import ScipyBackend
    backend = compiled.backend
    p = compiled.parameter_vector()
    grid = np.linspace(0.0, spec.T_END, 20001)
    atol = 1e-5 * np.array(compiled.generated.state_nominals)
    t, X, st, failure = ScipyBackend.integrate(backend, p, backend.initial_state(p),
                                               backend.initial_work(p), 0.0, spec.T_END,
                                               "BDF", spec.RTOL, atol, None, grid)
    assert failure is None, failure
    return {"t": t, "p1": X[:, compiled.state_names.index(P1)],
            "solve_seconds": st.solve_seconds, "nfev": st.rhs_evaluations,
            "njev": st.jacobian_evaluations, "steps": st.steps}


def _sksundae_on_compiled(compiled):
    """scikit-sundae's CVODE (dense, analytic Jacobian) with Python callbacks."""
    import sksundae
    backend = compiled.backend
    p = compiled.parameter_vector()
    w = backend.initial_work(p)
    derivatives, jacobian = backend.functions.derivatives, backend.functions.jacobian

    def rhs(t, y, yp):
        yp[:] = derivatives(t, np.array(y), p, w)

    def jac(t, y, yp, jj):
        jj[:, :] = jacobian(t, np.array(y), p, w)

    grid = np.linspace(0.0, spec.T_END, 20001)
    solver = sksundae.cvode.CVODE(rhs, jacfn=jac, rtol=spec.RTOL, atol=spec.ATOL,
                                  method="BDF", max_num_steps=100000)
    started = time.perf_counter()
    solution = solver.solve(grid, backend.initial_state(p))
    seconds = time.perf_counter() - started
    assert solution.success, solution.message
    return {"t": solution.t, "p1": solution.y[:, compiled.state_names.index(P1)],
            "solve_seconds": seconds, "nfev": int(solution.nfev), "njev": int(solution.njev),
            "steps": None}


def _fmt(x, spec_fmt, width):
    return f"{'-':>{width}}" if x is None else format(x, f">{width}{spec_fmt}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="runs per row (median; default 5)")
    ap.add_argument("--no-numpy", action="store_true", help="skip the numpy baseline (~4 s a run)")
    ap.add_argument("--no-reference", action="store_true",
                    help="skip hydronet's pure-Python reference backend (~5 s a run)")
    ap.add_argument("--probe-setup", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.probe_setup:
        _probe_setup()
        return 0
    runs = args.runs
    rows, baselines = [], {}

    import hydronet
    try:
        from hydronet.solve import compiled_backend  # noqa: F401  (registers "compiled")
        have_compiled = compiled_backend.numba_available()
    except ImportError:
        have_compiled = False

    # --- hydronet setup, cold and warm, in fresh processes
    setup = None
    if have_compiled:
        with tempfile.TemporaryDirectory(prefix="hydronet_bench_cache_") as cache:
            cold = _setup_in_fresh_process(cache)
            warm = [_setup_in_fresh_process(cache) for _ in range(runs)]
        setup = {"cold": cold, "warm": {k: statistics.median(w[k] for w in warm)
                                        for k in ("parse_flatten", "reduce", "codegen",
                                                  "backend", "setup")},
                 "warm_from_cache": all(w["from_cache"] for w in warm)}

    # --- the rows, run round-robin (run k of every row, then run k + 1), so that
    # a burst of load on the shared machine hits every row alike
    runners = []   # (label, run() -> dict, setup, how many runs, outputs column?)
    if not args.no_numpy:
        runners.append(("numpy + scipy BDF", pump_fe_9_numpy.run, None, runs, False))
    try:
        import pump_fe_9_casadi
    except ImportError as error:
        print(f"note: CasADi baseline skipped ({error}); pip install casadi")
    else:
        used = pump_fe_9_casadi.run()["jit"]  # warm-up; tells if jit worked
        runners.append(("CasADi CVODES" + (" jit" if used else " (no jit)"),
                        pump_fe_9_casadi.run, None, runs, False))
    main_label = None
    if have_compiled:
        compiled = hydronet.load(CIRCUIT).compile(backend="compiled")
        compiled.simulate()  # warm-up (first call of the kernel)
        warm_setup = setup["warm"]["setup"]
        main_label = "hydronet compiled"

        def scipy_newton():
            compiled.backend.newton = "scipy"
            try:
                return _hydronet_run(compiled)
            finally:
                compiled.backend.newton = "rate_memory"

        runners += [(main_label, lambda: _hydronet_run(compiled), warm_setup, runs, True),
                    ("hydronet compiled, scipy Newton", scipy_newton, warm_setup, runs, False),
                    ("hydronet compiled + scipy BDF", lambda: _scipy_loop_on_compiled(compiled),
                     None, runs, False)]
        try:
            import sksundae  # noqa: F401
        except ImportError:
            print("note: scikit-sundae row skipped (pip install scikit-sundae)")
        else:
            runners.append(("sksundae CVODE + compiled", lambda: _sksundae_on_compiled(compiled),
                            None, runs, False))
    else:
        print("note: numba is not installed: the compiled backend is not available "
              "(pip install numba); only the scipy reference backend runs")
    if not args.no_reference:
        started = time.perf_counter()
        reference = hydronet.load(CIRCUIT).compile(backend="scipy")
        reference_setup = time.perf_counter() - started
        count = min(runs, 3)
        runners.append((f"hydronet scipy (reference, {count} runs)",
                        lambda: _hydronet_run(reference), reference_setup, count, True))
    collected = {label: [] for label, *_ in runners}
    for k in range(runs):
        for label, run, _, count, _ in runners:
            if k < count:
                collected[label].append(run())
    main_row = None
    hydronet_rows = []
    for label, _, setup_seconds, _, with_outputs in runners:
        results = collected[label]
        outputs = (statistics.median(r["outputs_seconds"] for r in results) if with_outputs
                   else None)
        rows.append(_row(label, results, setup_seconds, outputs))
        if label.startswith("numpy"):
            baselines["numpy"] = rows[-1]
        elif label.startswith("CasADi"):
            baselines["casadi"] = rows[-1]
        elif label.startswith("hydronet"):
            hydronet_rows.append(rows[-1])
        if label == main_label:
            main_row = rows[-1]

    # --- table
    print(f"pump-fe-9, t in [0, {spec.T_END}] s, rtol {spec.RTOL:g}, atol {spec.ATOL:g} Pa, "
          f"20001 output points, median of {runs} runs (round-robin)")
    head = (f"{'row':<34} {'solve s':>8} {'setup s':>8} {'outputs s':>9} {'/numpy':>7} "
            f"{'/CasADi':>7} {'nfev':>6} {'njev':>5} {'steps':>6} {'mean p1 bar':>12} "
            f"{'ptp p1 bar':>10} {'f Hz':>6}")
    print(head)
    print("-" * len(head))
    for r in rows:
        ratios = [r["solve"] / baselines[k]["solve"] if k in baselines else None
                  for k in ("numpy", "casadi")]
        print(f"{r['label']:<34} {r['solve']:>8.4f} {_fmt(r['setup'], '.3f', 8)} "
              f"{_fmt(r['outputs'], '.3f', 9)} {_fmt(ratios[0], '.3f', 7)} "
              f"{_fmt(ratios[1], '.3f', 7)} {_fmt(r['nfev'], 'd', 6)} {_fmt(r['njev'], 'd', 5)} "
              f"{_fmt(r['steps'], 'd', 6)} {r['mean_p1'] / BAR:>12.5f} {r['ptp_p1'] / BAR:>10.5f} "
              f"{r['f_dominant']:>6.1f}")
    if setup is not None:
        cold, warm = setup["cold"], setup["warm"]
        print(f"hydronet setup (fresh processes): cold {cold['setup']:.2f} s = parse+flatten "
              f"{cold['parse_flatten']:.2f} + reduce {cold['reduce']:.2f} + codegen "
              f"{cold['codegen']:.2f} + backend {cold['backend']:.2f}; warm (median) "
              f"{warm['setup']:.2f} s, backend {warm['backend']:.3f} s from its cache"
              + ("" if setup["warm_from_cache"] else " (NOT all from cache!)"))
    if main_row is not None and "casadi" in baselines:
        ratio = main_row["solve"] / baselines["casadi"]["solve"]
        print(f"target: hydronet compiled solve <= 0.5 x CasADi jit: {ratio:.2f} "
              f"({'met' if ratio <= 0.5 else 'NOT met'})")

    ok = True
    for r in hydronet_rows:
        if abs(r["f_dominant"] - spec.EXPECTED_RIPPLE_FREQUENCY) > 1e-9:
            ok = False
        for name, b in baselines.items():
            if not np.array_equal(r["t"], b["t"]):
                print(f"{r['label']}: output grid differs from {name}'s")
                ok = False
            d_mean = abs(r["mean_p1"] / b["mean_p1"] - 1)
            d_ptp = abs(r["ptp_p1"] / b["ptp_p1"] - 1)
            good = d_mean <= MEAN_TOLERANCE and d_ptp <= PTP_TOLERANCE
            ok = ok and good
            print(f"{r['label']} vs {name}: mean {d_mean:.1e}, ptp {d_ptp:.1e} "
                  f"({'ok' if good else 'MISMATCH'}; limits {MEAN_TOLERANCE:g}, {PTP_TOLERANCE:g})")
    print("OK" if ok else "MISMATCH")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
