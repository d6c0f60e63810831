"""Warehouse layouts as data (``examples/warehouse/layout.yaml``) for the warehouse library.

A layout names its nodes (type, zone, level, length), the links between them
(reversible belt transfers unless listed under ``one_way``) and scenarios
(candidate locations, nodes out of order, elevator levels). ``fb_data`` gives
the data inputs of each node's FB in ``library/warehouse/``: its number (the
order of the file), length, level, up to six upstream (``FROM_k``) and
downstream (``TO_k``) neighbours. A diverter's side exit (``divert_to``) is
its ``TO_2``, as WH_DIVERTER expects.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass

from pn2plc.codegen.names import KEYWORDS
from pn2plc.io.yamldoc import Document, load_yaml_file

FB_TYPES = {"input": "WH_INPUT", "conveyor": "WH_CONVEYOR", "storage": "WH_STORAGE",
            "diverter": "WH_DIVERTER", "elevator": "WH_ELEVATOR"}
MAX_NEIGHBOURS = 6  # FROM_1..FROM_6, TO_1..TO_6 of WH_NODE
MAX_NODES = 24  # a path holds at most 24 nodes (WH_NODE's message PATH)
# A node name becomes an FB instance and part of place and transition names
# (at_X, mv_X_Y): letters and digits only, so '_' always separates two names.
NODE_NAME = re.compile(r"[A-Za-z][A-Za-z0-9]*")
RESERVED = ("MAP",)  # the location map instance of the coordination net


@dataclass(frozen=True)
class Node:
    name: str
    id: int
    type: str  # a key of FB_TYPES
    zone: str
    level: int
    length: int
    divert_at: int | None = None
    divert_to: str | None = None


@dataclass(frozen=True)
class Layout:
    name: str
    pitch: int
    nodes: tuple  # Node, in ID order
    arcs: tuple  # (from, to): an SU can go from one node to the other
    scenarios: dict  # name -> {candidates, out_of_order, elevators}

    def node(self, name: str) -> Node:
        return self._by_name()[name]

    def _by_name(self) -> dict:
        return {n.name: n for n in self.nodes}

    def upstream(self, name: str) -> list:
        return [a for a, b in self.arcs if b == name]

    def downstream(self, name: str) -> list:
        """Downstream neighbours in TO_k order; a diverter's side exit is TO_2 (TO_1 None when it has no other)."""
        node = self.node(name)
        out = [b for a, b in self.arcs if a == name]
        if node.divert_to is not None:
            out.remove(node.divert_to)
            if not out:
                out.append(None)
            out.insert(1, node.divert_to)
        return out

    def fb_data(self, name: str, pitch: bool = True) -> dict:
        """The data inputs of node ``name``'s FB."""
        node = self.node(name)
        ids = self._by_name()
        data = {"ID": node.id, "LENGTH": node.length, "LEVEL": node.level}
        for k, other in enumerate(self.upstream(name), 1):
            data[f"FROM_{k}"] = ids[other].id
        for k, other in enumerate(self.downstream(name), 1):
            data[f"TO_{k}"] = 0 if other is None else ids[other].id
        if node.type == "diverter":
            data["DIVERT_AT"] = node.divert_at
        if node.type == "elevator" and pitch:
            data["PITCH"] = self.pitch
        return data


def load_layout(path) -> Layout:
    """Read and check a layout file; every refusal names file, line, column and element."""
    return build_layout(load_yaml_file(path, what="warehouse layout"))


