"""The hydronet command line.

    hydronet run FILE [--set inst.param=VALUE ...] [-o out.csv]
    hydronet check FILE
    hydronet codegen FILE [--stage flat|reduced|source]
    hydronet sweep FILE --vary inst.param=V1,V2,... [--output NAME] [--stat final|mean|ptp]
    hydronet report REPORT.yaml [--quick] [--case NAME] [--output DIR]
    hydronet components

A mistake in a file or an argument exits with status 2 and one paragraph
saying what, where and how to fix it; never a traceback.
"""
from __future__ import annotations

import argparse
import os
import re
import sys
import warnings
from pathlib import Path

import numpy as np

from .errors import HydronetError, HydronetWarning
from .version import __version__


def _overrides(pairs) -> dict:
    overrides = {}
    for pair in pairs or []:
        if "=" not in pair:
            raise HydronetError(f"--set '{pair}' is not NAME=VALUE",
                                fix="write e.g. --set chamber.V=0.5L or --set tank.p='2 bar'")
        name, value = pair.split("=", 1)
        overrides[name.strip()] = _number_or_text(value.strip())
    return overrides


def _load(args, **kwargs):
    from .model import load
    return load(args.file, overrides=_overrides(getattr(args, "set", None)),
                library_paths=args.lib or (), **kwargs)


BACKEND_HELP = ("solver backend: compiled or scipy (default: $HYDRONET_BACKEND, else "
                "compiled where numba is installed, else scipy)")


def command_run(args) -> int:
    model = _load(args)
    compiled = model.compile(backend=args.backend)
    observables = None if args.observables is None else [
        name.strip() for name in args.observables.split(",") if name.strip()]
    result = compiled.simulate(t_end=args.t_end, method=args.method, rtol=args.rtol,
                               atol=args.atol, max_step=args.max_step, observables=observables)
    print(f"{model.summary.name}: {Path(args.file)}")
    print(result.summary())
    if args.output:
        path = result.to_csv(args.output)
        print(f"wrote {len(result.t)} rows to {path}")
    return 0


def command_check(args) -> int:
    model = _load(args)
    flat = model.flat
    reduced = model.reduce()
    s = reduced.statistics
    free = [p for p in flat.parameters.values() if p.binding is None]
    print(f"{flat.name}: {args.file}")
    print(f"  {s.variables} variables, {s.equations} equations, {len(flat.parameters)} parameters "
          f"({len(free)} free)")
    print(f"  {s.aliases_removed} aliases removed; {s.states} states, {s.algebraic} algebraic")
    print(f"  {s.blocks} blocks, largest {max(s.block_sizes, default=0)}; "
          f"{s.implicit_blocks} algebraic loops ({s.nonlinear_blocks} nonlinear)")
    print("states:")
    for state in reduced.states:
        print(f"  {state.name} [{state.unit or '1'}]  start {state.start}")
    print("parameters:")
    for parameter in flat.parameters.values():
        value = (f"{parameter.value:.6g}" if parameter.value is not None
                 else f"= {parameter.binding}")
        doc = f"  {parameter.doc}" if parameter.doc else ""
        print(f"  {parameter.name} = {value} [{parameter.unit or '1'}]{doc}")
    print("ok: the model is well-formed (no simulation run)")
    return 0


def command_codegen(args) -> int:
    model = _load(args)
    if args.stage == "flat":
        print(model.flat)
        return 0
    reduced = model.reduce()
    if args.stage == "reduced":
        print(reduced)
        return 0
    from .codegen import generate
    print(generate(reduced, model.describe_file).source, end="")
    return 0


STATISTICS = {"final": lambda v: v[-1], "mean": np.mean, "min": np.min, "max": np.max,
              "ptp": np.ptp}


def _vary(items) -> dict:
    axes = {}
    for item in items or []:
        if "=" not in item:
            raise HydronetError(f"--vary '{item}' is not NAME=V1,V2,...",
                                fix="write e.g. --vary orifice.G=1e-11,2e-11")
        name, values = item.split("=", 1)
        axes[name.strip()] = [_number_or_text(v.strip()) for v in values.split(",") if v.strip()]
    if not axes:
        raise HydronetError("sweep needs at least one --vary NAME=V1,V2,...",
                            fix="e.g. hydronet sweep FILE --vary orifice.G=1e-11,2e-11 "
                                "--output chamber.p")
    return axes


