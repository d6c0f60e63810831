"""The timeline of one hybrid resource run, as deterministic SVG.

Top: one row per concurrent part of the resource, its current state as
coloured bands. Below: one chart per continuous variable (position,
velocity), drawn from the exact flow of each mode between events (sampled at
``POINTS_PER_SEGMENT`` instants, the events included), with a mark at every
event. Written with lxml, numbers rounded to fixed decimals: the same run
gives the same bytes.
"""

from __future__ import annotations

import numpy as np
from lxml import etree

from pn2plc.atomic import write_bytes
from pn2plc.sim.timeline import PALETTE, SVG_NS, _num, time_grid

WIDTH = 1000
LEFT = 130
RIGHT = 20
ROW = 18
CHART = 120
GAP = 30
POINTS_PER_SEGMENT = 40


def curves(run) -> list[tuple[np.ndarray, np.ndarray]]:
    """(times, values per variable) along the run: the exact flow, sampled in every segment."""
    out = []
    for start, end, x0, mode, _ in run.segments:
        times = np.linspace(start, end, POINTS_PER_SEGMENT)
        if mode is None:
            values = np.tile(np.asarray(x0), (len(times), 1))
        else:
            values = np.array([mode.state_at(x0, t - start) for t in times])
        out.append((times, values))
    return out


def state_bands(run) -> list[list[tuple[float, float, str]]]:
    """Per concurrent part, [(start, end, state)] with neighbouring stretches of one state joined."""
    parts = len(run.segments[0][4]) if run.segments else 0
    bands = [[] for _ in range(parts)]
    for start, end, _, _, states in run.segments:
        for part, state in enumerate(states):
            row = bands[part]
            if row and row[-1][2] == state and abs(row[-1][1] - start) < 1e-12:
                row[-1] = (row[-1][0], end, state)
            else:
                row.append((start, end, state))
    return bands


def svg_bytes(run, variables, title: str = "") -> bytes:
    end = run.segments[-1][1] if run.segments else 1.0
    plot_w = WIDTH - LEFT - RIGHT
    px = lambda t: LEFT + plot_w * (t / end if end else 0.0)  # noqa: E731
    bands = state_bands(run)
    top = 30
    charts_top = top + ROW * len(bands) + GAP
    height = charts_top + (CHART + GAP) * len(variables) + 20
    svg = etree.Element(f"{{{SVG_NS}}}svg", nsmap={None: SVG_NS}, width=str(WIDTH), height=str(height),
                        viewBox=f"0 0 {WIDTH} {height}")
    svg.set("font-family", "sans-serif")
    svg.set("font-size", "11")
    etree.SubElement(svg, "rect", x="0", y="0", width=str(WIDTH), height=str(height), fill="white")
    etree.SubElement(svg, "text", x=str(LEFT), y="18", **{"font-size": "13"}).text = \
        title or f"{run.instance}: states and continuous state over time"

    time_grid(svg, px, end, top, height)

    names = sorted({state for row in bands for _, _, state in row})
    colors = {name: PALETTE[i % len(PALETTE)] for i, name in enumerate(names)}
    for part, row in enumerate(bands):
        y = top + part * ROW
        etree.SubElement(svg, "text", x=str(LEFT - 6), y=_num(y + ROW * 0.7),
                         **{"text-anchor": "end"}).text = f"{run.instance} part {part + 1}"
        for start, stop, state in row:
            bar = etree.SubElement(svg, "rect", x=_num(px(start)), y=_num(y + 3),
                                   width=_num(max(0.5, px(stop) - px(start))), height=str(ROW - 6),
                                   fill=colors[state])
            bar.set("class", "state")
            etree.SubElement(bar, "title").text = f"{state} {_num(start)}-{_num(stop)} s"
    legend_x = LEFT
    for name in names:
        etree.SubElement(svg, "rect", x=str(legend_x), y=str(top + ROW * len(bands) + 6), width="10",
                         height="10", fill=colors[name])
        etree.SubElement(svg, "text", x=str(legend_x + 14), y=str(top + ROW * len(bands) + 15)).text = name
        legend_x += 14 + 7 * len(name) + 12

    pieces = curves(run)
    for index, variable in enumerate(variables):
        y0 = charts_top + index * (CHART + GAP)
        values = np.concatenate([v[:, index] for _, v in pieces]) if pieces else np.zeros(1)
        lo, hi = float(values.min()), float(values.max())
        span = (hi - lo) or 1.0
        py = lambda v: y0 + CHART - CHART * (v - lo) / span  # noqa: E731
        etree.SubElement(svg, "rect", x=str(LEFT), y=str(y0), width=str(plot_w), height=str(CHART),
                         fill="none", stroke="#999999")
        etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y0 + CHART // 2), **{"text-anchor": "end"}).text = \
            variable
        etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y0 + 10), **{"text-anchor": "end"}).text = _num(hi)
        etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y0 + CHART), **{"text-anchor": "end"}).text = \
            _num(lo)
        points = " ".join(f"{_num(px(t))},{_num(py(v))}" for times, vals in pieces
                          for t, v in zip(times, vals[:, index]))
        line = etree.SubElement(svg, "polyline", points=points, fill="none", stroke=PALETTE[0],
                                **{"stroke-width": "1.5"})
        line.set("class", "flow")
        for event in run.events:
            mark = etree.SubElement(svg, "line", x1=_num(px(event["t"])), y1=str(y0), x2=_num(px(event["t"])),
                                    y2=str(y0 + CHART), stroke="#d62728", **{"stroke-dasharray": "2,2"})
            mark.set("class", "event")
            etree.SubElement(mark, "title").text = f"{event['event']} at {event['t']:.6g} s"
    return etree.tostring(svg, xml_declaration=True, encoding="utf-8", pretty_print=True)


def write_svg(run, variables, path, title: str = "") -> None:
    """Write the picture atomically (never a half-written file)."""
    write_bytes(path, svg_bytes(run, variables, title))
