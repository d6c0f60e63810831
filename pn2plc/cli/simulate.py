"""``pn2plc simulate NET``: run a net scan by scan and write its trace."""

from __future__ import annotations

import sys

from pn2plc.cli.common import duration_ms, load, non_negative_int, supervised
from pn2plc.errors import Pn2plcError
from pn2plc.semantics import DEFAULT_RETAIN, RETAIN_CHOICES

ENGINES = ("reference", "st", "native")
DEFAULT_SCANS = 100
# A run longer than this from an inputs file is refused unless asked for: on the silo cell a million
# scans (2.8 hours of PLC time at 10 ms) take about 30 s and write about 100 MB of trace.
DEFAULT_MAX_SCANS = 1_000_000


def register(sub) -> None:
    parser = sub.add_parser(
        "simulate", help="run a net scan by scan and write the trace",
        description="Run NET for a number of PLC scans and write the trace of SEMANTICS.md "
                    "(scan, markings, request pulses, FAULT flags). Constraints are enforced by their "
                    "monitor places unless --plant-only is given.")
    parser.add_argument("net", help="net.yaml or .pnml file")
    parser.add_argument("--inputs", metavar="IN.csv", help="input signals per scan (header scan,<signal>,...)")
    parser.add_argument("--scans", type=non_negative_int, metavar="N",
                        help=f"number of scans (default: up to the last row of --inputs, or {DEFAULT_SCANS})")
    parser.add_argument("--max-scans", type=non_negative_int, default=DEFAULT_MAX_SCANS, metavar="N",
                        help=f"refuse an --inputs file whose last row makes the run longer than N scans "
                             f"(default {DEFAULT_MAX_SCANS:,}; --scans is never limited)")
    parser.add_argument("--trace", metavar="OUT.csv", help="trace file (default: standard output)")
    parser.add_argument("--engine", choices=ENGINES, default="reference",
                        help="reference: the scan contract in Python; st: the emitted IEC code in the "
                             "embedded runtime; native: the emitted code compiled by matiec and gcc (--target iec "
                             "or plcopen)")
    parser.add_argument("--dt", default="10ms", metavar="DURATION",
                        help="scan period (default 10ms; an inputs file's dt column sets single scans)")
    parser.add_argument("--retain", choices=RETAIN_CHOICES, default=None,
                        help="what a warm restart (the inputs file's restart column) keeps: none, markings "
                             "(default) or all (markings, latched faults and the fault count)")
    parser.add_argument("--reset-while-running", action="store_true",
                        help="RESET is taken while a service runs (default: refused, RESET_REFUSED)")
    parser.add_argument("--plant-only", action="store_true",
                        help="do not synthesize monitor places for the constraints (monitor places already "
                             "in the file stay)")
    parser.add_argument("--style", choices=("flat", "oop"), help="code style for --engine st (default flat; oop with --alloc dynamic)")
    from pn2plc.codegen import targets

    parser.add_argument("--target", choices=targets.target_names(),
                        help="the artefact --engine st executes (default st; codesys with --plant)")
    parser.add_argument("--alloc", choices=("static", "dynamic"),
                        help="allocation of the oop style for --engine st (default static)")
    parser.add_argument("--artefact", metavar="DIR",
                        help="--engine st runs the files 'pn2plc generate' wrote to DIR, as they are now "
                             "(e.g. to replay a counterexample of 'pn2plc verify --artefact DIR')")
    from pn2plc.cli.native import add_native_options

    add_native_options(parser)
    loop = parser.add_argument_group(
        "closed loop", "with --plant, --engine st runs the emitted project (its service FBs included) against a "
                       "simulated plant and reports cycles, physical rule violations, FAULTs and deadlock")
    loop.add_argument("--plant", metavar="PLANT.py", help="plant model (a module defining create_plant()), or "
                                                           "the cell.yaml the net was built from: its resources")
    loop.add_argument("--seconds", type=float, default=None, metavar="S", help="simulated time (default 600)")
    loop.add_argument("--plot", metavar="TIMELINE.svg", help="write the timeline picture (services, levels)")
    loop.add_argument("--scenario", metavar="NAME",
                      help="a fault scenario: stuck_full, power_toggle, spurious_completion, suspend_reset, or a "
                           "scenario file (power cuts, restarts, ENABLE/RESET/ACK, plant operations in time "
                           "order); with a cell.yaml plant, a scenario file (parameters, request data, durations)")
    loop.add_argument("--json", action="store_true", help="print the run summary as JSON")
    parser.set_defaults(run=run)