def build_layout(doc: Document) -> Layout:
    d = doc.data
    if not isinstance(d, dict):
        raise doc.error("a layout is a mapping with name, pitch, nodes and links")
    for key in d:
        if key not in ("name", "pitch", "nodes", "links", "one_way", "scenarios"):
            raise doc.error(f"unknown key '{key}'; allowed: name, pitch, nodes, links, one_way, scenarios",
                            (key,), key=True)
    name = d.get("name")
    if not isinstance(name, str) or not name:
        raise doc.error("'name' must be a non-empty text", ("name",))
    pitch = _positive_int(doc, d.get("pitch"), ("pitch",), "pitch")
    raw_nodes = d.get("nodes")
    if not isinstance(raw_nodes, dict) or not raw_nodes:
        raise doc.error("'nodes' must map node names to {type, zone, level, length}", ("nodes",))
    if len(raw_nodes) > MAX_NODES:
        raise doc.error(f"at most {MAX_NODES} nodes (a path message holds {MAX_NODES} nodes)", ("nodes",))
    nodes = [_node(doc, n, spec, i) for i, (n, spec) in enumerate(raw_nodes.items(), 1)]
    names = {n.name for n in nodes}
    inputs = [n for n in nodes if n.type == "input"]
    if len(inputs) != 1:
        where = ("nodes",) if not inputs else ("nodes", inputs[1].name)
        raise doc.error(f"a layout has exactly one input node, found {len(inputs)}"
                        + (f" ({', '.join(n.name for n in inputs)})" if inputs else ""), where,
                        key=bool(inputs), element=f"node '{inputs[1].name}'" if inputs else None)
    arcs = []
    for section, both in (("links", True), ("one_way", False)):
        for i, link in enumerate(d.get(section) or ()):
            where = (section, i)
            if not (isinstance(link, list) and len(link) == 2 and all(isinstance(x, str) for x in link)):
                raise doc.error("a link is a pair of node names, [A1, B1]", where, element=f"{section}[{i}]")
            for j, end in enumerate(link):
                if end not in names:
                    raise doc.error(f"node '{end}' is not in 'nodes'", where + (j,), element=f"{section}[{i}]")
            if link[0] == link[1]:
                raise doc.error("a node cannot be linked to itself", where, element=f"{section}[{i}]")
            for arc in ([tuple(link), tuple(reversed(link))] if both else [tuple(link)]):
                if arc in arcs:
                    raise doc.error(f"link {arc[0]} -> {arc[1]} is given twice", where, element=f"{section}[{i}]")
                arcs.append(arc)
    layout = Layout(name, pitch, tuple(nodes), tuple(arcs), {})
    for n in nodes:
        element = f"node '{n.name}'"
        if len(layout.upstream(n.name)) > MAX_NEIGHBOURS or len([a for a in arcs if a[0] == n.name]) > MAX_NEIGHBOURS:
            raise doc.error(f"at most {MAX_NEIGHBOURS} neighbours each way", ("nodes", n.name), element=element)
        if n.type == "diverter" and (n.name, n.divert_to) not in arcs:
            raise doc.error(f"divert_to: '{n.divert_to}' is not a downstream neighbour",
                            ("nodes", n.name, "divert_to"), element=element)
    _check_generated_names(doc, layout)
    scenarios = {}
    for sname, raw in (d.get("scenarios") or {}).items():
        scenarios[sname] = _scenario(doc, layout, sname, raw)
    return Layout(name, pitch, tuple(nodes), tuple(arcs), scenarios)


def _check_generated_names(doc, layout) -> None:
    """Refuse a layout whose coordination net would name two places, transitions or instances alike
    (IEC identifiers ignore case)."""
    from pn2plc.sim.warehouse_net import MAX_ROUTES, coordination_net, routes  # built from a checked layout

    if len(routes(layout, refuse=False)) > MAX_ROUTES:
        raise doc.error(f"more than {MAX_ROUTES} routes from the input point to the storage locations "
                        "(the coordination net has a transition per route)", ("links",))
    net = coordination_net(layout)
    for kind, names in (("place", [p["name"] for p in net["places"]]),
                        ("transition", [t["name"] for t in net["transitions"]]),
                        ("instance", list(net["instances"]))):
        twice = [n for n, count in Counter(n.upper() for n in names).items() if count > 1]
        if twice:
            clash = sorted(n for n in names if n.upper() == twice[0])
            node = next((nd.name for nd in reversed(layout.nodes)
                         if any(nd.name.upper() in c.upper().split("_") for c in clash)), None)
            raise doc.error(f"the net would name two {kind}s {' and '.join(clash)}",
                            ("nodes", node) if node else ("nodes",), key=node is not None,
                            element=f"node '{node}'" if node else None)


