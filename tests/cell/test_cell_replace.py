"""Online reconfiguration (figure 4.16): the broken watcher's tokens move to its replacement."""

import json

import numpy as np
import pytest

from cell.cell_texts import EXAMPLES, TWO_OF_THREE
from pn2plc.analysis.reachability import explore
from pn2plc.cell import parse_cell_yaml
from pn2plc.cell.build import build_cell
from pn2plc.cell.reconfigure import replace_instance
from pn2plc.cli import main
from pn2plc.errors import Pn2plcError

TWO_WATCHERS = (EXAMPLES / "drilling_cell.yaml").read_text().replace("  Watcher: [wtc1]", "  Watcher: [wtc1, wtc2]")


def _state_where(built, marked):
    result = explore(built.net)
    names = built.net.place_names
    for s in range(result.states):
        row = result.markings[s]
        if all(row[names.index(p)] for p in marked):
            return {p: int(v) for p, v in zip(names, row)}
    raise AssertionError(marked)


def test_replacement_takes_over_the_broken_watcher():
    built = build_cell(parse_cell_yaml(TWO_WATCHERS, "two.yaml"))
    marking = _state_where(built, ["Drilling.drl1.wtc_moving.wtc1", "Watcher.wtc1.moving", "Watcher.wtc2.idle"])
    result = replace_instance(built, marking, "wtc1", "wtc2")
    new = result.marking
    assert new["Drilling.drl1.wtc_moving.wtc2"] == 1 and new["Drilling.drl1.wtc_moving.wtc1"] == 0
    assert new["Watcher.wtc2.moving"] == 1 and new["Watcher.wtc1.idle"] == 1 and new["Watcher.wtc1.stopped"] == 1
    assert sum(new.values()) == sum(marking.values())
    assert result.invariants_hold and result.reachable is True  # the two watchers are symmetric
    # an independent check of reachability: the swapped marking is in the explored set
    explored = explore(built.net)
    row = np.array([new[p] for p in built.net.place_names], dtype=explored.markings.dtype)
    assert (explored.markings == row).all(axis=1).any()


def test_replacement_must_be_free_and_of_the_same_kind():
    built = build_cell(parse_cell_yaml(TWO_WATCHERS, "two.yaml"))
    marking = _state_where(built, ["Drilling.drl1.wtc_moving.wtc1"])
    with pytest.raises(Pn2plcError, match="not free"):
        replace_instance(built, marking, "wtc2", "wtc1", check_reachable=False)
    with pytest.raises(Pn2plcError, match="same resource"):
        replace_instance(built, marking, "wtc1", "wrk1", check_reachable=False)
    with pytest.raises(Pn2plcError, match="not a resource instance"):
        replace_instance(built, marking, "drl1", "wtc2", check_reachable=False)


def test_an_inconsistent_marking_is_reported(tmp_path, capsys):
    source = tmp_path / "cell.yaml"
    source.write_text(TWO_WATCHERS)
    marking = tmp_path / "m.yaml"
    # the watcher is moving but no task holds it: no reachable marking looks like this
    marking.write_text("Drilling.drl1.ready: 1\nWatcher.wtc1.moving: 1\nWatcher.wtc1.accelerating: 1\n"
                       "Watcher.wtc2.idle: 1\nWatcher.wtc2.stopped: 1\nWorker.wrk1.idle: 1\nWorker.wrk1.stopped: 1\n")
    out = tmp_path / "new.yaml"
    assert main(["cell", "replace", str(source), "--marking", str(marking), "--broken", "wtc1", "--by", "wtc2",
                 "-o", str(out), "--json"]) == 3
    captured = capsys.readouterr()
    document = json.loads(captured.out)
    assert document["reachable"] is False and "Watcher.wtc2.moving" in document["marking"]
    assert not out.exists() and f"{out} not written" in captured.err  # not a marking to load into a PLC
    marking.write_text("Nowhere: 1\n")
    assert main(["cell", "replace", str(source), "--marking", str(marking), "--broken", "wtc1", "--by", "wtc2"]) == 2
    assert f"{marking}:1:1: 'Nowhere' is not a place" in capsys.readouterr().err


