"""Hypothesis strategies: random nets and random input traces.

Nets cover what the scan contract has to get right: conflicts, weights > 1,
self-loops, monitor places (plain and switchable), timed and level-triggered
transitions, guards and explicit priorities. They are drawn to do things: most
transitions consume and produce tokens, one is enabled at m0, and traces
hold their inputs for a while and outlast the longest delay, so that timers
elapse. ``python tests/strategy_figures.py`` prints what the strategy draws.
"""

from __future__ import annotations

from dataclasses import replace

from hypothesis import strategies as st

from pn2plc.model import MONITOR, TIMED, PetriNet, Place, Transition
from pn2plc.semantics import DEFAULT_DT_MS


def arcs(names: list[str], max_weight: int, empty: bool):
    """Arcs to up to three places, weight 1 most of the time."""
    weights = st.sampled_from([1, 1, 1, 2, max_weight]) if max_weight > 1 else st.just(1)
    return st.just({}) if empty else st.dictionaries(st.sampled_from(names), weights, min_size=1, max_size=3)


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
        # about one transition in ten is a source (no input place), one in ten a sink
        pre = draw(arcs(names, max_weight, empty=draw(st.integers(0, 9)) == 0))
        post = draw(arcs(names, max_weight, empty=draw(st.integers(0, 9)) == 0))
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
    # one transition is enabled at m0 (with no token where it needs one, a net does nothing)
    starter = transitions[draw(st.integers(0, n_transitions - 1))]
    places = [replace(p, marking=max(p.marking, starter.pre.get(p.name, 0))) for p in places]
    transitions, handshakes = _execute_handshake(draw, transitions, fbs)
    specs = {}
    if fbs:
        specs["TANK1"] = {"type": "TANK"}
        for name in fbs:
            spec = {"type": draw(st.sampled_from(["VALVE", "PUMP"])), "call": draw(st.sampled_from(["event", "always"])),
                    **handshakes.get(name, {})}
            if draw(st.booleans()):
                spec["tank"] = "TANK1"  # a pointer binding
            if draw(st.booleans()):
                spec["SPEED"] = draw(st.integers(-5, 1500))
            specs[name] = spec
    return PetriNet("random", places, transitions, instances=specs)


def _execute_handshake(draw, transitions: list, fbs: list) -> tuple[list, dict]:
    """Three times in four, one instance takes its commands under ``handshake: execute``: every
    request to it drives its one EXECUTE pin (a controllable transition is made to request it if
    none does), a rising output the net listens to is its done (a rising transition is made to
    listen to one if none does; another, or none, its error and its aborted), and it may have a
    BUSY output."""
    controllable = [i for i, t in enumerate(transitions) if t.kind == "controllable"]
    rising = [i for i, t in enumerate(transitions) if t.kind == "uncontrollable" and t.edge == "rising"]
    if not fbs or not controllable or not rising or not draw(st.integers(0, 3)):
        return transitions, {}
    name = draw(st.sampled_from(fbs))
    transitions = list(transitions)
    if not any(r.split(".")[0] == name for i in controllable for r in transitions[i].requests):
        i = draw(st.sampled_from(controllable))
        transitions[i] = replace(transitions[i], request=[*transitions[i].requests, f"{name}.EXECUTE"])

    def heard_of(name):
        return sorted({t.event.split(".")[1] for t in transitions if t.kind == "uncontrollable"
                       and t.edge == "rising" and t.event and t.event.split(".")[0] == name})

    if not heard_of(name):
        i = draw(st.sampled_from(rising))
        transitions[i] = replace(transitions[i], signal=None, event=f"{name}.DONE{i}")
    heard = heard_of(name)
    done = draw(st.sampled_from(heard))
    others = [h for h in heard if h != done]
    error = draw(st.sampled_from(others)) if others and draw(st.booleans()) else "none"
    others = [h for h in others if h != error]
    aborted = draw(st.sampled_from(others)) if others and draw(st.booleans()) else "none"

    def to_execute(t):
        if t.kind != "controllable" or not t.requests:
            return t
        pins = list(dict.fromkeys(f"{name}.EXECUTE" if r.split(".")[0] == name else r for r in t.requests))
        return replace(t, request=pins[0] if len(pins) == 1 else pins)

    spec = {"handshake": "execute", "done": done, "error": error, "aborted": aborted,
            "busy": draw(st.sampled_from(["none", "BUSY"]))}
    return [to_execute(t) for t in transitions], {name: spec}


@st.composite
def input_traces(draw, net: PetriNet, min_scans: int = 10, max_scans: int = 60, max_hold: int = 8,
                 dt_ms: int = DEFAULT_DT_MS):
    """Rows of input values, each held for 1..``max_hold`` scans (a PLC's inputs do not toggle
    every scan, and a guard that stays FALSE lets a competing timer elapse). The trace is at
    least twice the longest delay long, plus ``min_scans``."""
    names = list(net.input_names)
    longest = max((t.delay_ms for t in net.transitions if t.kind == TIMED), default=0)
    floor = min_scans + 2 * -(-longest // dt_ms)
    scans = draw(st.integers(floor, max(floor, max_scans)))
    row = st.fixed_dictionaries({n: st.booleans() for n in names})
    rows = []
    while len(rows) < scans:
        values = draw(row)
        rows.extend(dict(values) for _ in range(draw(st.integers(1, max_hold))))
    return rows[:scans]


@st.composite
def nets_with_traces(draw, **net_options):
    net = draw(nets(**net_options))
    # both fault policies: under hold (the default) a spurious event stops the requests for good in a
    # trace without ACK, so half the nets with traces continue and keep firing
    net = replace(net, on_fault=draw(st.sampled_from(["hold", "continue"])))
    return net, draw(input_traces(net))
