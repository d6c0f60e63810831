"""Write net.yaml from layout.yaml: python examples/warehouse/build_net.py [LAYOUT [NET]]"""

import sys
from pathlib import Path

from pn2plc.atomic import write_bytes
from pn2plc.errors import Pn2plcError
from pn2plc.sim.warehouse_layout import load_layout
from pn2plc.sim.warehouse_net import net_text

HERE = Path(__file__).resolve().parent


def main(layout_file=HERE / "layout.yaml", net_file=HERE / "net.yaml") -> int:
    try:
        layout = load_layout(layout_file)
    except Pn2plcError as exc:
        print(f"build_net: {exc}", file=sys.stderr)
        return 2
    write_bytes(net_file, net_text(layout, Path(layout_file).name).encode("utf-8"))
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
