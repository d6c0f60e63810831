"""``pn2plc cell build|export|analyze|supervise``: robotic cells from resource and task tables."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from pn2plc.cli.common import add_memory_option, memory_budget, non_negative_int, out


def register(sub) -> None:
    parser = sub.add_parser(
        "cell", help="robotic cells from resource and task tables: build the net, export, find deadlocks",
        description="Build the net of a robotic cell described by its resources and tasks (cell.yaml), "
                    "export the coloured model, explain its deadlocks in the cell's terms and add a "
                    "supervisor that prevents them.")
    commands = parser.add_subparsers(dest="cell_command", metavar="COMMAND")

    build = commands.add_parser("build", help="write the unfolded net (net.yaml) and the map back to the cell",
                                description="Merge the tasks with the resources they use and unfold the coloured "
                                            "model into an ordinary net that every other command takes.")
    build.add_argument("cell", help="cell.yaml")
    build.add_argument("-o", "--output", required=True, metavar="NET.yaml", help="the net to write")
    build.add_argument("--map", metavar="MAP.json",
                       help="the map from net names back to blocks, instances, states and rows "
                            "(default: NET.map.json next to the net)")
    _prune_options(build)
    build.set_defaults(run=run_build)

    export = commands.add_parser("export", help="write the coloured model (JSON) and pictures (Graphviz)",
                                 description="Write the merged coloured model as JSON (format "
                                             "pn2plc-coloured-cell, see the README) and, with --dot or --svg, "
                                             "a picture of every block and of the merged cell into a folder.")
    export.add_argument("cell", help="cell.yaml")
    export.add_argument("-o", "--output", metavar="MODEL.json", help="the coloured model")
    pictures = export.add_mutually_exclusive_group()
    pictures.add_argument("--dot", metavar="DIR", help="write <block>.dot and <cell>.merged.dot into DIR")
    pictures.add_argument("--svg", metavar="DIR", help="render them as SVG into DIR (needs Graphviz)")
    export.set_defaults(run=run_export)

    analyze = commands.add_parser("analyze", help="every reachable deadlock, explained in the cell's terms",
                                  description="Explore the cell's state space and report every reachable "
                                              "deadlock: the task and resource instances involved, their "
                                              "phases and states, what each holds and waits for, the events "
                                              "that cannot occur and the shortest sequence of service events "
                                              "leading there; partial deadlocks too (task instances that "
                                              "can never move again while the rest of the cell goes on). "
                                              "Exit 0 when none is reachable, 3 when one is, "
                                              "4 when the search stopped at a limit before finding one.")
    analyze.add_argument("cell", help="cell.yaml")
    analyze.add_argument("--max-states", type=non_negative_int, default=1_000_000, metavar="N",
                         help="state limit (default 1000000)")
    add_memory_option(analyze)
    analyze.add_argument("--json", action="store_true", help="print the report as JSON")
    analyze.set_defaults(run=run_analyze)
    supervise = commands.add_parser(
        "supervise", help="add monitor places that prevent every deadlock, proven on the state space",
        description="Siphon-based deadlock prevention (Ezpeleta, Colom, Martinez 1995): every siphon that a "
                    "reachable deadlock empties gets a monitor place that keeps it marked, repeated until no "
                    "deadlock is reachable. Writes the supervised net (monitor places and their constraints: "
                    "generate and verify take it as it is) and reports its permissiveness against the "
                    "maximally permissive supervisor free of total and partial deadlocks. --max-memory is one "
                    "budget for all the searches. Exit 3 when it cannot be proven, 4 at a limit.")
    supervise.add_argument("cell", help="cell.yaml")
    supervise.add_argument("-o", "--output", required=True, metavar="NET.yaml", help="the supervised net")
    supervise.add_argument("--map", metavar="MAP.json", help="the map back to the cell (default NET.map.json)")
    supervise.add_argument("--max-states", type=non_negative_int, default=1_000_000, metavar="N",
                           help="state limit of each search (default 1000000)")
    add_memory_option(supervise)
    supervise.add_argument("--method", choices=("siphons", "covering"), default="siphons",
                           help="siphons (default): a monitor per siphon that a reachable deadlock empties; "
                                "covering: the maximally permissive supervisor as linear constraints separating "
                                "the legal markings from the first bad ones, when such constraints exist")
    supervise.add_argument("--json", action="store_true", help="print the report as JSON")
    _prune_options(supervise, memory=False)
    supervise.set_defaults(run=run_supervise)
    replace = commands.add_parser(
        "replace", help="a broken resource instance replaced online by a free one (figure 4.16)",
        description="Move the tokens of every task holding the broken instance to the same phase holding the "
                    "replacement, let the replacement take over the broken instance's states, and check the "
                    "marking against the net's P-invariants and, when the state space fits, for reachability. "
                    "Exit 3 when the result violates an invariant or is not reachable.")
    replace.add_argument("cell", help="cell.yaml")
    replace.add_argument("--marking", required=True, metavar="FILE",
                         help="the current marking: YAML/JSON {place: tokens}, or a trace CSV (its last row)")
    replace.add_argument("--broken", required=True, metavar="INSTANCE", help="the broken resource instance")
    replace.add_argument("--by", required=True, metavar="INSTANCE", help="the free instance that replaces it")
    replace.add_argument("-o", "--output", metavar="MARKING.yaml", help="write the new marking")
    replace.add_argument("--max-states", type=non_negative_int, default=1_000_000, metavar="N",
                         help="state limit of the reachability check (default 1000000)")
    add_memory_option(replace)
    replace.add_argument("--json", action="store_true", help="print the result as JSON")
    replace.set_defaults(run=run_replace)
    parser.set_defaults(run=lambda args: _help(parser))


def _prune_options(parser, memory: bool = True) -> None:
    parser.add_argument("--prune-dead", action="store_true",
                        help="leave out the transitions no reachable marking enables (needs the complete "
                             "state space; exit 4 and nothing written when it does not fit)")
    if memory:
        parser.add_argument("--max-states", type=non_negative_int, default=1_000_000, metavar="N",
                            help="state limit of --prune-dead (default 1000000)")
        add_memory_option(parser)


def _pruned(args, built, budget=None):
    """The built cell without its dead transitions, or None (the reason printed) when it cannot be;
    ``budget``: the command's one memory budget (default: a new one of --max-memory)."""
    if not args.prune_dead:
        return built
    import sys

    from pn2plc.cell.prune import prune_dead
    from pn2plc.errors import Pn2plcError

    if args.max_states < 1:
        raise Pn2plcError("--max-states must be at least 1")
    pruned, reason = prune_dead(built, max_states=args.max_states, budget=budget or memory_budget(args))
    if pruned is None:
        print(f"pn2plc: --prune-dead needs the complete state space: {reason}; nothing written", file=sys.stderr)
    return pruned


