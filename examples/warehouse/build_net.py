"""Write net.yaml from layout.yaml.

python examples/warehouse/build_net.py [LAYOUT [NET]] [--in-flight N] [--reserve path|next]

--in-flight: SUs admitted and not yet stored (default 2, what the example's proof covers);
--reserve next: lock only the next segment, the construction that can deadlock (for comparison).
"""

import argparse
import sys
from pathlib import Path

from pn2plc.atomic import write_bytes
from pn2plc.errors import Pn2plcError
from pn2plc.sim.warehouse_layout import load_layout
from pn2plc.sim.warehouse_net import DEFAULT_IN_FLIGHT, RESERVE_POLICIES, net_text

HERE = Path(__file__).resolve().parent


def main(layout_file=HERE / "layout.yaml", net_file=HERE / "net.yaml", *, in_flight: int = DEFAULT_IN_FLIGHT,
         reserve: str = "path") -> int:
    try:
        layout = load_layout(layout_file)
    except Pn2plcError as exc:
        print(f"build_net: {exc}", file=sys.stderr)
        return 2
    text = net_text(layout, Path(layout_file).name, in_flight=in_flight, reserve=reserve)
    write_bytes(net_file, text.encode("utf-8"))
    return 0


def _arguments(argv):
    parser = argparse.ArgumentParser(prog="build_net.py", description="Write net.yaml from layout.yaml.")
    parser.add_argument("layout", nargs="?", default=HERE / "layout.yaml")
    parser.add_argument("net", nargs="?", default=HERE / "net.yaml")
    parser.add_argument("--in-flight", type=int, default=DEFAULT_IN_FLIGHT, metavar="N",
                        help=f"SUs admitted and not yet stored (default {DEFAULT_IN_FLIGHT})")
    parser.add_argument("--reserve", choices=RESERVE_POLICIES, default="path",
                        help="lock the whole route (path, default) or only the next segment (next)")
    args = parser.parse_args(argv)
    if args.in_flight < 1:
        parser.error("--in-flight must be at least 1")
    return args


if __name__ == "__main__":
    arguments = _arguments(sys.argv[1:])
    sys.exit(main(arguments.layout, arguments.net, in_flight=arguments.in_flight, reserve=arguments.reserve))
