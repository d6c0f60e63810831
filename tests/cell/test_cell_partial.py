"""Partial deadlocks: task instances blocked forever while the rest of the cell goes on."""

import json

import networkx as nx
import pytest

from cell.cell_texts import CIRCULAR_WAIT_BESIDE_A_LOOP, EXAMPLE_1, EXAMPLES, SHARED, TWO_JOBS_NO_RESTART
from pn2plc.analysis.budget import MemoryBudget
from pn2plc.analysis.reachability import explore
from pn2plc.cell import read_cell_yaml
from pn2plc.cell.build import build_cell
from pn2plc.cell.deadlocks import find_deadlocks, task_owners, unfinished_phase_places
from pn2plc.cell.prevention import COVERING, SIPHONS, prevent_deadlocks
from pn2plc.cli import main


def _built(text, tmp_path):
    path = tmp_path / "cell.yaml"
    path.write_text(text)
    return build_cell(read_cell_yaml(path))


def _stuck_by_brute_force(explored, owners):
    """state -> the owners in an unfinished place that never fire again from it, found by a plain
    descendant search from every state (no strongly connected components)."""
    graph = nx.DiGraph()
    graph.add_nodes_from(range(explored.states))
    names = explored.net.transition_names
    fired_from = {}
    for s, d, t in zip(explored.src.tolist(), explored.dst.tolist(), explored.transition.tolist()):
        graph.add_edge(s, d)
        fired_from.setdefault(s, set()).add(names[t])
    index = explored.net.place_index
    out = {}
    for state in range(explored.states):
        later = nx.descendants(graph, state) | {state}
        fired = set().union(*(fired_from.get(s, set()) for s in later))
        marking = explored.markings[state]
        out[state] = {label for label, (transitions, places) in owners.items()
                      if any(marking[index[p]] for p in places) and fired.isdisjoint(transitions)}
    return out


def test_the_circular_wait_beside_a_loop_is_reported(tmp_path, capsys):
    report = find_deadlocks(_built(CIRCULAR_WAIT_BESIDE_A_LOOP, tmp_path))
    assert report.complete and len(report.deadlocks) == 1
    deadlock = report.deadlocks[0]
    assert deadlock.partial
    assert {(t.label, t.phase) for t in deadlock.tasks} == {("T1.t1", "has_a"), ("T2.t2", "has_b")}
    assert {t.label: t.holds for t in deadlock.tasks} == {"T1.t1": {"A": ["a1"]}, "T2.t2": {"B": ["b1"]}}
    assert set(deadlock.circular_wait) == {"T1.t1", "(B.b1)", "T2.t2", "(A.a1)"}
    assert sorted(deadlock.blocked_events) == ["T1.t1: get_b", "T2.t2: get_a"]
    assert len(deadlock.service_events) == 2  # each takes its first resource
    path = tmp_path / "cell.yaml"
    assert main(["cell", "analyze", str(path)]) == 3
    text = capsys.readouterr().out
    assert "deadlock 1 (partial: the rest of the cell goes on): T1.t1, T2.t2, A.a1, B.b1" in text
    assert "no reachable deadlock" not in text
    assert main(["cell", "analyze", str(path), "--json"]) == 3
    document = json.loads(capsys.readouterr().out)
    assert document["deadlock_free"] is False and document["deadlocks"][0]["kind"] == "partial"


@pytest.mark.parametrize("text", [CIRCULAR_WAIT_BESIDE_A_LOOP, EXAMPLE_1, SHARED, TWO_JOBS_NO_RESTART])
def test_partial_deadlocks_agree_with_a_descendant_search(text, tmp_path):
    built = _built(text, tmp_path)
    explored = explore(built.net, max_states=100_000, check_unbounded=False)
    stuck = _stuck_by_brute_force(explored, task_owners(built))
    dead = set(explored.deadlock_states.tolist())
    report = find_deadlocks(built)
    partial = [d for d in report.deadlocks if d.partial]
    # the cell has a partial deadlock exactly when some live state has an instance stuck for good
    assert bool(partial) == any(stuck[s] for s in stuck if s not in dead)
    for d in partial:
        assert {t.label for t in d.tasks} == stuck[d.state]
        # the sequence explained is a shortest one into that state
        assert len(d.sequence) == len(explored.sequence_to(d.state))
    for d in report.deadlocks:
        if not d.partial:
            assert d.state in dead


def test_the_thesis_case_keeps_its_one_deadlock():
    report = find_deadlocks(build_cell(read_cell_yaml(EXAMPLES / "assembling_cell.yaml")))
    assert report.complete and len(report.deadlocks) == 1 and not report.deadlocks[0].partial


def test_siphon_control_frees_t1_and_t2_while_t3_runs(tmp_path):
    built = _built(CIRCULAR_WAIT_BESIDE_A_LOOP, tmp_path)
    owners = task_owners(built)
    prevention = prevent_deadlocks(built.net, method=SIPHONS, unfinished=unfinished_phase_places(built),
                                   owners=owners)
    assert prevention.deadlock_free and prevention.complete and prevention.constraints
    supervised = explore(prevention.supervised, max_states=100_000, check_unbounded=False)
    assert supervised.complete and supervised.deadlock_states.size == 0
    assert not any(_stuck_by_brute_force(supervised, owners).values())
    # every task keeps working: each instance fires in the supervised state space
    fired = {supervised.net.transition_names[t] for t in set(supervised.transition.tolist())}
    assert all(transitions & fired for transitions, _ in owners.values())
    assert find_deadlocks(built, net=prevention.supervised).deadlocks == []


def test_supervise_does_not_claim_a_proof_over_a_partial_deadlock(tmp_path, capsys):
    _built(CIRCULAR_WAIT_BESIDE_A_LOOP, tmp_path)
    output = tmp_path / "supervised.yaml"
    assert main(["cell", "supervise", str(tmp_path / "cell.yaml"), "-o", str(output), "--method", COVERING]) == 3
    text = capsys.readouterr().out
    assert "proven on the state space" not in text
    assert ("not proven: a partial deadlock remains (T1.t1 in phase 'has_a', T2.t2 in phase 'has_b' "
            "blocked forever while the rest goes on") in text
    assert not output.exists() and not (tmp_path / "supervised.map.json").exists()
    assert main(["cell", "supervise", str(tmp_path / "cell.yaml"), "-o", str(output)]) == 0
    assert "proven on the state space" in capsys.readouterr().out and output.exists()


def test_partial_deadlocks_respect_the_memory_budget(tmp_path):
    built = _built(CIRCULAR_WAIT_BESIDE_A_LOOP, tmp_path)
    # growing budgets: some is enough for the search but not for its strongly connected components
    reasons = []
    for limit in range(1000, 400_000, 2000):
        report = find_deadlocks(built, budget=MemoryBudget(limit))
        if report.complete:
            break
        reasons.append(report.reason)
        assert report.deadlocks == [] and report.to_dict()["deadlock_free"] is None
    assert report.complete and len(report.deadlocks) == 1
    assert any(reason.startswith("partial deadlocks not searched: memory budget") for reason in reasons)
