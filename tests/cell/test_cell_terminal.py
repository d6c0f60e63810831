"""A state where every task has finished is a legal final state for deadlock prevention, as for analyze."""

import json

import pytest

from cell.cell_texts import TWO_JOBS_NO_RESTART
from pn2plc.analysis.reachability import explore
from pn2plc.cell import parse_cell_yaml
from pn2plc.cell.build import build_cell
from pn2plc.cell.deadlocks import find_deadlocks, unfinished_phase_places
from pn2plc.cell.prevention import prevent_deadlocks
from pn2plc.cli import main


def _built():
    return build_cell(parse_cell_yaml(TWO_JOBS_NO_RESTART, "two_jobs.yaml"))


def _finished(net, marking, unfinished) -> bool:
    return not any(marking[net.place_index[p]] for p in unfinished)


def test_unfinished_places_are_the_phases_with_rows():
    places = unfinished_phase_places(_built())
    assert "JobA.a1.ready" in places and "JobB.b1.has_m" in places
    assert not any(p.endswith(".end") for p in places)
    assert not any(p.startswith(("Robot.", "Machine.")) for p in places)


@pytest.mark.parametrize("method", ["siphons", "covering"])
def test_both_methods_keep_the_terminal_state_and_remove_the_deadlock(method):
    built = _built()
    report = find_deadlocks(built)
    assert len(report.deadlocks) == 1 and report.terminations == 1
    prevention = prevent_deadlocks(built.net, method=method, unfinished=unfinished_phase_places(built))
    assert prevention.deadlock_free, prevention.reason
    supervised = explore(prevention.supervised)
    assert supervised.complete
    unfinished = unfinished_phase_places(built)
    # every dead marking of the supervised net is one where both jobs have finished, and one is reached
    dead = [supervised.markings[s] for s in supervised.deadlock_states]
    assert dead and all(_finished(prevention.supervised, m, unfinished) for m in dead)
    assert find_deadlocks(built, net=prevention.supervised).deadlocks == []
    # either job may start first: nothing that stops a task from ever starting
    first = {prevention.supervised.transitions[t].name for s, t in zip(supervised.src, supervised.transition)
             if s == 0}
    assert any(n.startswith("JobA.") for n in first) and any(n.startswith("JobB.") for n in first)
    assert prevention.terminal_states == 1
    assert prevention.admitted_are_live and prevention.admitted_states <= prevention.live_states


def test_terminal_states_are_counted_as_legal_in_the_report(tmp_path, capsys):
    path = tmp_path / "cell2.yaml"
    path.write_text(TWO_JOBS_NO_RESTART)
    for method in ("siphons", "covering"):
        out = tmp_path / f"{method}.yaml"
        assert main(["cell", "supervise", str(path), "-o", str(out), "--method", method, "--json"]) == 0
        permissiveness = json.loads(capsys.readouterr().out)["permissiveness"]
        assert permissiveness["terminal_states"] == 1
        assert "terminal" in permissiveness["terminal_states_are"]
        assert main(["cell", "supervise", str(path), "-o", str(out), "--method", method]) == 0
        assert "every task has finished" in capsys.readouterr().out