def _node(doc, name, spec, number) -> Node:
    element = f"node '{name}'"
    where = ("nodes", name)
    if not isinstance(name, str) or not NODE_NAME.fullmatch(name):
        raise doc.error("a node name is a letter followed by letters and digits", where, key=True, element=element)
    if name.upper() in KEYWORDS or name.upper() in RESERVED:
        raise doc.error("a node name cannot be an IEC keyword or standard name, nor MAP", where, key=True,
                        element=element)
    if not isinstance(spec, dict):
        raise doc.error("a node is {type, zone, level, length}", where, element=element)
    allowed = ("type", "zone", "level", "length", "divert_at", "divert_to")
    for key in spec:
        if key not in allowed:
            raise doc.error(f"unknown key '{key}'; allowed: {', '.join(allowed)}", where + (key,), key=True,
                            element=element)
    if spec.get("type") not in FB_TYPES:
        raise doc.error(f"type must be one of {', '.join(FB_TYPES)}", where + ("type",), element=element)
    divert_at = divert_to = None
    if spec["type"] == "diverter":
        divert_at = _positive_int(doc, spec.get("divert_at"), where + ("divert_at",), "divert_at", element)
        divert_to = spec.get("divert_to")
        if not isinstance(divert_to, str):
            raise doc.error("a diverter names its side exit: divert_to: <node>", where, element=element)
    elif "divert_at" in spec or "divert_to" in spec:
        raise doc.error("divert_at and divert_to are for diverters", where, element=element)
    return Node(name, number, spec["type"], str(spec.get("zone", "")),
                _positive_int(doc, spec.get("level"), where + ("level",), "level", element),
                _positive_int(doc, spec.get("length"), where + ("length",), "length", element),
                divert_at, divert_to)


def _scenario(doc, layout, name, raw) -> dict:
    element = f"scenario '{name}'"
    where = ("scenarios", name)
    names = {n.name: n for n in layout.nodes}
    if not isinstance(raw, dict):
        raise doc.error("a scenario is {candidates, out_of_order, elevators}", where, element=element)
    out = {"candidates": [], "out_of_order": [], "elevators": {}}
    for key, value in raw.items():
        if key not in out:
            raise doc.error(f"unknown key '{key}'; allowed: candidates, out_of_order, elevators", where + (key,),
                            key=True, element=element)
        if key == "elevators":
            if not isinstance(value, dict):
                raise doc.error("elevators maps elevator names to the level their car stands at", where + (key,),
                                element=element)
            items = list(value.items())
            for k, level in items:
                _positive_int(doc, level, where + (key, k), f"the level of '{k}'", element)
        else:
            if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
                raise doc.error(f"{key} is a list of node names", where + (key,), element=element)
            items = list(enumerate(value))
        for k, item in items:
            node = k if key == "elevators" else item
            if node not in names:
                raise doc.error(f"node '{node}' is not in 'nodes'", where + (key, k), element=element)
            if key == "elevators" and names[node].type != "elevator":
                raise doc.error(f"'{node}' is not an elevator", where + (key, k), element=element)
            if key == "candidates" and names[node].type != "storage":
                raise doc.error(f"'{node}' is not a storage location", where + (key, k), element=element)
            if key != "elevators" and node in value[:k]:
                raise doc.error(f"'{node}' is listed twice", where + (key, k), element=element)
        if key == "candidates" and len(value) > 8:
            raise doc.error("at most 8 candidates (CAND_1..CAND_8 of WH_INPUT)", where + (key,), element=element)
        out[key] = dict(value) if key == "elevators" else list(value)
    return out


def _positive_int(doc, value, where, what, element=None) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 < value <= 32767:
        raise doc.error(f"{what} must be a whole number from 1 to 32767", where, element=element)
    return value
