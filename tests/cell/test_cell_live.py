"""The yardstick of deadlock prevention: the maximally permissive supervisor that avoids partial deadlocks
(task instances blocked forever) as well as dead states, checked against a plain fixpoint written here."""

import json

import networkx as nx
import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cell.cell_texts import CIRCULAR_WAIT_BESIDE_A_LOOP
from pn2plc.analysis.reachability import explore
from pn2plc.cell import parse_cell_yaml
from pn2plc.cell.build import build_cell
from pn2plc.cell.deadlocks import task_owners, unfinished_phase_places
from pn2plc.cell.generator import random_cell_yaml
from pn2plc.cell.prevention import COVERING, SIPHONS, prevent_deadlocks
from pn2plc.cli import main
from pn2plc.model import CONTROLLABLE
from pn2plc.supervisor.liveness import blocked_forever, deadlock_avoiding_states, live_states


def _brute_live(explored, owners, final=frozenset()):
    """The greatest set of states that are not dead (or final), keep a firing inside the set, have no
    uncontrollable firing leaving it, and let every owner in an unfinished place fire again inside it:
    states removed one by one until none fails, reachability by networkx."""
    names = explored.net.transition_names
    kinds = [t.kind for t in explored.net.transitions]
    index = explored.net.place_index
    edges = {}
    for s, d, t in zip(explored.src.tolist(), explored.dst.tolist(), explored.transition.tolist()):
        edges.setdefault(s, []).append((d, names[t], kinds[t] != CONTROLLABLE))
    waiting = {s: {label for label, (_, places) in owners.items()
                   if any(explored.markings[s][index[p]] for p in places)} for s in range(explored.states)}
    good = set(range(explored.states))
    while True:
        graph = nx.DiGraph()
        graph.add_nodes_from(good)
        graph.add_edges_from((s, d) for s in good for d, _, _ in edges.get(s, ()) if d in good)
        fires = {s: {label for label, (transitions, _) in owners.items()
                     for d, t, _ in edges.get(s, ()) if d in good and t in transitions} for s in good}
        drop = set()
        for s in good:
            out = edges.get(s, [])
            if s not in final and not any(d in good for d, _, _ in out):
                drop.add(s)
            elif any(uc and d not in good for d, _, uc in out):
                drop.add(s)
            else:
                later = nx.descendants(graph, s) | {s}
                fired = set().union(*(fires[x] for x in later))
                if waiting[s] - fired:
                    drop.add(s)
        if not drop:
            break
        good -= drop
    reached = (nx.descendants(graph, 0) | {0}) if 0 in good else set()
    return good, reached


def _cell(text):
    return build_cell(parse_cell_yaml(text, "cell.yaml"))


def test_live_states_of_the_circular_wait_beside_a_loop():
    built = _cell(CIRCULAR_WAIT_BESIDE_A_LOOP)
    plant = explore(built.net)
    owners = task_owners(built)
    good, reached = live_states(plant, owners)
    assert (set(np.flatnonzero(good).tolist()), set(np.flatnonzero(reached).tolist())) == _brute_live(plant, owners)
    # the partial deadlock's two states are deadlock-avoiding (the third task goes on) but not live
    assert int(deadlock_avoiding_states(plant)[1].sum()) == 16 and int(reached.sum()) == 14
    assert blocked_forever(plant, owners)


@settings(max_examples=10)
@given(st.builds(lambda k, v, seed, ti: random_cell_yaml(k, 2, v, seed=seed, max_count=2, task_instances=ti),
                 st.integers(2, 3), st.integers(1, 2), st.integers(0, 10_000), st.integers(1, 2)))
def test_live_states_against_a_plain_fixpoint(text):
    built = _cell(text)
    plant = explore(built.net, max_states=1500, check_unbounded=False)
    assume(plant.complete)
    owners = task_owners(built)
    good, reached = live_states(plant, owners)
    assert (set(np.flatnonzero(good).tolist()), set(np.flatnonzero(reached).tolist())) == _brute_live(plant, owners)


def test_both_methods_are_measured_against_the_live_states(tmp_path, capsys):
    """Siphon control admits every live state of this cell, and says so; the covering method builds the
    supervisor that avoids the partial deadlock too, so that its proof holds."""
    built = _cell(CIRCULAR_WAIT_BESIDE_A_LOOP)
    owners, unfinished = task_owners(built), unfinished_phase_places(built)
    for method in (SIPHONS, COVERING):
        prevention = prevent_deadlocks(built.net, method=method, unfinished=unfinished, owners=owners)
        assert prevention.deadlock_free and prevention.partial_checked, prevention.reason
        assert (prevention.live_states, prevention.deadlock_avoiding_states) == (14, 16)
        assert prevention.admitted_states == 14 and prevention.maximally_permissive
        supervised = explore(prevention.supervised)
        assert not blocked_forever(supervised, owners) and supervised.deadlock_states.size == 0
    path = tmp_path / "cell.yaml"
    path.write_text(CIRCULAR_WAIT_BESIDE_A_LOOP)
    assert main(["cell", "supervise", str(path), "-o", str(tmp_path / "net.yaml"), "--method", COVERING,
                 "--json"]) == 0
    figures = json.loads(capsys.readouterr().out)["permissiveness"]
    assert (figures["live_states"], figures["deadlock_avoiding_states"], figures["admitted_states"]) == (14, 16, 14)
    assert figures["maximally_permissive"] is True
