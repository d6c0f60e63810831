"""The coordination net of a warehouse layout: missions and SU moves over the cyber-physical FBs.

``coordination_net(layout)`` gives the net.yaml document (``examples/warehouse/net.yaml``
is its output for the Salerno layout).

Routes. The net knows every route an SU can be given: the simple paths from
the input point to each storage location (``routes``, numbered 1..R in a fixed
order). The state of an SU on its way is the node it is on and the rest of its
route; routes that go on alike from some node share that state, so each
*route rest* (a suffix of a route, at least two nodes long) has one place
``R<n>_<X>`` (an SU on X with this rest ahead of it, ``n`` the first route
with that rest) and one hand-over place ``R<n>_<X>_<Y>`` (it is being handed
from X to Y). Per hand-over two transitions:

- ``GO_R<n>_<X>_<Y>`` (controllable) requests ``X.DELIVER<k>`` (Y is X's
  ``TO_<k>``), guarded by ``X.NEXT_<k>`` (the FB's route agrees);
- ``END_R<n>_<X>_<Y>`` (uncontrollable) fires on ``X.DELIVER<k>OK``: the
  tracking data has moved to Y. At a storage location the SU is stored
  (``at_<L>``) until ``RETRIEVED_<L>``. Every route through X -> Y has such a
  transition on the same completion, which pulses for one scan; they read it
  as a level (``edge: level``), so only the one whose hand-over place is
  marked fires and the others raise no FAULT (a completion with no hand-over
  marked is not detected as one, the price of sharing it).

A mission: ``ADMIT`` lets the infeed put an SU onto the input point, ``ARRIVE``
(its RFID reader identified it), ``REQ_SEARCH`` / ``END_SEARCH`` (the path
search; ``RETRY_SEARCH`` when it found no path), then the net reads which
route the search chose and locks it: the input point's FB marks the nodes of
its route (``PLAN_k``: it goes on to ``TO_k``, ``PLAN_END``: it ends here),
and where routes part the net follows that mark (``PICK_...`` to a place
``via_R<n>_<X>``, the route is known as far as X), until ``RESERVE_R<n>``
names one route and puts the SU on it.
Start-up: the nodes join the location map one after the other (``INIT_X`` requests
X.INIT, ``JOINED_X`` on its INITOK), then ``READY`` opens the input point.

Segments. The constraint ``seg_X`` of every node but the input point counts
the places that hold X, and keeps that count at most 1; its monitor place is
X's reservation. What a place holds is the reservation policy:

- ``reserve="path"`` (the default, route locking with release behind): an SU
  holds the whole rest of its route, so ``RESERVE_R<n>`` takes every segment
  of route n at once, and each ``END`` gives back the segment the SU left. An
  SU on its way never waits for a segment another SU holds, so no two SUs
  can wait for each other: deadlock-free by construction;
- ``reserve="next"`` (the construction before it): an SU holds the node it is
  on, and the next one while it is handed over. Two SUs meeting head-on (each
  on the segment the other needs next) wait for ever.

``in_flight`` bounds the SUs admitted and not yet stored (place
``in_flight``, the work in progress of the handling system): it keeps the
state space small enough to prove, and under ``reserve="next"`` it is what
makes a head-on meeting a total deadlock (nothing else can move).

A stored SU keeps its location's segment (``at_<L>``) where routes go on
through the location (A4, C3 of the Salerno layout), so that no route is
locked through it; on a location no route passes (a leaf) it leaves the net
when it is stored (``hold_leaves=True`` keeps those too): the search never
offers a booked or occupied location, so the FBs keep a second SU off it. The
net then has 2^(leaves) fewer markings, and it loses no deadlock: a dead
marking of the net with leaves held has no SU stored on a leaf (its
``RETRIEVED`` could fire), so it is a reachable dead marking of this one.
"""

from __future__ import annotations

import networkx as nx

from pn2plc.errors import Pn2plcError
from pn2plc.sim.warehouse_layout import FB_TYPES, Layout

RESERVE_POLICIES = ("path", "next")
DEFAULT_IN_FLIGHT = 2
MAX_ROUTES = 256  # each has a RESERVE transition and a place per node


def routes(layout: Layout, refuse: bool = True) -> list:
    """Every simple path (a tuple of node names) from the input point to a storage location, in a fixed order:
    by location (layout order), then length, then node numbers. More than ``MAX_ROUTES`` are refused, or
    with ``refuse=False`` the enumeration stops at the first route beyond them."""
    entry = _entry(layout)
    graph = nx.DiGraph()
    graph.add_nodes_from(n.name for n in layout.nodes)
    graph.add_edges_from(layout.arcs)
    ids = {n.name: n.id for n in layout.nodes}
    found = []
    for node in layout.nodes:
        if node.type != "storage":
            continue
        paths = []
        for path in nx.all_simple_paths(graph, entry, node.name):
            paths.append(tuple(path))
            if len(found) + len(paths) > MAX_ROUTES:
                if not refuse:
                    return found + paths
                raise Pn2plcError(f"layout '{layout.name}' has more than {MAX_ROUTES} routes from {entry} to its "
                                  "storage locations; the coordination net has one transition per route")
        found += sorted(paths, key=lambda p: (len(p), [ids[x] for x in p]))
    return found


