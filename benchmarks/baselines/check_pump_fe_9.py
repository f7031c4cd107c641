"""Run both pump-fe-9 baselines, print a table of medians and their agreement.

    python benchmarks/baselines/check_pump_fe_9.py            # median of 3 runs
    python benchmarks/baselines/check_pump_fe_9.py --five     # median of 5 (the spec's)
    python benchmarks/baselines/check_pump_fe_9.py --runs 7 --no-jit --reference

Times are medians over the runs (each run builds its model anew, so the
CasADi setup time includes a cold gcc jit compilation every time); counts
and metrics are deterministic and taken from the first run. The machines
are shared and noisy: read ratios, not single wall times.

Exit status 1 if the two baselines' mean or ptp of p1 differ by more than
``--tol`` (relative, default 1e-4) or a dominant frequency is not 225 Hz.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import pump_fe_9_numpy  # noqa: E402
import pump_fe_9_spec as spec  # noqa: E402

try:
    import pump_fe_9_casadi  # noqa: E402
except ImportError as exc:  # casadi not installed
    pump_fe_9_casadi = None
    _CASADI_ERROR = exc

BAR = 1e5


def _bench(label, run, n_runs):
    results = [run() for _ in range(n_runs)]
    first = results[0]
    m = pump_fe_9_numpy.metrics(first["t"], first["p1"])
    return {
        "label": label,
        "solve": statistics.median(r["solve_seconds"] for r in results),
        "setup": statistics.median(r["setup_seconds"] for r in results),
        "nfev": first["nfev"],
        "njev": first["njev"],
        "steps": first["steps"],
        **m,
    }


def _fmt(x, spec_fmt):
    return "-" if x is None else format(x, spec_fmt)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="runs per baseline (median; default 3)")
    ap.add_argument("--five", action="store_true", help="median of 5 runs (as the spec asks)")
    ap.add_argument("--no-jit", action="store_true", help="CasADi without jit compilation")
    ap.add_argument("--tol", type=float, default=1e-4, help="allowed relative difference")
    ap.add_argument(
        "--reference",
        action="store_true",
        help="also integrate with CasADi at rtol 1e-10, atol 1e-4 Pa and show each "
        "baseline's relative error against it",
    )
    args = ap.parse_args(argv)
    n_runs = 5 if args.five else args.runs

    rows = [_bench("numpy + scipy BDF", pump_fe_9_numpy.run, n_runs)]
    if pump_fe_9_casadi is None:
        print(f"note: CasADi baseline skipped ({_CASADI_ERROR}); pip install casadi")
    else:
        jit = not args.no_jit
        used = pump_fe_9_casadi.run(jit=jit)["jit"]  # warm-up; tells if jit worked
        label = "CasADi CVODES" + (" jit" if used else " (no jit)")
        rows.append(_bench(label, lambda: pump_fe_9_casadi.run(jit=jit), n_runs))

    print(
        f"pump-fe-9, t in [0, {spec.T_END}] s, rtol {spec.RTOL:g}, atol {spec.ATOL:g} Pa, "
        f"median of {n_runs} runs"
    )
    head = (
        f"{'baseline':<22} {'solve s':>8} {'setup s':>8} {'nfev':>7} {'njev':>6} "
        f"{'steps':>6} {'mean p1 bar':>12} {'ptp p1 bar':>11} {'f Hz':>6}"
    )
    print(head)
    print("-" * len(head))
    for r in rows:
        print(
            f"{r['label']:<22} {r['solve']:>8.3f} {r['setup']:>8.3f} {_fmt(r['nfev'], 'd'):>7} "
            f"{_fmt(r['njev'], 'd'):>6} {_fmt(r['steps'], 'd'):>6} {r['mean_p1'] / BAR:>12.5f} "
            f"{r['ptp_p1'] / BAR:>11.5f} {r['f_dominant']:>6.1f}"
        )
    print(
        "steps: numpy = scipy BDF's accepted steps; CasADi = CVODES nsteps. "
        "njev: scipy njev; CVODES Jacobian calls (n_call_jacF)."
    )

    ok = all(abs(r["f_dominant"] - spec.EXPECTED_RIPPLE_FREQUENCY) < 1e-9 for r in rows)
    if len(rows) == 2:
        a, b = rows
        d_mean = abs(a["mean_p1"] - b["mean_p1"]) / abs(b["mean_p1"])
        d_ptp = abs(a["ptp_p1"] - b["ptp_p1"]) / abs(b["ptp_p1"])
        ok = ok and d_mean <= args.tol and d_ptp <= args.tol
        print(
            f"relative difference numpy vs CasADi: mean {d_mean:.2e}, ptp {d_ptp:.2e} "
            f"(tolerance {args.tol:g})"
        )
        print(f"solve-time ratio numpy / CasADi: {a['solve'] / b['solve']:.1f}")

    if args.reference and pump_fe_9_casadi is not None:
        ref = pump_fe_9_casadi.run(rtol=1e-10, atol=1e-4, jit=not args.no_jit)
        mr = pump_fe_9_numpy.metrics(ref["t"], ref["p1"])
        print(
            f"reference (CVODES rtol 1e-10, atol 1e-4 Pa, {ref['steps']} steps): "
            f"mean {mr['mean_p1'] / BAR:.6f} bar, ptp {mr['ptp_p1'] / BAR:.6f} bar"
        )
        for r in rows:
            e_mean = (r["mean_p1"] - mr["mean_p1"]) / mr["mean_p1"]
            e_ptp = (r["ptp_p1"] - mr["ptp_p1"]) / mr["ptp_p1"]
            print(f"  {r['label']:<22} error: mean {e_mean:+.2e}, ptp {e_ptp:+.2e}")

    print("OK" if ok else "MISMATCH")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
