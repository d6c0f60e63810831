"""The distributed path search of the warehouse library, run in the embedded IEC runtime.

The FBs (library/warehouse/, emitted as ST and loaded as a PLC would) must find
exactly the simple paths networkx enumerates on the same layout graph, and the
same shortest one, with the message count the oracle predicts and within the
stated worst case.
"""

from pathlib import Path

from tests.warehouse import bench, oracle

from pn2plc.sim.warehouse_layout import FB_TYPES, load_layout

LAYOUT = Path(__file__).resolve().parents[2] / "examples" / "warehouse" / "layout.yaml"


def thesis_run():
    layout = load_layout(LAYOUT)
    scenario = layout.scenarios["thesis"]
    names = {n.name: n.name for n in layout.nodes}
    rt = bench.runtime({n.name: FB_TYPES[n.type] for n in layout.nodes})
    bench.configure(rt, layout, names, **scenario)
    return layout, scenario, bench.search(rt, "A1")


def test_thesis_layout_27_paths_shortest_to_b11_through_b1_or_b2():
    layout, scenario, found = thesis_run()
    ids = {n.name: n.id for n in layout.nodes}
    by_id = {n.id: n.name for n in layout.nodes}
    expected = oracle.feasible_paths(layout, "A1", scenario["candidates"], scenario["out_of_order"],
                                     scenario["elevators"])
    got = {tuple(by_id[i] for i in path): length for path, length in found["paths"]}
    assert len(found["paths"]) == len(got) == 27  # the thesis' figure, no path reported twice
    assert got == expected
    assert found["complete"] and found["lost"] == 0
    best = tuple(by_id[i] for i in found["best"])
    assert best == oracle.shortest(expected, ids)
    assert best[-1] == "B11" and ("B1" in best or "B2" in best)
    # the tie the thesis names: through B1 and through B2 equally short
    ties = [p for p, length in expected.items() if length == expected[best]]
    assert found["ties"] == len(ties) == 2
    assert {("B1" in p, "B2" in p) for p in ties} == {(True, False), (False, True)}
    assert found["best_len"] == expected[best]


def test_thesis_layout_message_count_and_scans_within_the_bound():
    layout, scenario, found = thesis_run()
    exact = oracle.message_count(layout, "A1", scenario["candidates"], scenario["out_of_order"])
    assert found["messages"] == exact
    assert exact == 296
    bound = oracle.scan_bound(layout, "A1", scenario["candidates"], scenario["out_of_order"])
    assert found["scans"] == 32 <= bound == 216  # one hop per scan, with the mailbox queues of this layout


def test_out_of_order_nodes_drop_requests_and_paths():
    layout = load_layout(LAYOUT)
    scenario = dict(layout.scenarios["thesis"], out_of_order=["B4", "B5", "BL"])
    rt = bench.runtime({n.name: FB_TYPES[n.type] for n in layout.nodes})
    bench.configure(rt, layout, {n.name: n.name for n in layout.nodes}, **scenario)
    found = bench.search(rt, "A1")
    assert found["paths"] == [] and found["best"] == () and found["complete"]  # BL cuts zone B off


def test_a_booked_location_answers_no_second_search():
    layout = load_layout(LAYOUT)
    scenario = layout.scenarios["thesis"]
    by_id = {n.id: n.name for n in layout.nodes}
    rt = bench.runtime({n.name: FB_TYPES[n.type] for n in layout.nodes})
    bench.configure(rt, layout, {n.name: n.name for n in layout.nodes}, **scenario)
    rt.write("A1.PC_END", True)  # an SU identified on the input point: the search books its destination
    rt.write("A1.RFID_ID", 7)
    rt.scan()
    assert rt.read("A1.OCCUPIED")
    first = bench.search(rt, "A1")
    assert by_id[first["best"][-1]] == "B11" and rt.read("B11.BOOKED")
    for _ in range(3):  # the SEARCH service goes back to idle before its next request
        rt.scan()
    second = bench.search(rt, "A1")  # the SU has not moved: B11 stays booked
    got = {tuple(by_id[i] for i in path): length for path, length in second["paths"]}
    others = [c for c in scenario["candidates"] if c != "B11"]
    assert got == oracle.feasible_paths(layout, "A1", others, scenario["out_of_order"], scenario["elevators"])
    assert got and all(p[-1] != "B11" for p in got) and second["complete"]