def coordination_net(layout: Layout, reserve: str = "path", in_flight: int = DEFAULT_IN_FLIGHT,
                     hold_leaves: bool = False) -> dict:
    if reserve not in RESERVE_POLICIES:
        raise ValueError(f"reserve must be one of {RESERVE_POLICIES}, not {reserve!r}")
    if in_flight < 1:
        raise ValueError("in_flight must be at least 1")
    entry = _entry(layout)
    all_routes = routes(layout)
    rests = _rests(all_routes)  # rest of a route -> number of the first route with it

    def at(rest):
        return f"R{rests[rest]}_{rest[0]}"

    def handing(rest):
        return f"R{rests[rest]}_{rest[0]}_{rest[1]}"

    def arrival(rest):
        """The place an SU handed over along ``rest`` comes to: the next rest, or stored (None: it leaves the net)."""
        if len(rest) > 2:
            return at(rest[1:])
        return f"at_{rest[1]}" if rest[1] in storage else None

    ordered = sorted(rests, key=lambda r: (rests[r], -len(r)))  # each route's rests in travel order
    leaves = {n.name for n in layout.nodes if n.type == "storage" and not any(
        n.name in r[:-1] for r in rests)}  # no route goes on from them
    storage = [n.name for n in layout.nodes if n.type == "storage" and (hold_leaves or n.name not in leaves)]
    places = [{"name": "boot", "marking": 1, "label": "start-up"}]
    places += [{"name": f"joining_{n.name}"} for n in layout.nodes]
    places += [{"name": f"joined_{n.name}"} for n in layout.nodes]
    places += [{"name": "A1_clear", "label": "the input point can take an SU"},
               {"name": "in_flight", "marking": in_flight,
                "label": "SUs that may still be admitted (a stored SU gives its place back)"},
               {"name": "infeed_open", "label": "the infeed may bring the next SU"},
               {"name": "waiting", "label": "an SU on the input point, identified"},
               {"name": "searching", "label": "path search running"},
               {"name": "routed", "label": "an SU on the input point with the route its search chose"}]
    number = {route: n for n, route in enumerate(all_routes, 1)}
    for _start, _choice, goal, whole in _choices(all_routes):
        if not whole:
            places.append({"name": _via(goal, number), "label": f"the route chosen begins {' - '.join(goal)}"})
    for rest in ordered:
        places.append({"name": at(rest), "label": f"an SU on {rest[0]}, ahead: {' - '.join(rest[1:])}"})
        places.append({"name": handing(rest), "label": f"an SU handed from {rest[0]} to {rest[1]}, "
                                                       f"ahead: {' - '.join(rest[2:]) or 'stored there'}"})
    places += [{"name": f"at_{x}", "label": f"an SU stored on {x}"} for x in storage]
    clear = "A1_clear"
    transitions = []
    before = "boot"
    for n in layout.nodes:  # one after the other: 2n start-up states instead of 2^n orders of INITOK
        transitions.append({"name": f"INIT_{n.name}", "pre": {before: 1}, "post": {f"joining_{n.name}": 1},
                            "request": f"{n.name}.INIT"})
        transitions.append({"name": f"JOINED_{n.name}", "kind": "uncontrollable", "pre": {f"joining_{n.name}": 1},
                            "post": {f"joined_{n.name}": 1}, "event": f"{n.name}.INITOK"})
        before = f"joined_{n.name}"
    transitions += [
        {"name": "READY", "pre": {before: 1}, "post": {clear: 1}},
        {"name": "ADMIT", "pre": {clear: 1, "in_flight": 1}, "post": {"infeed_open": 1}},
        {"name": "ARRIVE", "kind": "uncontrollable", "pre": {"infeed_open": 1}, "post": {"waiting": 1},
         "event": f"{entry}.OCCUPIED"},
        {"name": "REQ_SEARCH", "pre": {"waiting": 1}, "post": {"searching": 1},
         "request": f"{entry}.REQ_SEARCH"},
        {"name": "END_SEARCH", "kind": "uncontrollable", "pre": {"searching": 1}, "post": {"routed": 1},
         "event": f"{entry}.SEARCHOK"},
        {"name": "RETRY_SEARCH", "pre": {"routed": 1}, "post": {"waiting": 1}, "guard": f"{entry}.NO_ROUTE"},
    ]
    for start, choice, goal, whole in _choices(all_routes):
        u = start[-1]
        guard = f"{u}.PLAN_END" if choice is None else f"{u}.PLAN_{layout.downstream(u).index(choice) + 1}"
        pre = {"routed" if len(start) == 1 else _via(start, number): 1}
        if whole:  # the choice names a route: lock all of it
            transitions.append({"name": f"RESERVE_R{number[goal]}", "pre": pre, "post": {at(goal): 1},
                                "guard": guard, "label": " - ".join(goal)})
        else:
            transitions.append({"name": f"PICK_{_via(goal, number)}", "pre": pre, "post": {_via(goal, number): 1},
                                "guard": guard})
    for rest in ordered:
        u, v = rest[0], rest[1]
        k = layout.downstream(u).index(v) + 1
        transitions.append({"name": f"GO_{handing(rest)}", "pre": {at(rest): 1}, "post": {handing(rest): 1},
                            "request": f"{u}.REQ_DELIVER{k}", "guard": f"{u}.NEXT_{k}"})
    for rest in ordered:
        u, v = rest[0], rest[1]
        k = layout.downstream(u).index(v) + 1
        post = {arrival(rest): 1} if arrival(rest) else {}
        if u == entry:
            post[clear] = 1
        if len(rest) == 2:
            post["in_flight"] = 1
        # the routes through u -> v share the completion; only the one marked fires, and the others are
        # not faults: 'level' on a pulse that lasts one scan
        transitions.append({"name": f"END_{handing(rest)}", "kind": "uncontrollable", "pre": {handing(rest): 1},
                            "post": post, "event": f"{u}.DELIVER{k}OK", "edge": "level"})
    for x in storage:
        transitions.append({"name": f"RETRIEVED_{x}", "kind": "uncontrollable",
                            "pre": {f"at_{x}": 1}, "post": {}, "event": f"{x}.RETRIEVED"})
    held = {n.name: [] for n in layout.nodes}  # node -> the places that hold its segment
    for rest in ordered:
        for place, nodes in ((at(rest), rest if reserve == "path" else rest[:1]),
                             (handing(rest), rest if reserve == "path" else rest[:2])):
            for x in nodes:
                held[x].append(place)
    for x in storage:
        held[x].append(f"at_{x}")
    constraints = [{"name": f"seg_{n.name}", "expr": " + ".join(held[n.name]) + " <= 1"}
                   for n in layout.nodes if n.name != entry and held[n.name]]
    instances = {"MAP": {"type": "WH_MAP", "call": "always"}}
    for n in layout.nodes:
        instances[n.name] = {"type": FB_TYPES[n.type], "map": "MAP", **layout.fb_data(n.name)}
    return {"name": "warehouse", "places": places, "transitions": transitions, "constraints": constraints,
            "instances": instances}


