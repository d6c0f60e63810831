"""The warehouse FBs used directly (no layout file): joining the map, long chains, one hop per scan."""

from tests.warehouse import bench, oracle

from pn2plc.sim.warehouse_layout import FB_TYPES, Layout, Node


def chain(n: int, rising: bool = False) -> Layout:
    """N1 (input point) -> N2 -> ... -> Nn (storage), one-way links, built directly (no 24-node layout limit).

    Node Ni has number i, or n + 1 - i when ``rising``: then every answer goes to a node the map
    cycles later in the same scan, and only the mailbox's time stamp keeps it from moving on at once."""
    nodes = tuple(Node(f"N{i}", n + 1 - i if rising else i,
                       "input" if i == 1 else "storage" if i == n else "conveyor", "Z", 1, 10)
                  for i in range(1, n + 1))
    if rising:
        nodes = tuple(reversed(nodes))
    return Layout("chain", 1, nodes, tuple((f"N{i}", f"N{i + 1}") for i in range(1, n)), {})


def search_chain(n: int, rising: bool = False) -> tuple:
    layout = chain(n, rising)
    rt = bench.runtime({nd.name: FB_TYPES[nd.type] for nd in layout.nodes})
    bench.configure(rt, layout, {nd.name: nd.name for nd in layout.nodes}, candidates=[f"N{n}"])
    return rt, bench.search(rt, "N1")


def test_a_number_taken_by_another_node_is_refused_and_the_first_node_keeps_it():
    rt = bench.runtime({"C2": "WH_CONVEYOR", "C3": "WH_CONVEYOR"})
    rt.write("C2.ID", 2)
    rt.write("C3.ID", 2)
    rt.write("INIT_C2", True)
    rt.write("INIT_C3", True)
    for _ in range(3):  # as configure(): the INIT services start and step
        rt.scan()
    assert rt.read("C2.JOINED") and not rt.read("C3.JOINED")
    assert rt.read("MAP.NODE_COUNT") == 1
    rt.write("INIT_C2", False)
    rt.write("INIT_C3", False)
    rt.scan()
    rt.write("C2.JOINED", False)
    rt.write("INIT_C2", True)  # the owner of the number may join again
    for _ in range(3):
        rt.scan()
    assert rt.read("C2.JOINED") and rt.read("MAP.NODE_COUNT") == 1


def test_an_answer_too_long_for_a_path_is_lost_and_the_search_incomplete():
    # a candidate 25 hops upstream of the input point: its answer fills 24 path slots at N2
    rt, found = search_chain(26)
    assert found["lost"] == 1 and rt.read("MAP.DROPPED") == 0
    assert not found["complete"] and found["paths"] == []


def test_a_24_node_chain_is_searched_completely():
    _rt, found = search_chain(24)
    assert found["complete"] and found["lost"] == 0
    assert found["paths"] == [(tuple(range(1, 25)), 240)]


def test_a_message_moves_one_hop_per_scan():
    # the request reaches N8 in the search's first scan, the answer then takes one scan per node back to N1
    for n, rising in ((2, False), (5, True), (8, False), (8, True)):
        _rt, found = search_chain(n, rising)
        assert found["complete"] and found["messages"] == n and len(found["paths"]) == 1
        assert found["scans"] == n + 1 == oracle.scan_bound(chain(n, rising), "N1", [f"N{n}"])  # the bound is tight
