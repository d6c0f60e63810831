"""Deadlock freedom of the warehouse coordination: route locking against next-segment locking.

Both nets know every route an SU can be given; the analysis ignores guards, so
it explores every choice of routes for the SUs in flight, in every order. With
the whole route locked at the input point (the example's net) no marking is
dead; with only the next segment locked (the construction before it) two SUs
meet head-on and nothing moves again. The dead marking is read back through the
places' labels, not through the builder's own tables.
"""

import re

import networkx as nx
import numpy as np
import pytest
from hypothesis import event, given, settings
from hypothesis import strategies as st

from pn2plc.analysis.budget import MemoryBudget, parse_memory_size
from pn2plc.analysis.reachability import explore
from pn2plc.io.yaml_net import parse_net_yaml
from pn2plc.sim.closed_loop import supervise
from pn2plc.sim.warehouse_layout import Layout, Node, load_layout
from pn2plc.sim.warehouse_net import net_text

from tests.warehouse.test_warehouse_example import EXAMPLE, NET

BUDGET = "1GiB"
MAX_STATES = 200_000
SU_ON = re.compile(r"an SU on (\w+), ahead: (.*)")


def supervised(text):
    return supervise(parse_net_yaml(text))


def rests(net):
    """Place index -> the nodes an SU there is on and has ahead (its label), for the SU places."""
    out = {}
    for i, p in enumerate(net.places):
        found = SU_ON.fullmatch(p.label or "")
        if found:
            out[i] = [found.group(1)] + found.group(2).split(" - ")
    return out


def links(nodes):
    return set(zip(nodes, nodes[1:]))


@pytest.fixture(scope="module")
def layout():
    return load_layout(EXAMPLE / "layout.yaml")


def test_route_locking_proves_the_example_net_deadlock_free_with_sus_meeting_head_on(layout):
    net = supervised(NET.read_text(encoding="utf-8"))
    assert net.places[[p.name for p in net.places].index("in_flight")].marking == 2
    r = explore(net, MAX_STATES, budget=MemoryBudget(parse_memory_size(BUDGET)))
    assert r.complete and not len(r.deadlock_states)  # what `generate --max-states 200000` proves
    assert r.states == 89_821  # the figure the README gives
    index = {p.name: i for i, p in enumerate(net.places)}
    segments = [c for c in net.constraints if c.name.startswith("seg_")]
    assert len(segments) == 21
    for c in segments:  # never two SUs on one segment, in any reachable marking
        rows = sum(w * r.markings[:, index[p]].astype(np.int64) for p, w in c.coeffs.items())
        assert rows.max() <= c.bound, c.name
    # the search covered two SUs in flight at once on routes that cross a link in opposite directions (each
    # has locked only its rest, the part behind it is free again)
    route = {int(t.name[len("RESERVE_R"):]): t.label.split(" - ") for t in net.transitions
             if t.name.startswith("RESERVE_R")}
    su = rests(net)
    columns = sorted(su)
    held = r.markings[:, columns] > 0
    opposite = 0
    for s in np.nonzero(held.sum(axis=1) == 2)[0]:
        a, b = [route[int(net.places[columns[c]].name[1:].split("_")[0])] for c in np.nonzero(held[s])[0]]
        opposite += any((v, u) in links(b) for u, v in links(a))
    assert opposite > 0


def test_next_segment_locking_deadlocks_when_two_sus_meet_head_on(layout):
    net = supervised(net_text(layout, "layout.yaml", reserve="next", in_flight=2))
    r = explore(net, 100_000, budget=MemoryBudget(parse_memory_size(BUDGET)))
    assert len(r.deadlock_states) > 0  # the first 100,000 of its 426,101 markings (breadth first) hold one
    marking, sequence = r.deadlocks[0]
    su = {net.places[i].name: nodes for i, nodes in rests(net).items()}
    stuck = [su[p] for p, tokens in marking.items() if p in su and tokens]
    assert len(stuck) == 2, marking
    (x, *ahead_x), (y, *ahead_y) = stuck
    assert ahead_x[0] == y and ahead_y[0] == x, stuck  # each waits for the segment the other is on
    assert sequence[-1].startswith("END_")


def test_route_locking_is_deadlock_free_with_every_stored_su_holding_its_location(layout):
    net = supervised(net_text(layout, "layout.yaml", in_flight=1, hold_leaves=True))
    r = explore(net, 400_000, budget=MemoryBudget(parse_memory_size(BUDGET)))
    assert r.complete and not len(r.deadlock_states)


@st.composite
def small_layouts(draw):
    """Layouts of 3 to 6 nodes: an input point, belts and elevators, at least one storage location, reversible
    links drawn at random on top of a tree from the input point."""
    n = draw(st.integers(3, 6))
    names = [f"N{i}" for i in range(1, n + 1)]
    kinds = ["input"] + [draw(st.sampled_from(("conveyor", "storage", "elevator"))) for _ in names[1:]]
    if "storage" not in kinds:
        kinds[draw(st.integers(1, n - 1))] = "storage"
    arcs = []
    for i in range(2, n + 1):
        up = f"N{draw(st.integers(1, i - 1))}"
        arcs.append((up, f"N{i}"))
        if up != "N1":
            arcs.append((f"N{i}", up))
    for a in names[1:]:
        for b in names[1:]:
            if a < b and (a, b) not in arcs and draw(st.booleans()):
                arcs += [(a, b), (b, a)]
    nodes = tuple(Node(name, i, kind, "Z", 1, 100) for i, (name, kind) in enumerate(zip(names, kinds), 1))
    return Layout("random", 50, nodes, tuple(arcs), {})


def head_on_possible(layout) -> bool:
    """Whether two SUs, each locking only its next segment, can end up each on the segment the other needs:
    routes r1, r2 (networkx's simple paths from the input point to the storage locations), r1 going X -> Y and
    r2 Y -> X, the first SU on X and the second reaching Y without passing X (or the other way round)."""
    graph = nx.DiGraph(list(layout.arcs))
    entry = layout.nodes[0].name
    found = [p for nd in layout.nodes if nd.type == "storage" and nd.name in graph
             for p in nx.all_simple_paths(graph, entry, nd.name)] if entry in graph else []
    for r1 in found:
        for r2 in found:
            for x, y in zip(r1, r1[1:]):
                if (y, x) in set(zip(r2, r2[1:])) and x not in r2[:r2.index(y)]:
                    return True
    return False


@settings(max_examples=25, deadline=None)
@given(small_layouts())
def test_random_layouts_route_locking_never_deadlocks_and_next_segment_locking_exactly_when_sus_can_meet(layout):
    event(f"head-on possible: {head_on_possible(layout)}")
    for reserve in ("path", "next"):
        net = supervise(parse_net_yaml(net_text(layout, "random", reserve=reserve, in_flight=2)))
        r = explore(net, 100_000, budget=MemoryBudget(parse_memory_size(BUDGET)))
        assert r.complete
        dead = len(r.deadlock_states) > 0
        assert dead == (reserve == "next" and head_on_possible(layout)), (reserve, layout.arcs)