def _help(parser) -> int:
    parser.print_help()
    return 2


def _built(path: str):
    from pn2plc.cell.build import build_cell_file

    return build_cell_file(path)


def run_build(args) -> int:
    from pn2plc.atomic import write_text
    from pn2plc.cell.build import check_program
    from pn2plc.io import dump_net_yaml

    built = _pruned(args, _built(args.cell))
    if built is None:
        return 4
    check_program(built)
    output = Path(args.output)
    map_path = Path(args.map) if args.map else output.with_name(output.stem + ".map.json")
    net_text, map_text = dump_net_yaml(built.net), built.map_json()
    write_text(map_path, map_text)
    write_text(output, net_text)
    summary = built.net.summary()
    out(f"{output}: {summary['places']} places, {summary['transitions']} transitions "
        f"({summary['by_kind']['controllable']} requests, {summary['by_kind']['uncontrollable']} completions and "
        f"conditions, {summary['by_kind']['timed']} timed), {summary['arcs']} arcs; map in {map_path}")
    return 0


def run_export(args) -> int:
    from pn2plc.cell.export import block_picture_net, coloured_json, merged_picture_net
    from pn2plc.errors import Pn2plcError
    from pn2plc.export.dot import net_to_dot, svg_bytes

    if not args.output and not args.dot and not args.svg:
        raise Pn2plcError("nothing to write: give -o MODEL.json, --dot DIR or --svg DIR")
    built = _built(args.cell)
    files = {}
    if args.output:
        files[Path(args.output)] = coloured_json(built.model).encode("utf-8")
    folder = args.dot or args.svg
    if folder:
        nets = [(block.name, block_picture_net(block)) for block in built.cell.blocks]
        nets.append((f"{built.cell.name}.merged", merged_picture_net(built.model)))
        for stem, net in nets:
            text = net_to_dot(net, rankdir="LR")
            if args.svg:
                files[Path(folder) / f"{stem}.svg"] = svg_bytes(text, target=str(Path(folder) / f"{stem}.svg"))
            else:
                files[Path(folder) / f"{stem}.dot"] = text.encode("utf-8")
    from pn2plc.atomic import write_bytes

    for path, data in files.items():  # everything is computed first: a bad input writes nothing
        path.parent.mkdir(parents=True, exist_ok=True)
        write_bytes(path, data)
    out(f"wrote {len(files)} file{'s' if len(files) != 1 else ''}")
    return 0


