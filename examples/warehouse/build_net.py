"""Write net.yaml from layout.yaml: python examples/warehouse/build_net.py"""

from pathlib import Path

from pn2plc.atomic import write_bytes
from pn2plc.sim.warehouse_layout import load_layout
from pn2plc.sim.warehouse_net import net_text

HERE = Path(__file__).resolve().parent

if __name__ == "__main__":
    layout = load_layout(HERE / "layout.yaml")
    write_bytes(HERE / "net.yaml", net_text(layout, "layout.yaml").encode("utf-8"))
