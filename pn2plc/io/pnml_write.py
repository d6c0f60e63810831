"""Write a PetriNet as PNML: the 2009 grammar, type ``ptnet``, one page.

Other tools see a plain P/T net (names, markings, weights, positions). What a
P/T net cannot say - kinds, bindings, priorities, timing, constraints,
instances, monitor places - goes in one ``<toolspecific tool="pn2plc">`` block
on the net, which pn2plc reads back, so a round trip gives an equal model.

Ids: a node's label when it is a valid XML id (a PNML import keeps the
original id there), else its name when valid, else ``p<i>``/``t<i>``; always
unique in the document. Output is deterministic: same net, same bytes.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping

import numpy as np
from lxml import etree

from pn2plc import __version__
from pn2plc.atomic import write_bytes
from pn2plc.io.pnml_read import PN2PLC_TOOL, PNML_NAMESPACE
from pn2plc.errors import Pn2plcError
from pn2plc.model import HOLD, MONITOR, RISING, PetriNet, format_duration

PNML_NS = PNML_NAMESPACE
PTNET_TYPE = "http://www.pnml.org/version-2009/grammar/ptnet"
TOOLSPECIFIC_FORMAT = "1"

# xs:ID is an NCName: no colon, starts with a letter or underscore.
_NCNAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")
_GRID_X, _GRID_Y = 90.0, 80.0


def _q(tag: str) -> str:
    return f"{{{PNML_NS}}}{tag}"


def _number(value: float) -> str:
    """An xs:decimal (no exponent) that reads back to the same float."""
    value = float(value)
    if value.is_integer():
        return str(int(value))
    return np.format_float_positional(value, trim="-")


def _assign_ids(net: PetriNet):
    taken: set[str] = set()

    def pick(candidates, fallback):
        for candidate in candidates:
            if candidate and _NCNAME.match(candidate) and candidate not in taken:
                taken.add(candidate)
                return candidate
        name, k = fallback, 2
        while name in taken:
            name = f"{fallback}_{k}"
            k += 1
        taken.add(name)
        return name

    place_ids = {p.name: pick((p.label, p.name), f"p{i + 1}") for i, p in enumerate(net.places)}
    transition_ids = {t.name: pick((t.label, t.name), f"t{i + 1}") for i, t in enumerate(net.transitions)}
    return place_ids, transition_ids, pick


def auto_layout(net: PetriNet, known: Mapping | None = None) -> dict:
    """Positions for nodes that have none: layers by distance from the marked places.

    Deterministic (declaration order breaks ties); nodes with a known position
    keep it, new ones go below them."""
    known = dict(known or {})
    places = net.place_names
    succ: dict[str, list[str]] = {n: [] for n in places + net.transition_names}
    for t in net.transitions:
        for p in t.pre:
            succ[p].append(t.name)
        for p in t.post:
            succ[t.name].append(p)
    level: dict[str, int] = {}
    order = [p.name for p in net.places if p.marking > 0] + places + net.transition_names
    for start in order:
        if start in level:
            continue
        base = max(level.values(), default=-1) + 1 if level else 0
        frontier = [start]
        level[start] = base
        while frontier:
            nxt = []
            for node in frontier:
                for other in succ[node]:
                    if other not in level:
                        level[other] = level[node] + 1
                        nxt.append(other)
            frontier = nxt
    top = max((y for _, y in known.values()), default=-_GRID_Y) + _GRID_Y
    column: dict[int, int] = {}
    out = dict(known)
    for node in places + net.transition_names:
        if node in out:
            continue
        row = level[node]
        col = column.get(row, 0)
        column[row] = col + 1
        out[node] = (40.0 + col * _GRID_X, top + row * _GRID_Y)
    return out


def _layout_from(graphics) -> dict:
    if graphics is None:
        return {}
    layout = getattr(graphics, "layout", graphics)
    if not isinstance(layout, Mapping):
        raise TypeError("graphics must map node names to (x, y) positions")
    return {str(k): (float(v[0]), float(v[1])) for k, v in layout.items()}


def pnml_bytes(net: PetriNet, graphics=None) -> bytes:
    """The PNML document for ``net`` as bytes (what :func:`write_pnml` writes)."""
    try:
        return _document(net, graphics)
    except ValueError as exc:  # lxml refuses text XML cannot carry (control characters, NUL)
        raise Pn2plcError(f"the net cannot be written as XML: {exc}", file=net.source) from None


def _document(net: PetriNet, graphics) -> bytes:
    place_ids, transition_ids, pick = _assign_ids(net)
    known = {k: v for k, v in _layout_from(graphics).items() if k in place_ids or k in transition_ids}
    foreign = getattr(graphics, "toolspecific", None) or {}
    layout = auto_layout(net, known)
    net_id = pick((net.name,), "net")
    page_id = pick(("page",), "page")

    root = etree.Element(_q("pnml"), nsmap={None: PNML_NS})
    net_el = etree.SubElement(root, _q("net"), id=net_id, type=PTNET_TYPE)
    _text_label(net_el, "name", net.name)
    page = etree.SubElement(net_el, _q("page"), id=page_id)
    for p in net.places:
        el = etree.SubElement(page, _q("place"), id=place_ids[p.name])
        _text_label(el, "name", p.name)
        _position(el, layout[p.name])
        if p.marking > 0:  # PNML markings are natural numbers; a negative one lives in the tool block
            _text_label(el, "initialMarking", str(p.marking))
        _foreign(el, foreign.get(p.name, ()))
    for t in net.transitions:
        el = etree.SubElement(page, _q("transition"), id=transition_ids[t.name])
        _text_label(el, "name", t.name)
        _position(el, layout[t.name])
        _foreign(el, foreign.get(t.name, ()))
    for t in net.transitions:
        tid = transition_ids[t.name]
        for side, arcs in (("pre", t.pre), ("post", t.post)):
            for place, weight in arcs.items():
                pid = place_ids[place]
                source, target = (pid, tid) if side == "pre" else (tid, pid)
                arc = etree.SubElement(page, _q("arc"), id=pick((f"{source}_{target}",), f"a_{source}_{target}"),
                                       source=source, target=target)
                if weight != 1:
                    _text_label(arc, "inscription", str(weight))
    net_el.append(_toolspecific(net, place_ids, transition_ids))
    body = etree.tostring(root, encoding="UTF-8", pretty_print=True)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + body


def write_pnml(net: PetriNet, path, graphics=None) -> None:
    """Write ``net`` to ``path`` atomically.

    ``graphics`` maps node names to (x, y), or is the PnmlDocument the net was read
    from (its layout, and other tools' data on nodes that still exist, are kept);
    missing positions are laid out automatically."""
    write_bytes(path, pnml_bytes(net, graphics))


def _foreign(parent, blocks):
    """Other tools' data on a node, kept as it was read (PNML asks tools to keep it)."""
    for block in blocks:
        element = etree.fromstring(block, etree.XMLParser(resolve_entities=False, no_network=True))
        for e in element.iter():
            if isinstance(e.tag, str) and etree.QName(e).namespace is None:
                e.tag = _q(e.tag)
        parent.append(element)


def _text_label(parent, tag, text):
    label = etree.SubElement(parent, _q(tag))
    etree.SubElement(label, _q("text")).text = text
    return label


def _position(parent, xy):
    graphics = etree.SubElement(parent, _q("graphics"))
    etree.SubElement(graphics, _q("position"), x=_number(xy[0]), y=_number(xy[1]))


def _toolspecific(net: PetriNet, place_ids, transition_ids):
    tool = etree.Element(_q("toolspecific"), tool=PN2PLC_TOOL, version=__version__)
    net_attrs = {"name": net.name, "format": TOOLSPECIFIC_FORMAT}
    if net.on_fault != HOLD:  # the default is left out, as net.yaml does
        net_attrs["on_fault"] = net.on_fault
    etree.SubElement(tool, _q("net"), net_attrs)
    for p in net.places:
        attrs = {"id": place_ids[p.name], "name": p.name}
        if p.label is not None:
            attrs["label"] = p.label
        attrs["kind"] = p.kind
        if p.kind == MONITOR and p.constraint:
            attrs["constraint"] = p.constraint
        if p.switch:
            attrs["switch"] = p.switch
        if p.marking < 0:
            attrs["marking"] = str(p.marking)
        etree.SubElement(tool, _q("place"), attrs)
    for t in net.transitions:
        attrs = {"id": transition_ids[t.name], "name": t.name}
        if t.label is not None:
            attrs["label"] = t.label
        attrs["kind"] = t.kind
        if t.priority is not None:
            attrs["priority"] = str(t.priority)
        if t.delay_ms is not None:
            attrs["delay"] = format_duration(t.delay_ms)
        if t.edge != RISING:
            attrs["edge"] = t.edge
        if t.requests:  # several FB inputs: space-separated (INST.PIN never holds a space)
            attrs["request"] = " ".join(t.requests)
        for key in ("guard", "event", "signal"):
            value = getattr(t, key)
            if value:
                attrs[key] = value
        if not t.observable:
            attrs["observable"] = "false"
        etree.SubElement(tool, _q("transition"), attrs)
    for c in net.constraints:
        attrs = {"name": c.name, "bound": str(c.bound)}
        if c.switch:
            attrs["switch"] = c.switch
        if c.text:
            attrs["text"] = c.text
        el = etree.SubElement(tool, _q("constraint"), attrs)
        for place, coeff in c.coeffs.items():
            etree.SubElement(el, _q("term"), place=place_ids[place], coeff=str(coeff))
    if net.instances:
        etree.SubElement(tool, _q("instances")).text = json.dumps(
            _plain(net.instances), ensure_ascii=False)
    return tool


def _plain(value):
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)


__all__ = ["write_pnml", "pnml_bytes", "auto_layout", "PNML_NS", "PTNET_TYPE"]