def run_analyze(args) -> int:
    from pn2plc.cell.deadlocks import find_deadlocks
    from pn2plc.errors import Pn2plcError

    if args.max_states < 1:
        raise Pn2plcError("--max-states must be at least 1")
    built = _built(args.cell)
    report = find_deadlocks(built, max_states=args.max_states, budget=memory_budget(args))
    if args.json:
        out(json.dumps(report.to_dict(), indent=2))
    else:
        out(report.render().rstrip("\n"))
    if report.deadlocks:
        return 3
    return 0 if report.complete else 4


def run_supervise(args) -> int:
    from pn2plc.atomic import write_text
    from pn2plc.cell.deadlocks import task_owners, unfinished_phase_places
    from pn2plc.cell.prevention import prevent_deadlocks
    from pn2plc.errors import Pn2plcError
    from pn2plc.io import dump_net_yaml

    if args.max_states < 1:
        raise Pn2plcError("--max-states must be at least 1")
    from pn2plc.cell.build import check_program

    budget = memory_budget(args)  # one budget for every search of the command
    built = _pruned(args, _built(args.cell), budget)
    if built is None:
        return 4
    check_program(built)
    result = prevent_deadlocks(built.net, method=args.method, max_states=args.max_states, budget=budget,
                               unfinished=unfinished_phase_places(built), owners=task_owners(built))
    if args.json:
        out(json.dumps(result.to_dict(), indent=2))
    else:
        out(result.render().rstrip("\n"))
    if not result.deadlock_free:
        return 3 if result.complete else 4
    output = Path(args.output)
    map_path = Path(args.map) if args.map else output.with_name(output.stem + ".map.json")
    net_text, map_text = dump_net_yaml(result.supervised), built.map_json()
    write_text(map_path, map_text)
    write_text(output, net_text)
    return 0


SHOWN_INVARIANTS = 5


def run_replace(args) -> int:
    from pn2plc.atomic import write_text
    from pn2plc.cell.reconfigure import read_marking, replace_instance

    built = _built(args.cell)
    marking = read_marking(args.marking, built.net)
    result = replace_instance(built, marking, args.broken, args.by, max_states=max(args.max_states, 1),
                              budget=memory_budget(args), source=args.marking)
    consistent = result.invariants_hold and result.reachable is not False
    if args.output and consistent:  # a marking that fails its checks is not one to load into a PLC
        write_text(args.output, "".join(f"{json.dumps(p)}: {n}\n" for p, n in result.marking.items() if n))
    if args.json:
        out(json.dumps(result.to_dict(), indent=2))
    else:
        for source, target, tokens in result.moved:
            out(f"{source} -> {target}" + (f" ({tokens} tokens)" if tokens != 1 else ""))
        out("P-invariants: " + ("hold" if result.invariants_hold else f"{len(result.violated)} violated")
            + ("" if result.invariants_complete else " (the invariant list is incomplete)"))
        for text in result.violated_text[:SHOWN_INVARIANTS]:
            out(f"  {text}")
        if len(result.violated_text) > SHOWN_INVARIANTS:
            out(f"  ... and {len(result.violated_text) - SHOWN_INVARIANTS} more (--json lists them all)")
        out("reachable: " + {True: "yes", False: "no", None: "not decided (state space too large)"}[result.reachable])
        out(result.note)
    if args.output and not consistent:
        sys.stderr.write(f"pn2plc: the new marking fails its checks: {args.output} not written\n")
    return 0 if consistent else 3