def _number_or_text(text):
    try:
        return float(text)
    except ValueError:
        return text


def command_sweep(args) -> int:
    from .sweep import grid, sweep
    cases = grid(_vary(args.vary))
    outputs = args.output or []
    runs = sweep(args.file, cases, outputs=outputs, overrides=_overrides(args.set),
                 library_paths=args.lib or (), backend=args.backend, workers=args.workers,
                 t_end=args.t_end)
    statistic = STATISTICS[args.stat]
    names = list(cases[0])
    header = names + [f"{args.stat}({name})" for name in outputs] + ["status"]
    rows = []
    for run in runs:
        figures = [f"{statistic(run.values[n]):.6g}" for n in outputs] if run.success else \
            ["" for _ in outputs]
        status = "ok" if run.success else str(run.error).splitlines()[0]
        rows.append([str(run.parameters[n]) for n in names] + figures + [status])
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(header)]
    for row in [header] + rows:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip())
    if args.csv:
        import csv
        with open(args.csv, "w", newline="") as handle:
            csv.writer(handle).writerows([header] + rows)
        print(f"wrote {len(rows)} rows to {args.csv}")
    return 0 if all(run.success for run in runs) else 3


def command_report(args) -> int:
    from .report import default_output_folder, run_report
    output = args.output or default_output_folder(args.file)
    report = run_report(args.file, quick=args.quick, cases=args.case, workers=args.workers,
                        backend=args.backend, output=output)
    print(report.table())
    print(f"\nwrote {len(report.files)} files to {output}:")
    for path in report.files:
        print(f"  {path}")
    for note in report.notes:
        print(f"  {note}")
    if args.quick:
        return 0 if all(row.measured is not None for row in report.rows) else 1
    return 0 if report.passed else 1


def command_components(args) -> int:
    from .lang.library import Library
    library = Library(args.lib or ())
    for type_name in library.all_types():
        definition = library.definition(type_name)
        if definition.kind == "circuit":
            continue
        doc = _first_sentence(definition.doc)
        tag = " (partial)" if definition.partial else ""
        print(f"{type_name}{tag}: {doc}")
        if definition.ports:
            ports = ", ".join(f"{p.name} ({p.domain})" for p in definition.ports.values())
            print(f"    ports: {ports}")
        for parameter in definition.parameters.values():
            default = f" = {parameter.default}" if parameter.default is not None else ""
            print(f"    {parameter.name} [{parameter.unit or '1'}]{default}  {parameter.doc}")
        for table in definition.tables.values():
            units = ", ".join(u or "1" for u in table.units)
            print(f"    table {table.name} [{units}]  {' '.join(table.doc.split())}")
        for function in definition.functions.values():
            print(f"    {function.name}({', '.join(function.args)}) [{function.unit or '1'}]  "
                  f"{function.doc}")
    return 0


def _first_sentence(text: str) -> str:
    """The doc's first sentence (not cut at 'Eq. 5', 'e.g. ' or 'Fig. 4')."""
    match = re.search(r"(?<!\bEq)(?<!\be\.g)(?<!\bi\.e)(?<!\bFig)(?<!\bcf)\.\s+(?=[A-Z(])", text)
    return (text[:match.start()] if match else text).strip().rstrip(".")


