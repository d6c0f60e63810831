"""A test bench around the warehouse library, emitted and loaded like any project.

``Bench(instances)`` runs the program ``WH_BENCH``: a location map ``MAP`` and
the given node instances (name -> library type), all pointing at ``MAP``. Each
node is called in every scan with ``INIT := INIT_<name>`` (``REQ_SEARCH`` too
for the input point), so a test joins exactly the nodes it wants to the map,
writes their data inputs (``ID``, ``FROM_1`` ...) before, and reads everything
back through the runtime, as an HMI could.
"""

from __future__ import annotations

from pn2plc import iec
from pn2plc.codegen.emit_st import emit
from pn2plc.resources import library_dir
from pn2plc.services.library import Library

NODE_TYPES = ("WH_CONVEYOR", "WH_STORAGE", "WH_DIVERTER", "WH_ELEVATOR", "WH_INPUT")
BOOL = iec.Elementary("BOOL")
_LIB = None


def library() -> Library:
    global _LIB
    if _LIB is None:
        root = library_dir()
        _LIB = Library([root / "services", root / "warehouse"])
    return _LIB


def bench_project(instances: dict) -> iec.Project:
    lib = library()
    interfaces, pous = lib.units(["WH_MAP", *sorted(set(instances.values()))], form="st")
    inputs = [iec.Variable(f"INIT_{name}", BOOL) for name in instances]
    inputs.append(iec.Variable("SEARCH", BOOL))
    local = [iec.Variable("MAP", iec.Derived("WH_MAP"))]
    local += [iec.Variable(name, iec.Derived(type_name), "(PTMAP := ADR(MAP))") for name, type_name in instances.items()]
    lines = ["MAP();"]
    for name, type_name in instances.items():
        search = ", REQ_SEARCH := SEARCH" if type_name == "WH_INPUT" else ""
        lines.append(f"{name}(PTMAP := ADR(MAP), INIT := INIT_{name}{search});")
    program = iec.Pou("WH_BENCH", "program", (iec.VarList("VAR_INPUT", tuple(inputs)),
                                              iec.VarList("VAR", tuple(local))), iec.StBody("\n".join(lines)))
    return iec.Project("wh_bench", (), tuple(pous) + (program,), tuple(interfaces))


_COMPILED: dict = {}


def runtime(instances: dict):
    """A fresh runtime of the bench for ``instances`` (the compiled code is shared)."""
    from pn2plc.st import Runtime, load_project_text
    from pn2plc.st.ast import Project

    key = tuple(instances.items())
    if key not in _COMPILED:
        merged = Project()
        for name, text in sorted(emit(bench_project(instances)).items()):
            merged.merge(load_project_text(text, name))
        _COMPILED[key] = merged
    return Runtime(_COMPILED[key], program="WH_BENCH")


def instance_name(node) -> str:
    return node.name


def configure(rt, layout, names: dict, *, out_of_order=(), elevators=None, candidates=()) -> None:
    """Write every node's data inputs, join them to the map, set the candidates of the input point.

    ``names``: node name -> bench instance name. Elevator cars stand at
    ``elevators[name]``, else at the node's layout level.
    """
    elevators = elevators or {}
    for node in layout.nodes:
        inst = names[node.name]
        for key, value in layout.fb_data(node.name).items():
            rt.write(f"{inst}.{key}", value)
        rt.write(f"{inst}.RUNNING", node.name not in out_of_order)
        if node.type == "elevator":
            rt.write(f"{inst}.CAR_LEVEL", elevators.get(node.name, node.level))
        rt.write(f"INIT_{inst}", True)
    for _ in range(3):
        rt.scan()
    for node in layout.nodes:
        rt.write(f"INIT_{names[node.name]}", False)
    rt.scan()
    assert rt.read("MAP.NODE_COUNT") == len(layout.nodes)
    entry = names[next(n.name for n in layout.nodes if n.type == "input")]
    ids = {n.name: n.id for n in layout.nodes}
    for k in range(1, 9):
        rt.write(f"{entry}.CAND_{k}", ids[candidates[k - 1]] if k <= len(candidates) else 0)


def search(rt, entry: str, max_scans: int = 100_000) -> dict:
    """Run the input point's SEARCH service to its completion and read what it found."""
    searches = rt.read(f"{entry}.SEARCHES")
    rt.write("SEARCH", True)
    rt.scan()
    rt.write("SEARCH", False)
    for _ in range(max_scans):
        rt.scan()
        if rt.read(f"{entry}.SEARCHES") > searches:
            break
    else:
        raise AssertionError(f"the search did not end within {max_scans} scans")
    paths = []
    for n in range(1, rt.read(f"{entry}.PATHS") + 1):
        hops = rt.read(f"{entry}.ANS_HOPS[{n}]")
        paths.append((tuple(rt.read(f"{entry}.ANS_PATH[{n},{k}]") for k in range(1, hops + 1)),
                      rt.read(f"{entry}.ANS_LEN[{n}]")))
    best_hops = rt.read(f"{entry}.BEST_HOPS")
    return {"paths": paths, "complete": rt.read(f"{entry}.COMPLETE"),
            "best": tuple(rt.read(f"{entry}.BEST[{k}]") for k in range(1, best_hops + 1)),
            "best_len": rt.read(f"{entry}.BEST_LEN"), "ties": rt.read(f"{entry}.BEST_TIES"),
            "messages": rt.read(f"{entry}.SEARCH_MESSAGES"), "scans": rt.read(f"{entry}.SEARCH_SCANS"),
            "lost": rt.read("MAP.LOST")}
