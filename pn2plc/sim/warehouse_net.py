"""The coordination net of a warehouse layout: missions and SU moves over the cyber-physical FBs.

``coordination_net(layout)`` gives the net.yaml document (``examples/warehouse/net.yaml``
is its output for the Salerno layout). Per node X a place ``at_X`` (an SU is
tracked on X), per link u -> v a place ``mv_u_v`` (an SU is being handed over)
and two transitions:

- ``GO_u_v`` (controllable) requests ``u.DELIVER<k>`` (v is u's ``TO_<k>``),
  guarded by ``u.NEXT_<k>``: the SU on u waits at its end and its route, chosen
  by the input point's search, goes on to v;
- ``END_u_v`` (uncontrollable) fires on ``u.DELIVER<k>OK``: the tracking data
  has moved to v.

A mission: ``ADMIT`` lets the infeed put an SU onto the input point, ``ARRIVE``
(its RFID reader identified it), ``REQ_SEARCH`` / ``END_SEARCH`` (the path
search; ``RETRY_SEARCH`` when it found no path, e.g. every location was
taken), then the moves, and ``RETRIEVED_X`` when a stored SU is taken away.
Start-up: ``START`` requests INIT of every node (each joins the location map),
``JOINED_X`` on its INITOK, ``READY`` opens the input point.

The constraint ``seg_X: at_X + sum of mv_*_X + sum of mv_X_* <= 1`` of every
node but the input point keeps two SUs off one segment: the supervisor's
monitor on X lets an SU start towards X only while X holds none and none is
entering or leaving it (the input point holds one SU by its own place
``A1_clear``).
"""

from __future__ import annotations

from pn2plc.sim.warehouse_layout import FB_TYPES, Layout


def coordination_net(layout: Layout) -> dict:
    entry = next(n for n in layout.nodes if n.type == "input").name
    places = [{"name": "boot", "marking": 1, "label": "start-up"}]
    places += [{"name": f"joining_{n.name}"} for n in layout.nodes]
    places += [{"name": f"joined_{n.name}"} for n in layout.nodes]
    places += [{"name": "A1_clear", "label": "the input point can take an SU"},
               {"name": "infeed_open", "label": "the infeed may bring the next SU"},
               {"name": "waiting", "label": "an SU on the input point, identified"},
               {"name": "searching", "label": "path search running"}]
    places += [{"name": f"at_{n.name}", "label": f"an SU tracked on {n.name}"} for n in layout.nodes]
    moves = [(u, v) for u, v in layout.arcs if v != entry]
    places += [{"name": f"mv_{u}_{v}", "label": f"SU handed over from {u} to {v}"} for u, v in moves]
    clear = "A1_clear"
    transitions = [
        {"name": "START", "pre": {"boot": 1}, "post": {f"joining_{n.name}": 1 for n in layout.nodes},
         "request": [f"{n.name}.INIT" for n in layout.nodes]},
    ]
    transitions += [{"name": f"JOINED_{n.name}", "kind": "uncontrollable", "pre": {f"joining_{n.name}": 1},
                     "post": {f"joined_{n.name}": 1}, "event": f"{n.name}.INITOK"} for n in layout.nodes]
    transitions += [
        {"name": "READY", "pre": {f"joined_{n.name}": 1 for n in layout.nodes}, "post": {clear: 1}},
        {"name": "ADMIT", "pre": {clear: 1}, "post": {"infeed_open": 1}},
        {"name": "ARRIVE", "kind": "uncontrollable", "pre": {"infeed_open": 1}, "post": {"waiting": 1},
         "event": f"{entry}.OCCUPIED"},
        {"name": "REQ_SEARCH", "pre": {"waiting": 1}, "post": {"searching": 1},
         "request": f"{entry}.REQ_SEARCH"},
        {"name": "END_SEARCH", "kind": "uncontrollable", "pre": {"searching": 1}, "post": {f"at_{entry}": 1},
         "event": f"{entry}.SEARCHOK"},
        {"name": "RETRY_SEARCH", "pre": {f"at_{entry}": 1}, "post": {"waiting": 1}, "guard": f"{entry}.NO_ROUTE"},
    ]
    for u, v in moves:
        k = layout.downstream(u).index(v) + 1
        transitions.append({"name": f"GO_{u}_{v}", "pre": {f"at_{u}": 1}, "post": {f"mv_{u}_{v}": 1},
                            "request": f"{u}.REQ_DELIVER{k}", "guard": f"{u}.NEXT_{k}"})
    for u, v in moves:
        k = layout.downstream(u).index(v) + 1
        post = {f"at_{v}": 1}
        if u == entry:
            post[clear] = 1
        transitions.append({"name": f"END_{u}_{v}", "kind": "uncontrollable", "pre": {f"mv_{u}_{v}": 1},
                            "post": post, "event": f"{u}.DELIVER{k}OK"})
    for n in layout.nodes:
        if n.type == "storage":
            transitions.append({"name": f"RETRIEVED_{n.name}", "kind": "uncontrollable",
                                "pre": {f"at_{n.name}": 1}, "post": {}, "event": f"{n.name}.RETRIEVED"})
    constraints = []
    for n in layout.nodes:
        if n.name == entry:
            continue
        terms = [f"at_{n.name}"] + [f"mv_{u}_{v}" for u, v in moves if n.name in (u, v)]
        constraints.append({"name": f"seg_{n.name}", "expr": " + ".join(terms) + " <= 1"})
    instances = {"MAP": {"type": "WH_MAP", "call": "always"}}
    for n in layout.nodes:
        instances[n.name] = {"type": FB_TYPES[n.type], "map": "MAP", **layout.fb_data(n.name)}
    return {"name": "warehouse", "places": places, "transitions": transitions, "constraints": constraints,
            "instances": instances}


def net_text(layout: Layout, source: str) -> str:
    """net.yaml text (deterministic), with a header naming the layout it comes from."""
    import yaml

    header = (f"# Generated from {source} by pn2plc.sim.warehouse_net (see examples/warehouse/README.md);\n"
              "# edit the layout and regenerate: python examples/warehouse/build_net.py\n")
    return header + yaml.safe_dump(coordination_net(layout), sort_keys=False, default_flow_style=None, width=110)