def _entry(layout: Layout) -> str:
    return next(n for n in layout.nodes if n.type == "input").name


def _choices(all_routes: list) -> list:
    """How the net tells which route the input point chose, reading its nodes' PLAN_k / PLAN_END.

    In the tree of the routes' beginnings, a choice is needed only where they
    part: at the input point and at every beginning with two ways on (one of
    them may be "the route ends here"). Each item is (beginning, choice, goal,
    whole): at the last node of ``beginning`` the route goes on to node
    ``choice`` (None: it ends there) and then without a choice to ``goal``, a
    whole route (``whole``) or the next beginning that parts again.
    """
    ways = {}  # beginning -> the next nodes (None: a route ends there), in route order
    for route in all_routes:
        for i in range(1, len(route) + 1):
            way = ways.setdefault(route[:i], [])
            nxt = route[i] if i < len(route) else None
            if nxt not in way:
                way.append(nxt)
    starts = [b for b in ways if len(b) == 1 or len(ways[b]) > 1]
    out = []
    for start in starts:
        for choice in ways[start]:
            goal = start if choice is None else start + (choice,)
            while choice is not None and len(ways[goal]) == 1:
                if ways[goal][0] is None:
                    break
                goal += (ways[goal][0],)
            out.append((start, choice, goal, choice is None or len(ways[goal]) == 1))
    return out


def _via(beginning: tuple, number: dict) -> str:
    """The place of a route chosen as far as ``beginning`` (named after the first route with it)."""
    first = min(n for route, n in number.items() if route[:len(beginning)] == beginning)
    return f"via_R{first}_{beginning[-1]}"


def _rests(all_routes: list) -> dict:
    """Each rest of a route (a suffix of two nodes or more) -> the number of the first route that has it."""
    out = {}
    for n, route in enumerate(all_routes, 1):
        for i in range(len(route) - 1):
            out.setdefault(route[i:], n)
    return out


def net_text(layout: Layout, source: str, **options) -> str:
    """net.yaml text (deterministic), with a header naming the layout it comes from."""
    import yaml

    header = (f"# Generated from {source} by pn2plc.sim.warehouse_net (see examples/warehouse/README.md);\n"
              "# edit the layout and regenerate: python examples/warehouse/build_net.py\n")
    return header + yaml.safe_dump(coordination_net(layout, **options), sort_keys=False,
                                   default_flow_style=None, width=110)