def run(args) -> int:
    from pn2plc.equivalence import running_instances
    from pn2plc.trace import TraceColumns, TraceWriter, control_columns, read_inputs, scan_row

    loop_options = [o for o in ("seconds", "plot", "scenario", "json") if getattr(args, o) not in (None, False)]
    if args.plant:
        return run_closed_loop(args)
    if loop_options:
        raise Pn2plcError(f"--{loop_options[0]} goes with --plant (the closed loop)")
    if args.engine == "reference" and (args.style or args.target or args.alloc or args.artefact):
        raise Pn2plcError("--style, --target, --alloc and --artefact choose the emitted code: they go with "
                          "--engine st")
    if args.artefact and (args.style or args.target or args.alloc or args.retain or args.reset_while_running):
        raise Pn2plcError("--artefact runs the files as generated: --style, --target, --alloc, --retain and "
                          "--reset-while-running come from its mapping.json")
    dt_ms = duration_ms(args.dt, "--dt")
    net = load(args.net, supervisor=not args.plant_only)
    if not args.plant_only:
        net = supervised(net)
    if args.inputs:
        columns = [*net.input_names, *control_columns(net, running_instances(net))]
        rows = read_inputs(args.inputs, columns, scans=args.scans, max_scans=args.max_scans)
    else:
        scans = DEFAULT_SCANS if args.scans is None else args.scans
        rows = ({name: False for name in net.input_names} for _ in range(scans))
    engine = _engine(args, net, dt_ms)
    columns = TraceColumns.for_net(net)

    def write(stream) -> None:  # one row per scan as it is computed: memory stays flat
        writer = TraceWriter(stream, columns)
        for row in rows:
            record = scan_row(engine, row)
            writer.row(record.scan, record.marking, record.requests, record.faults, record.pins)

    if args.trace:
        from pn2plc.atomic import atomic_open

        with atomic_open(args.trace) as stream:
            write(stream)
    else:
        write(sys.stdout)
    return 0


def _engine(args, net, dt_ms):
    retain = {"retain": args.retain or DEFAULT_RETAIN, "reset_while_running": args.reset_while_running}
    if args.engine == "reference":
        from pn2plc.semantics import ReferenceEngine

        return ReferenceEngine(net, dt_ms=dt_ms, **retain)
    from pathlib import Path

    from pn2plc.equivalence import EmittedEngine, Options, artefact_options

    if args.engine == "native":
        from pn2plc.cli.native import native_factory

        options = Options(target=args.target or "iec", style=args.style or "flat", alloc=args.alloc or "static",
                          dt_ms=dt_ms, **retain)
        return native_factory(args, net, [options])(options)

    if args.artefact:
        return EmittedEngine(net, artefact_options(args.artefact, dt_ms), artefact=Path(args.artefact))
    alloc = args.alloc or "static"
    style = args.style or ("oop" if alloc == "dynamic" else "flat")  # only the oop style allocates
    return EmittedEngine(net, Options(target=args.target or "st", style=style, alloc=alloc, dt_ms=dt_ms,
                                      **retain))


def run_closed_loop(args) -> int:
    """The emitted project against a plant model: the summary on stdout, the picture with --plot."""
    import json

    from pn2plc.cli.common import out
    from pn2plc.sim.closed_loop import DEFAULT_SECONDS, simulate_file

    cell_plant = args.plant.endswith((".yaml", ".yml"))  # a cell's resources also run the reference engine
    if args.engine != "st" and not (cell_plant and args.engine == "reference"):
        raise Pn2plcError("--plant runs the emitted code: use it with --engine st (a cell.yaml plant also "
                          "with --engine reference)")
    if args.inputs or args.trace or args.scans is not None or args.plant_only or args.artefact or args.alloc:
        raise Pn2plcError("--plant drives the inputs itself and generates its project: --inputs, --scans, "
                          "--trace, --plant-only, --artefact and --alloc do not apply")
    seconds = DEFAULT_SECONDS if args.seconds is None else args.seconds
    if not seconds > 0:
        raise Pn2plcError(f"--seconds must be positive, not {args.seconds}")
    target = args.target or "codesys"
    summary = simulate_file(args.net, args.plant, seconds=seconds, target=target, style=args.style or "oop",
                            dt_ms=duration_ms(args.dt, "--dt"), plot=args.plot, scenario=args.scenario,
                            engine=args.engine, retain=args.retain, reset_while_running=args.reset_while_running)
    if args.json:
        out(json.dumps(summary, indent=2, sort_keys=True))
    else:
        cycles = ", ".join(f"{name} {count}" for name, count in summary["cycles"].items())
        violations = ", ".join(f"{name} {count}" for name, count in summary["violations"].items())
        ran = "reference engine" if summary.get("engine") == "reference" else f"{target}, {summary['style']}"
        out(f"{args.net}: {summary['seconds']:g} s, {summary['scans']} scans ({ran})")
        out(f"  cycles completed: {cycles or 'none'}")
        out(f"  physical rule violations: {violations or 'none'}")
        out(f"  FAULTs: {summary['faults']}; deadlock: {'yes' if summary['deadlock'] else 'no'}")
        if summary.get("scenario"):
            notes = "; ".join(f"{k}: {v}" for k, v in summary["notes"].items())
            out(f"  scenario {summary['scenario']}" + (f": {notes}" if notes else ""))
        if "machine" in summary:
            from pn2plc.sim.machine import describe

            for line in describe(summary["machine"]):
                out(f"  {line}")
        for key in sorted(summary.plant_keys):  # what the plant model reported
            out(f"  {key}: {json.dumps(summary[key])}")
        if args.plot:
            out(f"  timeline written to {args.plot}")
    return 0