def test_a_candidate_given_twice_gets_one_storage_request():
    layout = load_layout(LAYOUT)
    scenario = dict(layout.scenarios["thesis"], candidates=["B11", "B10", "B11", "B10", "B6"])
    rt = bench.runtime({n.name: FB_TYPES[n.type] for n in layout.nodes})
    bench.configure(rt, layout, {n.name: n.name for n in layout.nodes}, **scenario)
    found = bench.search(rt, "A1")
    once = ["B11", "B10", "B6"]
    assert found["messages"] == oracle.message_count(layout, "A1", once, scenario["out_of_order"])
    by_id = {n.id: n.name for n in layout.nodes}
    got = [tuple(by_id[i] for i in path) for path, _length in found["paths"]]
    assert len(got) == len(set(got)) == len(oracle.feasible_paths(layout, "A1", once, scenario["out_of_order"],
                                                                  scenario["elevators"]))


def test_an_elevator_between_levels_costs_from_the_last_level_it_passed():
    layout = load_layout(LAYOUT)
    scenario = layout.scenarios["thesis"]
    by_id = {n.id: n.name for n in layout.nodes}
    rt = bench.runtime({n.name: FB_TYPES[n.type] for n in layout.nodes})
    bench.configure(rt, layout, {n.name: n.name for n in layout.nodes}, **scenario)  # BL's car at level 2
    rt.write("BL.CAR_LEVEL", 0)  # the car leaves level 2: its encoder reads no level
    rt.write("AL.CAR_LEVEL", 0)
    found = bench.search(rt, "A1")
    got = {tuple(by_id[i] for i in path): length for path, length in found["paths"]}
    assert got == oracle.feasible_paths(layout, "A1", scenario["candidates"], scenario["out_of_order"],
                                        scenario["elevators"])


def test_the_chosen_route_is_marked_on_its_nodes_and_forgotten_by_the_next_search():
    layout = load_layout(LAYOUT)
    scenario = layout.scenarios["thesis"]
    rt = bench.runtime({n.name: FB_TYPES[n.type] for n in layout.nodes})
    bench.configure(rt, layout, {n.name: n.name for n in layout.nodes}, **scenario)
    by_id = {n.id: n.name for n in layout.nodes}

    def planned():
        """node -> the downstream neighbour its PLAN_k names, or None for PLAN_END (nodes with a mark only)."""
        out = {}
        for node in layout.nodes:
            marks = [k for k in range(1, 7) if rt.read(f"{node.name}.PLAN_{k}")]
            if rt.read(f"{node.name}.PLAN_END"):
                marks.append(None)
            if marks:
                assert len(marks) == 1, (node.name, marks)
                out[node.name] = None if marks[0] is None else by_id[rt.read(f"{node.name}.TO_{marks[0]}")]
        return out

    rt.write("A1.PC_END", True)  # an SU in front of the reader: the route becomes its route and is marked
    rt.write("A1.RFID_ID", 7)
    rt.scan()
    found = bench.search(rt, "A1")
    best = [by_id[i] for i in found["best"]]
    assert best[-1] == "B11"
    assert planned() == {**dict(zip(best, best[1:])), best[-1]: None}
    rt.write("A1.CAND_5", 0)  # B11 no longer a candidate: another route, and nothing left of the first
    rt.write("B11.RUNNING", False)
    for _ in range(3):  # the first SEARCH service back in IDLE
        rt.scan()
    found = bench.search(rt, "A1")
    second = [by_id[i] for i in found["best"]]
    assert second[-1] != "B11"
    assert planned() == {**dict(zip(second, second[1:])), second[-1]: None}
