"""Hypothesis strategies: random nets and random input traces.

Nets cover what the scan contract has to get right: conflicts, weights > 1,
self-loops, monitor places (plain and switchable), timed and level-triggered
transitions, guards and explicit priorities.
"""

from __future__ import annotations

from hypothesis import strategies as st

from pn2plc.model import MONITOR, PetriNet, Place, Transition


@st.composite
def nets(draw, max_places: int = 6, max_transitions: int = 7, monitors: bool = True,
         timed: bool = True, guards: bool = True, max_weight: int = 3, max_tokens: int = 3,
         instances: bool = False):
    """``instances``: also wire some signals, guards, switches and requests to FB
    instances of external types (with pointer and parameter bindings)."""
    fbs = [f"F{k}" for k in range(draw(st.integers(1, 3)))] if instances else []

    def fb_pin(pin: str):
        """An FB path for ``pin``, or None (a plain program input)."""
        return f"{draw(st.sampled_from(fbs))}.{pin}" if fbs and draw(st.booleans()) else None

    n_places = draw(st.integers(1, max_places))
    places = [Place(f"p{i}", draw(st.integers(0, max_tokens))) for i in range(n_places)]
    n_monitors = draw(st.integers(0, 2)) if monitors else 0
    for j in range(n_monitors):
        switch = draw(st.sampled_from([None, f"SW{j}"]))
        switch = switch and (fb_pin(draw(st.sampled_from([f"ENGAGED{j}", "STATE"]))) or switch)
        marking = draw(st.integers(-1 if switch else 0, 2))
        places.append(Place(f"mon{j}", marking, kind=MONITOR, switch=switch, constraint=f"c{j}"))
    names = [p.name for p in places]
    kinds = ["controllable", "uncontrollable"] + (["timed"] if timed else [])
    transitions = []
    n_transitions = draw(st.integers(1, max_transitions))
    for i in range(n_transitions):
        kind = draw(st.sampled_from(kinds))
        arcs = st.dictionaries(st.sampled_from(names), st.integers(1, max_weight), max_size=3)
        pre = draw(arcs)
        post = draw(arcs)
        options = {}
        if draw(st.booleans()):
            options["priority"] = draw(st.integers(-3, 10))
        if kind == "uncontrollable":
            options["edge"] = draw(st.sampled_from(["rising", "rising", "level"]))
            # a few transitions share one signal: two events on one wire
            options["signal"] = draw(st.sampled_from([f"u{i}", f"u{i}", "shared"]))
            event = fb_pin(draw(st.sampled_from([f"DONE{i}", "STATE"])))  # one output may serve several reads
            if event:
                options["signal"], options["event"] = None, event
        elif kind == "timed":
            options["delay_ms"] = draw(st.sampled_from([0, 10, 20, 35, 100]))
        else:
            if guards and draw(st.booleans()):
                options["guard"] = fb_pin(draw(st.sampled_from([f"READY{i}", "STATE"]))) or f"g{i}"
            request, also = fb_pin(f"REQ{i}"), fb_pin(f"ALSO{i}")
            if request:  # one request may drive two FB inputs
                options["request"] = [request, also] if also and also != request else request
        transitions.append(Transition(f"t{i}", kind, pre=pre, post=post, **options))
    specs = {}
    if fbs:
        specs["TANK1"] = {"type": "TANK"}
        for name in fbs:
            spec = {"type": draw(st.sampled_from(["VALVE", "PUMP"])), "call": draw(st.sampled_from(["event", "always"]))}
            if draw(st.booleans()):
                spec["tank"] = "TANK1"  # a pointer binding
            if draw(st.booleans()):
                spec["SPEED"] = draw(st.integers(-5, 1500))
            specs[name] = spec
    return PetriNet("random", places, transitions, instances=specs)


@st.composite
def input_traces(draw, net: PetriNet, min_scans: int = 1, max_scans: int = 30):
    names = list(net.input_names)
    scans = draw(st.integers(min_scans, max_scans))
    row = st.fixed_dictionaries({n: st.booleans() for n in names})
    return [draw(row) for _ in range(scans)]


@st.composite
def nets_with_traces(draw, **net_options):
    net = draw(nets(**net_options))
    return net, draw(input_traces(net))
