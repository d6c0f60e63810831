"""Deadlock freedom of the warehouse coordination: route locking against next-segment locking.

Both nets know every route an SU can be given; the analysis ignores guards, so
it explores every choice of routes for the SUs in flight, in every order. With
the whole route locked at the input point (the example's net) no marking is
dead; with only the next segment locked (the construction before it) two SUs
meet head-on and nothing moves again. The dead marking is read back through the
places' labels, not through the builder's own tables.
"""

import re

import numpy as np
import pytest

from pn2plc.analysis.budget import MemoryBudget, parse_memory_size
from pn2plc.analysis.reachability import explore
from pn2plc.io.yaml_net import parse_net_yaml
from pn2plc.sim.closed_loop import supervise
from pn2plc.sim.warehouse_layout import load_layout
from pn2plc.sim.warehouse_net import coordination_net, net_text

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
