"""``pn2plc check NET``: validate a net and print what it contains."""

from __future__ import annotations

import json
import sys

from pn2plc.cli.common import load, memory_size, out, supervised
from pn2plc.model.handshakes import request_pins

# check is quick by default: the listener search stops here unless --max-memory says otherwise
CHECK_MAX_MEMORY = 256 * 1024 ** 2


def register(sub) -> None:
    parser = sub.add_parser("check", help="validate a net and print its summary",
                            description="Validate a net (net.yaml or PNML) and print places, transitions "
                                        "by kind, arcs and constraints. Exit 0 when it is valid, 2 when not.")
    parser.add_argument("net", help="net.yaml or .pnml file")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.add_argument("--max-memory", type=memory_size, default=CHECK_MAX_MEMORY, metavar="SIZE",
                        help="memory budget of the search for rising listeners of one signal that can be "
                             "enabled together (default 256MiB)")
    parser.set_defaults(run=run)


def run(args) -> int:
    net = load(args.net, supervisor=True)  # what every command checks, and what a supervisor needs
    if not net.places:
        sys.stderr.write(f"pn2plc: warning: {args.net}: the net has no places\n")
    warn_shared_listeners(args.net, supervised(net), args.max_memory)
    summary = net.summary()
    if args.json:
        summary["inputs"] = list(net.input_names)
        summary["constraint_texts"] = {c.name: c.describe() for c in net.constraints}
        out(json.dumps(summary, indent=2, sort_keys=True))
        return 0
    kinds = summary["by_kind"]
    out(f"{args.net}: net '{net.name}' is valid")
    out(f"  places       {summary['places']} ({summary['monitor_places']} monitor), "
        f"{summary['tokens']} tokens initially")
    out(f"  transitions  {summary['transitions']}: {kinds['controllable']} controllable (requests), "
        f"{kinds['uncontrollable']} uncontrollable (completions/conditions), {kinds['timed']} timed")
    out(f"  arcs         {summary['arcs']}")
    out(f"  constraints  {summary['constraints']}")
    for c in net.constraints:
        switch = f"   [switch: {c.switch}]" if c.switch else ""
        out(f"    {c.name}: {c.describe()}{switch}")
    if net.input_names:
        out(f"  inputs       {', '.join(net.input_names)}")
    if net.instances:
        out(f"  instances    {', '.join(str(k) for k in net.instances)}")
    for pin in request_pins(net):  # SEMANTICS.md, request handshakes
        ends = f", held until {pin.ends_text} rises" if pin.releases else ""
        drivers = ", ".join(net.transitions[t].name for t in pin.drivers)
        out(f"  request pin  {pin.name}: handshake {pin.handshake}{ends} (requested by {drivers})")
    return 0


def warn_shared_listeners(path: str, net, max_memory: int) -> None:
    """A warning on stderr for each two rising listeners of one signal that can be enabled together
    (one edge is then ambiguous), and for the pairs the budget left undecided."""
    from pn2plc.analysis.budget import MemoryBudget, format_size
    from pn2plc.analysis.shared_listeners import check_listeners

    result = check_listeners(net, MemoryBudget(max_memory))
    for pair in result.found:
        marking = ", ".join(f"{p}: {v}" for p, v in pair.marking.items()) or "no tokens"
        how = f"after {' '.join(pair.sequence)}" if pair.sequence else "initially"
        sys.stderr.write(f"pn2plc: warning: {path}: signal '{pair.signal}': rising transitions '{pair.first}' "
                         f"and '{pair.second}' can be enabled together ({how}: {marking}); an edge then "
                         f"fires only '{pair.first}', the first by priority\n")
    if result.undecided:
        names = "; ".join(f"'{s}': '{a}' and '{b}'" for s, a, b in result.undecided)
        sys.stderr.write(f"pn2plc: warning: {path}: whether these rising listeners of one signal can be enabled "
                         f"together could not be decided within the budget ({result.reason}; --max-memory "
                         f"{format_size(max_memory)}): {names}\n")
