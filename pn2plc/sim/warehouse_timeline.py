"""The timeline picture of a warehouse run: which SU was on which node when, as deterministic SVG.

One row per node, grouped by zone; a bar per stay of an SU on a node, one
colour per SU (its number on the bar's tooltip); a faded row while the node
was out of order. Below, the energy cost over the run. Numbers are rounded to
fixed decimals, so the same run gives the same bytes.
"""

from __future__ import annotations

from lxml import etree

from pn2plc.atomic import write_bytes
from pn2plc.sim.timeline import PALETTE, SVG_NS, _num, time_grid

WIDTH = 1000
LEFT = 90
RIGHT = 20
ROW = 14
ZONE_GAP = 8
CHART = 80


def svg_bytes(layout, stays, outages, costs, end_s: float, title: str = "") -> bytes:
    """``stays``: (su, node, start s, end s); ``outages``: (node, start s, end s); ``costs``: (t s, EUR/kWh)."""
    end = end_s or 1.0
    plot_w = WIDTH - LEFT - RIGHT
    x = lambda t: LEFT + plot_w * min(1.0, max(0.0, t / end))  # noqa: E731
    zones = []
    for node in layout.nodes:
        if not zones or zones[-1][0] != node.zone:
            zones.append((node.zone, []))
        zones[-1][1].append(node.name)
    top = 30
    row_y, y = {}, top
    for _zone, names in zones:
        for name in names:
            row_y[name] = y
            y += ROW
        y += ZONE_GAP
    y_chart = y + 16
    height = y_chart + CHART + 40
    svg = etree.Element(f"{{{SVG_NS}}}svg", nsmap={None: SVG_NS}, width=str(WIDTH), height=str(height),
                        viewBox=f"0 0 {WIDTH} {height}")
    svg.set("font-family", "sans-serif")
    svg.set("font-size", "10")
    etree.SubElement(svg, "rect", x="0", y="0", width=str(WIDTH), height=str(height), fill="white")
    etree.SubElement(svg, "text", x=str(LEFT), y="18", **{"font-size": "13"}).text = \
        title or "stock units on the nodes over time"
    time_grid(svg, x, end, top, height)
    for zone, names in zones:
        etree.SubElement(svg, "text", x="8", y=_num(row_y[names[0]] + ROW * 0.8),
                         **{"font-weight": "bold"}).text = f"zone {zone}"
        for name in names:
            etree.SubElement(svg, "text", x=str(LEFT - 6), y=_num(row_y[name] + ROW * 0.8),
                             **{"text-anchor": "end"}).text = name
    for name, start, stop in outages:
        bar = etree.SubElement(svg, "rect", x=_num(x(start)), y=_num(row_y[name]),
                               width=_num(max(0.5, x(stop) - x(start))), height=str(ROW), fill="#cccccc")
        etree.SubElement(bar, "title").text = f"{name} out of order {_num(start)}-{_num(stop)} s"
    for su, name, start, stop in stays:
        bar = etree.SubElement(svg, "rect", x=_num(x(start)), y=_num(row_y[name] + 2),
                               width=_num(max(0.5, x(stop) - x(start))), height=str(ROW - 4),
                               fill=PALETTE[(su - 1) % len(PALETTE)])
        etree.SubElement(bar, "title").text = f"SU {su} on {name} {_num(start)}-{_num(stop)} s"
    etree.SubElement(svg, "rect", x=str(LEFT), y=str(y_chart), width=str(plot_w), height=str(CHART),
                     fill="none", stroke="#999999")
    if costs:
        hi = max(c for _t, c in costs) or 1.0
        points = " ".join(f"{_num(x(t))},{_num(y_chart + CHART - CHART * c / hi)}" for t, c in costs)
        etree.SubElement(svg, "polyline", points=points, fill="none", stroke="#d62728", **{"stroke-width": "1.5"})
        etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y_chart + 10), **{"text-anchor": "end"}).text = \
            f"{_num(hi)} EUR/kWh"
        etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y_chart + CHART), **{"text-anchor": "end"}).text = "0"
        etree.SubElement(svg, "text", x=str(LEFT + 8), y=str(y_chart - 4), fill="#d62728").text = "energy cost"
    return etree.tostring(svg, xml_declaration=True, encoding="utf-8", pretty_print=True)


def write_svg(layout, stays, outages, costs, end_s: float, path, title: str = "") -> None:
    """Write the picture atomically (never a half-written file)."""
    write_bytes(path, svg_bytes(layout, stays, outages, costs, end_s, title))
