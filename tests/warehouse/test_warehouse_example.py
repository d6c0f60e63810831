"""examples/warehouse: the coordination net of the Salerno layout, generated and run against the plant model."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from pn2plc.errors import Pn2plcError
from pn2plc.io.yamldoc import load_yaml_text
from pn2plc.sim import closed_loop
from pn2plc.sim.warehouse_layout import build_layout, load_layout
from pn2plc.sim.warehouse_net import net_text

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "warehouse"
NET = EXAMPLE / "net.yaml"
PLANT = EXAMPLE / "plant.py"


def test_net_yaml_is_generated_from_the_layout():
    layout = load_layout(EXAMPLE / "layout.yaml")
    assert NET.read_text(encoding="utf-8") == net_text(layout, "layout.yaml")


@pytest.fixture(scope="module")
def thesis_run():
    net = closed_loop._net(NET)
    scenario = closed_loop._scenario(PLANT, "thesis", None)
    return net, closed_loop.run(net, plant_file=PLANT, seconds=45.0, scenario=scenario, record_markings=True)


def test_thesis_scenario_paths_and_shortest_come_from_the_fbs(thesis_run):
    _net, result = thesis_run
    found = result.plant.summary()
    assert found["paths"] == 27
    shortest = found["shortest"]
    assert shortest["location"] == "B11" and shortest["nodes"][0] == "A1" and shortest["nodes"][-1] == "B11"
    assert "B1" in shortest["nodes"] or "B2" in shortest["nodes"]
    assert found["first_search"]["complete"] and found["first_search"]["ties"] == 2


def test_the_closed_loop_keeps_two_sus_off_one_segment_in_every_scan(thesis_run):
    net, result = thesis_run
    index = {p.name: i for i, p in enumerate(net.places)}
    segments = [c for c in net.constraints if c.name.startswith("seg_")]
    assert len(segments) == len(load_layout(EXAMPLE / "layout.yaml").nodes) - 1
    assert len(result.markings) == result.summary["scans"]
    rows = np.zeros((len(segments), len(net.places)), dtype=np.int64)
    for r, c in enumerate(segments):
        for p, w in c.coeffs.items():
            rows[r, index[p]] = w
    bounds = np.array([c.bound for c in segments])
    held = (np.asarray(result.markings, dtype=np.int64) @ rows.T) <= bounds
    assert held.all(), [segments[r].name for r in np.nonzero(~held.all(axis=0))[0]]
    # the SUs really moved: some reached a storage location, none ever shared a belt
    summary = result.plant.summary()
    assert summary["missions_completed"] >= 1 and summary["missions_started"] >= 2
    assert result.summary["violations"] == {"collision": 0, "overspeed": 0}  # and every SU at its safe speed
    assert result.summary["faults"] == 0 and not result.summary["deadlock"]
    # the cycles the closed loop counts are the in-flight tokens coming back: one per SU stored
    assert result.summary["cycles"] == {"in_flight": summary["missions_completed"]}
    tracked = [i for name, i in index.items() if re.fullmatch(r"R[0-9]+_\w+|at_\w+", name)]  # SUs on their way, stored
    assert np.asarray(result.markings)[:, tracked].sum(axis=1).max() >= 2  # several SUs in the warehouse at once


def test_the_start_up_token_is_no_sequence_the_in_flight_token_is():
    net = closed_loop._net(NET)
    names = {name: [net.places[i].name for i in marked] for name, marked in closed_loop.sequences(net).items()}
    assert names == {"in_flight": ["in_flight"]}  # 'boot' is marked once and never again


def test_the_generated_program_behaves_like_the_reference_engine():
    from pn2plc.equivalence import Options, verify_random

    net = closed_loop._net(NET)
    result = verify_random(net, Options(target="codesys", style="flat"), runs=2, scans=300, seed=3)
    assert result.divergence is None and result.cases == 600
    fired = {net.transitions[t].name for t in result.fired}
    # past the start-up, the random traces lock routes and move SUs along them
    assert any(n.startswith("RESERVE_R") for n in fired) and any(n.startswith("END_R") for n in fired)
    assert len(fired) > 100


def test_simulate_command_prints_the_warehouse_summary(tmp_path, capsys):
    from pn2plc.cli import main

    plot = tmp_path / "warehouse.svg"
    code = main(["simulate", str(NET), "--engine", "st", "--plant", str(PLANT), "--seconds", "8",
                 "--scenario", "thesis", "--plot", str(plot), "--json"])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["paths"] == 27 and summary["shortest"]["location"] == "B11"
    assert summary["collisions"] == 0 and summary["scenario"] == "thesis"
    picture = plot.read_text(encoding="utf-8")
    assert picture.startswith("<?xml") and "<title>SU 1 on A1 " in picture and "<title>B4 out of order" in picture


def test_simulate_text_output_lists_what_the_plant_observed(capsys):
    from pn2plc.cli import main

    assert main(["simulate", str(NET), "--engine", "st", "--plant", str(PLANT), "--seconds", "8",
                 "--scenario", "thesis"]) == 0
    lines = capsys.readouterr().out.splitlines()
    closed_loop_keys = {"cycles", "violations", "faults", "deadlock", "seconds", "scans", "stalled", "target",
                        "style", "scenario", "notes"}
    listed = [line.split(":")[0].strip() for line in lines[5:] if line.startswith("  ") and ": " in line]
    assert "  paths: 27" in lines and "collisions" in listed and "first_search" in listed, lines
    assert not closed_loop_keys & set(listed), lines  # the closed loop's own figures are printed above


@pytest.mark.parametrize("text, where", [
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\nlinks:\n  - [A1, B9]\n",
     "<input>:6:10: links[0]: node 'B9' is not in 'nodes'"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: lift, level: 1, length: 10}\n",
     "<input>:4:14: node 'A1': type must be one of input, conveyor, storage, diverter, elevator"),
    ("name: x\npitch: 0\nnodes:\n  A1: {type: input, level: 1, length: 10}\n",
     "<input>:2:8: pitch must be a whole number from 1 to 32767"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\nscenarios:\n  s: {candidates: [A1]}\n",
     "<input>:6:20: scenario 's': 'A1' is not a storage location"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\nscenarios:\n  s: {out_of_order: 3}\n",
     "<input>:6:21: scenario 's': out_of_order is a list of node names"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n  S1: {type: storage, level: 1, length: 10}\n"
     "scenarios:\n  s: {candidates: [S1, S1]}\n",
     "<input>:7:24: scenario 's': 'S1' is listed twice"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n  A_B: {type: storage, level: 1, length: 10}\n",
     "<input>:5:3: node 'A_B': a node name is a letter followed by letters and digits"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n  2B: {type: storage, level: 1, length: 10}\n",
     "<input>:5:3: node '2B': a node name is a letter followed by letters and digits"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n  Map: {type: storage, level: 1, length: 10}\n",
     "<input>:5:3: node 'Map': a node name cannot be an IEC keyword or standard name, nor MAP"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n  a1: {type: storage, level: 1, length: 10}\n",
     "<input>:5:3: node 'a1': the net would name two places joining_A1 and joining_a1"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: storage, level: 1, length: 10}\n",
     "<input>:4:3: a layout has exactly one input node, found 0"),
    ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n  A2: {type: input, level: 1, length: 10}\n",
     "<input>:5:3: node 'A2': a layout has exactly one input node, found 2 (A1, A2)"),
])
def test_bad_layouts_are_refused_with_their_place(text, where):
    with pytest.raises(Pn2plcError) as info:
        build_layout(load_yaml_text(text))
    assert str(info.value) == where


def test_an_unknown_scenario_is_refused_before_the_run(capsys):
    from pn2plc.cli import main

    code = main(["simulate", str(NET), "--engine", "st", "--plant", str(PLANT), "--scenario", "stuck_full"])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"pn2plc: {PLANT}: unknown scenario 'stuck_full' for the warehouse plant; known: thesis, nominal"]


def test_build_net_refuses_a_bad_layout_with_exit_2_and_writes_nothing(tmp_path, capsys):
    import runpy

    build_net = runpy.run_path(str(EXAMPLE / "build_net.py"))["main"]
    layout = tmp_path / "layout.yaml"
    layout.write_text("name: x\npitch: 1\nnodes:\n  B1: {type: conveyor, level: 1, length: 10}\n", encoding="utf-8")
    net = tmp_path / "net.yaml"
    assert build_net(layout, net) == 2
    assert capsys.readouterr().err == f"build_net: {layout}:4:3: a layout has exactly one input node, found 0\n"
    assert not net.exists()
    layout.write_text("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n", encoding="utf-8")
    assert build_net(layout, net) == 0 and net.read_text(encoding="utf-8").startswith("# Generated from layout.yaml")


def test_node_names_that_would_run_together_in_place_names_are_refused():
    # A, A_B, B_C, C: links A_B -> C and A -> B_C would both be place mv_A_B_C
    text = ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n"
            "  A: {type: conveyor, level: 1, length: 10}\n  A_B: {type: conveyor, level: 1, length: 10}\n"
            "  B_C: {type: conveyor, level: 1, length: 10}\n  C: {type: storage, level: 1, length: 10}\n"
            "one_way:\n  - [A_B, C]\n  - [A, B_C]\n")
    with pytest.raises(Pn2plcError, match=r"^<input>:6:3: node 'A_B'"):
        build_layout(load_yaml_text(text))


def test_a_layout_with_more_routes_than_the_net_can_hold_is_refused_at_its_links():
    belts = [f"N{i}" for i in range(12)]  # a ring, each belt linked to the next two: 448 routes from A1 to S1
    links = sorted({tuple(sorted((belts[i], belts[(i + k) % 12]))) for i in range(12) for k in (1, 2)})
    text = ("name: x\npitch: 1\nnodes:\n  A1: {type: input, level: 1, length: 10}\n"
            + "".join(f"  {b}: {{type: conveyor, level: 1, length: 10}}\n" for b in belts)
            + "  S1: {type: storage, level: 1, length: 10}\nlinks:\n"
            + "".join(f"  - [{a}, {b}]\n" for a, b in links) + "  - [N6, S1]\none_way:\n  - [A1, N0]\n")
    with pytest.raises(Pn2plcError) as info:
        build_layout(load_yaml_text(text))
    assert str(info.value) == ("<input>:19:3: more than 256 routes from the input point to the storage locations "
                               "(the coordination net has a transition per route)")