def parser() -> argparse.ArgumentParser:
    main = argparse.ArgumentParser(prog="hydronet", description="Simulate hydraulic networks "
                                   "declared in YAML component and circuit files.")
    main.add_argument("--version", action="version", version=f"hydronet {__version__}")
    main.add_argument("--debug", action="store_true", help="show tracebacks of internal errors")
    commands = main.add_subparsers(dest="command", required=True)

    def with_file(name, help_text):
        sub = commands.add_parser(name, help=help_text)
        sub.add_argument("file", help="circuit file (YAML)")
        sub.add_argument("--lib", action="append", metavar="DIR",
                         help="extra library folder, searched first (repeatable)")
        sub.add_argument("--set", action="append", metavar="NAME=VALUE",
                         help="override a parameter before compiling, e.g. chamber.V='1 L'")
        return sub

    run = with_file("run", "simulate a circuit and print a summary")
    run.add_argument("-o", "--output", help="write the result as CSV")
    run.add_argument("--t-end", help="end time (e.g. 0.2 or '200 ms')")
    run.add_argument("--method", choices=["BDF", "Radau", "LSODA"])
    run.add_argument("--rtol", type=float)
    run.add_argument("--atol", type=float)
    run.add_argument("--max-step", help="largest solver step (e.g. '20 us')")
    run.add_argument("--backend", default=None, help=BACKEND_HELP)
    run.add_argument("--observables", metavar="NAME,...",
                     help="keep only these computed variables (states are always kept; "
                          "every one is still computed)")
    run.set_defaults(handler=command_run)

    check = with_file("check", "parse and analyse a circuit without simulating")
    check.set_defaults(handler=command_check)

    codegen = with_file("codegen", "print the flat or reduced equations or the generated code")
    codegen.add_argument("--stage", choices=["flat", "reduced", "source"], default="source")
    codegen.set_defaults(handler=command_codegen)

    sweep = with_file("sweep", "run a parameter study on all cores (no recompilation)")
    sweep.add_argument("--vary", action="append", metavar="NAME=V1,V2,...", required=True,
                       help="a run-time parameter and its values (repeat for a grid)")
    sweep.add_argument("--output", action="append", metavar="NAME",
                       help="a variable to report for each run (repeatable)")
    sweep.add_argument("--stat", choices=sorted(STATISTICS), default="final",
                       help="what to report of each output (default: its final value)")
    sweep.add_argument("--t-end", help="end time (e.g. 0.2 or '200 ms')")
    sweep.add_argument("--workers", type=int, help="processes (default: one per core)")
    sweep.add_argument("--backend", default=None, help=BACKEND_HELP)
    sweep.add_argument("--csv", help="write the table as CSV")
    sweep.set_defaults(handler=command_sweep)

    report = commands.add_parser("report", help="run the cases of a report file and judge "
                                 "each figure against its expected value")
    report.add_argument("file", help="report file (YAML)")
    report.add_argument("--quick", action="store_true",
                        help="the short CI variant of every case: measured, not judged")
    report.add_argument("--case", action="append", help="run only this case (repeatable)")
    report.add_argument("--workers", type=int, help="processes (default: 2)")
    report.add_argument("--backend", default=None, help=BACKEND_HELP)
    report.add_argument("--output", metavar="DIR",
                        help="folder for each case's result (CASE.csv) and the PNG figures "
                             "(default: ./report_output/NAME, NAME the report file's stem, "
                             "or its folder's name for report.yaml: ./report_output/seed)")
    report.set_defaults(handler=command_report)

    components = commands.add_parser("components", help="list the part library")
    components.add_argument("--lib", action="append", metavar="DIR")
    components.set_defaults(handler=command_components)
    return main


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    with warnings.catch_warnings():
        warnings.simplefilter("always", HydronetWarning)
        warnings.showwarning = _show_warning
        try:
            return args.handler(args)
        except HydronetError as error:
            print(f"hydronet: error: {error}", file=sys.stderr)
            return 2
        except BrokenPipeError:  # output piped into head, less, ...
            sys.stdout = open(os.devnull, "w")
            return 0
        except KeyboardInterrupt:
            print("hydronet: interrupted", file=sys.stderr)
            return 130
        except Exception as error:  # an internal error: a bug in hydronet, not the user's
            if args.debug:
                raise
            print(f"hydronet: internal error ({type(error).__name__}: {error}). This is a bug "
                  "in hydronet; rerun with --debug for the traceback and report it.",
                  file=sys.stderr)
            return 1


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"hydronet: warning: {message}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
