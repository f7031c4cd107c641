"""The pump bench: speed per simulated second, cold and warm compile, and how
setup grows with the number of pistons (BENCHMARKS.md, "The seed bench").

    python benchmarks/bench_seed.py [--circuit FILE] [--t-end SECONDS] [--runs 3] [--backend NAME]

Each pipeline stage (parse + flatten, reduce, codegen, backend compile) is
timed apart, for 9, 18 and 36 pistons, with the caches off, so the growth of
each stage with model size is visible. Cold and warm compile are measured in
fresh processes (empty cache folder, then the same folder again). Figures are
medians; the machine is shared, so read the ratios, not the last digit.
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

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

DEFAULT_CIRCUIT = ROOT / "circuits" / "seed" / "V1.yaml"   # the full seed bench
PISTON_PARAMETERS = ("pump.pistons", "swash.pistons")      # the pump and its swash plate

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
    args = parser.parse_args(argv)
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
