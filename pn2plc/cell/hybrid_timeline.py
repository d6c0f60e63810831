"""The timeline of one hybrid resource run, as deterministic SVG.

Top: one row per concurrent part of the resource, its current state as
coloured bands (a closed-loop run of a cell, :func:`cell_svg_bytes`: first a
Gantt row per task instance, then this for every resource instance). Below: one chart per continuous variable (position,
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
    px = _abscissa(end)
    bands = state_bands(run)
    top = 30
    charts_top = top + ROW * len(bands) + GAP
    height = charts_top + (CHART + GAP) * len(variables) + 20
    svg = _canvas(height, title or f"{run.instance}: states and continuous state over time")
    time_grid(svg, px, end, top, height)
    colors = _colors(state for row in bands for _, _, state in row)
    for part, row in enumerate(bands):
        _band_row(svg, top + part * ROW, f"{run.instance} part {part + 1}", row, colors, px)
    _legend(svg, top + ROW * len(bands) + 6, colors)
    pieces = curves(run)
    marks = [(event["t"], f"{event['event']} at {event['t']:.6g} s") for event in run.events]
    for index, variable in enumerate(variables):
        _chart(svg, charts_top + index * (CHART + GAP), variable, pieces, index, px, marks)
    return etree.tostring(svg, xml_declaration=True, encoding="utf-8", pretty_print=True)


def cell_svg_bytes(result, title: str = "") -> bytes:
    """The picture of a closed-loop run of a cell (:class:`pn2plc.sim.cell_plant.CellRun`).

    One Gantt row per task instance (its phases), then per resource instance a
    row of states per concurrent part and, for a hybrid one, a chart per
    continuous variable; every event of the instance the program was told of is
    marked where it happened (dashed red, with its name and both instants).
    """
    end = result.seconds or 1.0
    px = _abscissa(end)
    instances = result.plant.instances
    marks_of: dict = {name: [] for name in instances}
    for at, shown, name, event, _ in result.plant.presented:
        marks_of[name].append((at, f"{name} {event} at {at:.6g} s (program: {shown:.6g} s)"))
    top = 30
    layout, y = [], top + ROW * len(result.phases) + GAP // 2
    for name, instance in instances.items():
        bands = state_bands(instance)
        variables = instance.variables
        layout.append((name, instance, bands, y))
        y += ROW * len(bands) + (GAP if variables else GAP // 2) + (CHART + GAP) * len(variables)
    height = y + 20
    svg = _canvas(height, title or "the cell over time")
    time_grid(svg, px, end, top, height)
    phases = [[(start, stop, phase) for (start, phase), (stop, _) in zip(rows, rows[1:] + [(end, None)])]
              for rows in result.phases.values()]
    phase_colors = _colors(phase for row in phases for _, _, phase in row)
    for index, (label, row) in enumerate(zip(result.phases, phases)):
        _band_row(svg, top + index * ROW, label, row, phase_colors, px, kind="phase")
    for name, instance, bands, y0 in layout:
        colors = _colors(state for row in bands for _, _, state in row)
        for part, row in enumerate(bands):
            _band_row(svg, y0 + part * ROW, f"{name} part {part + 1}" if len(bands) > 1 else name, row, colors, px)
            for at, text in marks_of[name]:
                tick = etree.SubElement(svg, "line", x1=_num(px(at)), y1=_num(y0 + part * ROW), x2=_num(px(at)),
                                        y2=_num(y0 + (part + 1) * ROW), stroke="#d62728")
                tick.set("class", "event")
                etree.SubElement(tick, "title").text = text
        if instance.variables:
            charts_top = y0 + ROW * len(bands) + GAP
            _legend(svg, y0 + ROW * len(bands) + 6, colors)
            pieces = curves(instance)
            for index, variable in enumerate(instance.variables):
                _chart(svg, charts_top + index * (CHART + GAP), f"{name}.{variable}", pieces, index, px,
                       marks_of[name])
    return etree.tostring(svg, xml_declaration=True, encoding="utf-8", pretty_print=True)


def _abscissa(end: float):
    plot_w = WIDTH - LEFT - RIGHT
    return lambda t: LEFT + plot_w * (t / end if end else 0.0)


def _canvas(height: int, title: str):
    svg = etree.Element(f"{{{SVG_NS}}}svg", nsmap={None: SVG_NS}, width=str(WIDTH), height=str(height),
                        viewBox=f"0 0 {WIDTH} {height}")
    svg.set("font-family", "sans-serif")
    svg.set("font-size", "11")
    etree.SubElement(svg, "rect", x="0", y="0", width=str(WIDTH), height=str(height), fill="white")
    etree.SubElement(svg, "text", x=str(LEFT), y="18", **{"font-size": "13"}).text = title
    return svg


def _colors(names) -> dict:
    ordered = sorted(set(names))
    return {name: PALETTE[i % len(PALETTE)] for i, name in enumerate(ordered)}


def _band_row(svg, y, label, row, colors, px, kind: str = "state") -> None:
    etree.SubElement(svg, "text", x=str(LEFT - 6), y=_num(y + ROW * 0.7), **{"text-anchor": "end"}).text = label
    for start, stop, state in row:
        bar = etree.SubElement(svg, "rect", x=_num(px(start)), y=_num(y + 3),
                               width=_num(max(0.5, px(stop) - px(start))), height=str(ROW - 6), fill=colors[state])
        bar.set("class", kind)
        etree.SubElement(bar, "title").text = f"{state} {_num(start)}-{_num(stop)} s"
        if px(stop) - px(start) > 6 * len(state) + 6:  # named in the bar where it fits
            etree.SubElement(svg, "text", x=_num(px(start) + 3), y=_num(y + ROW * 0.68), fill="white",
                             **{"font-size": "9"}).text = state


def _legend(svg, y, colors) -> None:
    x = LEFT
    for name, color in colors.items():
        etree.SubElement(svg, "rect", x=str(x), y=str(y), width="10", height="10", fill=color)
        etree.SubElement(svg, "text", x=str(x + 14), y=str(y + 9)).text = name
        x += 14 + 7 * len(name) + 12


def _chart(svg, y0, label, pieces, index, px, marks) -> None:
    """One continuous variable: its exact flow as a polyline, a dashed mark per event."""
    plot_w = WIDTH - LEFT - RIGHT
    values = np.concatenate([v[:, index] for _, v in pieces]) if pieces else np.zeros(1)
    lo, hi = float(values.min()), float(values.max())
    span = (hi - lo) or 1.0
    py = lambda v: y0 + CHART - CHART * (v - lo) / span  # noqa: E731
    etree.SubElement(svg, "rect", x=str(LEFT), y=str(y0), width=str(plot_w), height=str(CHART),
                     fill="none", stroke="#999999")
    etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y0 + CHART // 2), **{"text-anchor": "end"}).text = label
    etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y0 + 10), **{"text-anchor": "end"}).text = _num(hi)
    etree.SubElement(svg, "text", x=str(LEFT - 6), y=str(y0 + CHART), **{"text-anchor": "end"}).text = _num(lo)
    points = " ".join(f"{_num(px(t))},{_num(py(v))}" for times, vals in pieces for t, v in zip(times, vals[:, index]))
    line = etree.SubElement(svg, "polyline", points=points, fill="none", stroke=PALETTE[0], **{"stroke-width": "1.5"})
    line.set("class", "flow")
    for at, text in marks:
        mark = etree.SubElement(svg, "line", x1=_num(px(at)), y1=str(y0), x2=_num(px(at)), y2=str(y0 + CHART),
                                stroke="#d62728", **{"stroke-dasharray": "2,2"})
        mark.set("class", "event")
        etree.SubElement(mark, "title").text = text


def write_svg(run, variables, path, title: str = "") -> None:
    """Write the picture atomically (never a half-written file)."""
    write_bytes(path, svg_bytes(run, variables, title))


def write_cell_svg(result, path, title: str = "") -> None:
    """Write the picture of a closed-loop run of a cell atomically."""
    write_bytes(path, cell_svg_bytes(result, title))