def test_marking_from_a_trace_last_row(tmp_path, capsys):
    source = tmp_path / "cell.yaml"
    source.write_text(TWO_WATCHERS)
    net = tmp_path / "net.yaml"
    assert main(["cell", "build", str(source), "-o", str(net)]) == 0
    trace = tmp_path / "trace.csv"
    assert main(["simulate", str(net), "--scans", "3", "--trace", str(trace)]) == 0
    capsys.readouterr()
    assert main(["cell", "replace", str(source), "--marking", str(trace), "--broken", "wtc1", "--by", "wtc2",
                 "--json"]) == 0
    document = json.loads(capsys.readouterr().out)
    assert document["invariants_hold"] and document["reachable"] is True
    # the requests fired as soon as enabled: Drilling holds wtc1, now wtc2
    assert any(place.startswith("Drilling.drl1.") and place.endswith(".wtc2") for place in document["marking"])


def test_violated_invariants_are_listed_in_the_cells_words(tmp_path, capsys):
    source = tmp_path / "cell.yaml"
    source.write_text(TWO_WATCHERS)
    marking = tmp_path / "m.yaml"
    # two Drilling tokens and the broken watcher in two states of one part: token counts change
    marking.write_text("Drilling.drl1.ready: 2\nWatcher.wtc1.idle: 1\nWatcher.wtc1.moving: 1\nWatcher.wtc1.stopped: 1\n"
                       "Watcher.wtc2.idle: 1\nWatcher.wtc2.stopped: 1\nWorker.wrk1.idle: 1\nWorker.wrk1.stopped: 1\n")
    args = ["cell", "replace", str(source), "--marking", str(marking), "--broken", "wtc1", "--by", "wtc2"]
    assert main(args + ["--json"]) == 3
    document = json.loads(capsys.readouterr().out)
    violated, texts = document["violated_invariants"], document["violated_text"]
    assert violated and len(texts) == len(violated)
    built = build_cell(parse_cell_yaml(TWO_WATCHERS, "two.yaml"))
    new = {p: document["marking"].get(p, 0) for p in built.net.place_names}
    initial = {p.name: p.marking for p in built.net.places}
    for y, text in zip(violated, texts):
        now, then = sum(w * new[p] for p, w in y.items()), sum(w * initial[p] for p, w in y.items())
        assert now != then and text.endswith(f"= {now}, initially {then}")
        for place in y:  # every place, spelled after its block instance
            block, instance, rest = place.split(".", 2)
            assert f"{block}.{instance}:" in text and rest in text
    assert any(t.startswith("Watcher.wtc2: ") for t in texts)
    assert main(args) == 3
    printed = capsys.readouterr().out
    assert f"P-invariants: {len(violated)} violated" in printed
    assert all(f"  {t}" in printed for t in texts[:5])


def test_a_marking_without_the_replacements_places_is_incomplete(tmp_path, capsys):
    source = tmp_path / "cell.yaml"
    source.write_text(TWO_WATCHERS)
    marking = tmp_path / "m.yaml"
    marking.write_text("Drilling.drl1.ready: 1\nWatcher.wtc1.idle: 1\nWatcher.wtc1.stopped: 1\n"
                       "Worker.wrk1.idle: 1\nWorker.wrk1.stopped: 1\n")
    out = tmp_path / "new.yaml"
    assert main(["cell", "replace", str(source), "--marking", str(marking), "--broken", "wtc1", "--by", "wtc2",
                 "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert f"{marking}: incomplete marking: Watcher.wtc2.idle, Watcher.wtc2.stopped" in err
    assert "not free" not in err and "Traceback" not in err and not out.exists()


def test_no_replacement_part_way_through_a_completion_of_several_instances():
    """A job that has heard m1's completion and waits for m2's: neither may be swapped then (the waiting
    place says whom it has heard); a machine it does not involve may."""
    built = build_cell(parse_cell_yaml(TWO_OF_THREE, "two.yaml"))
    marking = {p: 0 for p in built.net.place_names}
    marking.update({"Job.j1.running.end.heard_m1.m1&m2": 1, "Press.m1.busy": 1, "Press.m2.working": 1,
                    "Press.m3.idle": 1, "Probe.p1.ready": 1})
    for broken in ("m1", "m2"):
        with pytest.raises(Pn2plcError, match="part way through the completion 'end'"):
            replace_instance(built, marking, broken, "m3", check_reachable=False)
    marking.update({"Press.m3.idle": 0, "Press.m3.busy": 1, "Probe.p1.ready": 0, "Probe.p1.has.m3": 1})
    with pytest.raises(Pn2plcError, match="not free"):  # m3 is the probe's: refused for that reason only
        replace_instance(built, marking, "m3", "m1", check_reachable=False)
