"""Structure of the generated code: interface conventions, mapping, header,
tree-sitter acceptance of every ST text, options and their errors."""

import json
import re

import pytest

from tests.codegen.codegen_nets import hostile_names_net, reference_net
from tests.codegen.codegen_tscheck import problems, xml_st_units
from tests.support.hash_seed import in_another_process
from pn2plc.codegen import generate
from pn2plc.codegen.names import is_valid_identifier
from pn2plc.errors import Pn2plcError
from pn2plc.model import PetriNet, Place, Transition

COMBOS = [("st", "flat", "static"), ("st", "oop", "static"), ("st", "oop", "dynamic"),
          ("codesys", "flat", "static"), ("codesys", "oop", "static"), ("codesys", "oop", "dynamic"),
          ("plcopen", "flat", "static")]


def st_texts(project):
    if project.target == "st":
        return [(name, data.decode("utf-8")) for name, data in project.files.items()]
    (data,) = project.files.values()
    return xml_st_units(data)


@pytest.mark.parametrize("target,style,alloc", COMBOS)
@pytest.mark.parametrize("make", [reference_net, hostile_names_net])
def test_tree_sitter_accepts_every_st_text(make, target, style, alloc):
    project = generate(make(), target=target, style=style, alloc=alloc)
    texts = st_texts(project)
    assert texts
    for label, text in texts:
        assert problems(text) == [], (label, text[:400])


@pytest.mark.parametrize("target,style,alloc", COMBOS)
def test_identifiers_in_hostile_net_are_safe(target, style, alloc):
    project = generate(hostile_names_net(), target=target, style=style, alloc=alloc)
    m = project.mapping
    names = [i["name"] for i in m["inputs"]] + [t["request"] for t in m["transitions"].values() if "request" in t]
    assert all(is_valid_identifier(n) for n in names)
    assert len({n.upper() for n in names}) == len(names)
    assert "M" not in {n.upper() for n in names} and "FAULT" not in {n.upper() for n in names}
    assert is_valid_identifier(m["program"])
    # no comment can be closed early: comment markers pair up and never nest
    for _label, text in st_texts(project):
        depth = 0
        for match in re.finditer(r"\(\*|\*\)", text):
            depth += 1 if match.group() == "(*" else -1
            assert depth in (0, 1), text[max(0, match.start() - 80):match.end()]
        assert depth == 0
        assert "t *) evil" not in text and "Füllstand *)" not in text


def test_flat_interface_conventions():
    net = reference_net()
    p = generate(net, target="st", style="flat")
    text = p.files[f"{p.program}.st"].decode()
    m = p.mapping
    assert p.program == "CELL_COORDINATION"
    decl = text.split("END_VAR")
    assert re.search(r"VAR_INPUT\n    ENABLE : BOOL := TRUE;.*\n    RESET : BOOL;.*\n    ACK : BOOL;.*\n"
                     r"(\s+\w+ : BOOL;.*\n)+", text)
    inputs = [i["name"] for i in m["inputs"]]
    assert inputs == ["LOW", "GO", "POWER"]  # DRV1.RUNOK is an FB output, not an input
    assert m["transitions"]["finish"]["signal"] == {"origin": "fb_output", "path": "DRV1.RUNOK"}
    assert m["transitions"]["refill"]["signal"] == {"origin": "input", "path": "LOW"}
    assert m["transitions"]["start"]["request"] == "start"
    assert m["transitions"]["start"]["request_is_output"] is False
    assert m["transitions"]["start"]["drives"] == ["DRV1.REQ_RUN"]
    assert m["transitions"]["deliver"]["request_is_output"] is True
    assert m["transitions"]["start"]["guard"] == {"origin": "input", "path": "GO"}
    assert m["places"]["idle"]["marking"] == "Marking.idle"
    assert m["places"]["mon_power"]["switch"] == "POWER"
    assert m["transitions"]["finish"]["fault"] == "Faults.finish" and m["transitions"]["refill"]["fault"] == "Faults.refill"
    assert "Marking : CELL_MARKING;" in text
    marking = p.files["CELL_MARKING.st"].decode()
    assert "idle : DINT := 2;" in marking and "busy : DINT;" in marking  # no bounds given: DINT
    assert "DRV1 : DRIVE := (PTAXIS := ADR(AX1), SPEED := 1500);" in text
    assert "AX1 : AXIS;" in text
    assert "IF start OR PN_REQ_LAST[1] OR (DRV1.NSERVICES > 0) THEN" in text
    assert "PN_REQ_LAST[1] := start;" in text and "DRV1(REQ_RUN := PN_REQ_LAST[1]);" in text
    assert decl[1].startswith("\nVAR_OUTPUT RETAIN\n") and "Marking : CELL_MARKING;" in decl[1]  # kept by a warm start
    assert "deliver : BOOL;" in decl[2] and decl[2].startswith("\nVAR_OUTPUT\n")  # the other outputs
    assert "PN_TMR : ARRAY[1..1] OF TON;" in text and m["transitions"]["cool"]["timer"] == "PN_TMR[1]"
    portable = generate(net, target="plcopen", style="flat")  # no ARRAY OF TON: ed. 2 compilers lack it
    xml = b"".join(portable.files.values()).decode()
    assert re.search(r'<variable name="PN_TMR_1">\s*<type>\s*<derived name="TON" />', xml)
    assert "OF TON" not in xml and portable.mapping["transitions"]["cool"]["timer"] == "PN_TMR_1"
    assert text.index("AX1 : AXIS;") < text.index("DRV1 : DRIVE")  # pointer targets are declared first


def test_mapping_lines_point_at_the_code():
    for style in ("flat", "oop"):
        p = generate(reference_net(), target="st", style=style)
        lines = p.files[f"{p.program}.st"].decode().split("\n")
        first = p.mapping["body_first_line"]
        for name, t in p.mapping["transitions"].items():
            evaluate = lines[first + t["lines"]["evaluate"] - 2]
            assert t["candidate"] in evaluate and evaluate.strip().startswith("IF"), (style, name, evaluate)
            comment = lines[first + t["lines"]["evaluate"] - 3]
            assert f" {name} [" in comment
            fire = lines[first + t["lines"]["fire"] - 2]
            assert ("Marking." in fire) if style == "flat" else (".fire()" in fire or "OVERFLOW" in fire)
        for name, pl in p.mapping["places"].items():
            for ln in pl["lines"]:
                text = lines[first + ln - 2]
                assert text.strip().startswith(pl["marking"] + " :=")  # oop: the copy into Marking


def test_marking_type_from_bounds():
    net = reference_net()
    small = {p.name: 5 for p in net.places}
    p = generate(net, target="st", style="flat", bounds=small)
    text = p.files[f"{p.program}.st"].decode()
    assert "idle : INT := 2;" in p.files["CELL_MARKING.st"].decode() and "OVERFLOW := TRUE;  (* refused" not in text
    big = dict(small, idle=40000)
    files = generate(net, target="st", style="flat", bounds=big).files
    text = files["CELL_COORDINATION.st"].decode()
    assert "idle : DINT := 2;" in files["CELL_MARKING.st"].decode() and "(Marking.busy > 2147483646)" in text
    oop = generate(net, target="st", style="oop", bounds=small).files
    assert "TYPE PN_MARKING : INT;" in oop["PN_MARKING.st"].decode()


def test_header_has_version_input_digest_and_options(tmp_path):
    import hashlib

    from pn2plc import __version__

    src = tmp_path / "cell.yaml"
    src.write_text("# stands for the net's source file\n")
    net = PetriNet("cell", reference_net().places, reference_net().transitions,
                   instances=reference_net().instances, source=str(src))
    p = generate(net, target="st", style="oop", alloc="dynamic")
    text = p.files["CELL_COORDINATION.st"].decode()
    digest = hashlib.sha256(src.read_bytes()).hexdigest()
    assert f"pn2plc {__version__}" in text and f"cell.yaml sha256 {digest}" in text
    assert "Target: st; style: oop; alloc: dynamic" in text
    assert not re.search(r"20\d\d-\d\d-\d\d", text)  # no timestamp in code text
    assert p.mapping["input"] == {"file": "cell.yaml", "sha256": digest}


def test_dynamic_alloc_uses_new_and_static_does_not():
    dyn = generate(reference_net(), target="st", style="oop", alloc="dynamic").files["CELL_COORDINATION.st"]
    sta = generate(reference_net(), target="st", style="oop").files["CELL_COORDINATION.st"]
    assert b"__NEW(PN_ARC)" in dyn and b"PN_ALLOC_FAULT" in dyn
    assert b"__NEW" not in sta and b"PN_ARCS : ARRAY[1.." in sta


def test_switchable_monitor_gate_in_oop():
    text = generate(reference_net(), target="st", style="oop").files["CELL_COORDINATION.st"].decode()
    assert "PGATE := ADR(POWER)" in text


def test_arc_data_is_sparse():
    # 200 places, 100 transitions with 3 arcs each: tables are sized by arcs, not places x transitions
    places = [Place(f"p{i}", 1) for i in range(200)]
    trs = [Transition(f"t{i}", pre={f"p{i}": 1, f"p{i + 1}": 1}, post={f"p{i + 2}": 1}) for i in range(100)]
    net = PetriNet("sparse", places, trs)
    text = generate(net, target="st", style="oop").files["SPARSE_COORDINATION.st"].decode()
    size = int(re.search(r"PN_ARC_T : ARRAY\[1\.\.(\d+)\]", text).group(1))
    assert size == sum(len(net.pre_arcs[t]) + len(net.change_arcs[t]) for t in range(100)) < 200 * 100


@pytest.mark.parametrize("kwargs,message", [
    ({"target": "plcopen", "style": "oop"}, "plcopen target has no OOP"),
    ({"target": "st", "style": "flat", "alloc": "dynamic"}, "dynamic applies to the oop style"),
    ({"target": "pdf"}, "unknown target"),
    ({"style": "fancy"}, "unknown style"),
])
def test_bad_options(kwargs, message):
    with pytest.raises(Pn2plcError, match=message):
        generate(reference_net(), **kwargs)


def test_bad_bindings_are_located_errors():
    base = reference_net()
    bad = PetriNet("x", base.places, [Transition("a", pre={"idle": 1}, request="NOPE.REQ")])
    with pytest.raises(Pn2plcError, match="instance 'NOPE'") as e:
        generate(bad)
    assert e.value.element == "transition 'a'"
    for value, message in (([1], "cannot use"), ("%IX0.5", "cannot be a direct address"),
                           (float("nan"), "not a finite number"), (2 ** 70, "does not fit a LINT")):
        bad = PetriNet("x", base.places, [Transition("a", pre={"idle": 1})],
                       instances={"F": {"type": "X", "p": value}})
        with pytest.raises(Pn2plcError, match=message) as e:
            generate(bad)
        assert e.value.element == "instance 'F'"


@pytest.mark.parametrize("value,text", [(1500, "1500"), (-3, "-3"), (60.0, "60.0"), (1e20, "1.0E+20"),
                                        (2.5e-07, "2.5E-07"), (True, "TRUE"), ("T#1m30s", "T#1m30s")])
def test_parameters_are_iec_literals(value, text):
    base = reference_net()
    net = PetriNet("x", base.places, [Transition("a", pre={"idle": 1})], instances={"F": {"type": "X", "P": value}})
    project = generate(net, target="st", style="flat")
    assert f"F : X := (P := {text});" in project.files["X_COORDINATION.st"].decode()


def reference_codesys_oop():
    project = generate(reference_net(), target="codesys", style="oop")
    return project.mapping_json(), dict(project.files)


def test_mapping_is_json_and_deterministic():
    mapping, files = reference_codesys_oop()
    assert json.loads(mapping)["program"] == "CELL_COORDINATION"
    # the same in another process, under another hash seed (set order cannot leak out)
    assert in_another_process(reference_codesys_oop) == (mapping, files)


def test_empty_phases_and_minimal_net():
    net = PetriNet("tiny", [Place("a", 1)], [Transition("go", pre={"a": 1})])
    for target, style in (("st", "flat"), ("st", "oop"), ("codesys", "oop"), ("plcopen", "flat")):
        p = generate(net, target=target, style=style)
        for label, text in st_texts(p):
            assert problems(text) == [], label
            assert "ARRAY[1..0]" not in text


def test_auto_bounds_use_the_analysis():
    bounded = PetriNet("ring", [Place("a", 1), Place("b")],
                       [Transition("go", pre={"a": 1}, post={"b": 1}),
                        Transition("back", kind="uncontrollable", pre={"b": 1}, post={"a": 1})])
    assert generate(bounded, target="st", style="flat", bounds="auto").mapping["marking_type"] == "INT"
    growing = PetriNet("grow", [Place("a", 1)], [Transition("more", pre={"a": 1}, post={"a": 2})])
    p = generate(growing, target="st", style="flat", bounds="auto")
    assert p.mapping["marking_type"] == "DINT" and "OVERFLOW := TRUE" in p.files["GROW_COORDINATION.st"].decode()


def test_library_fb_types_of_instances_are_shipped(tmp_path, monkeypatch):
    from pn2plc.codegen import library

    lib = tmp_path / "library"
    (lib / "net").mkdir(parents=True)
    for f in library.library_dir().joinpath("net").glob("*.st"):
        (lib / "net" / f.name).write_bytes(f.read_bytes())
    (lib / "silos").mkdir()
    (lib / "silos" / "TANK.st").write_text(
        "FUNCTION_BLOCK TANK\nVAR_OUTPUT\n    LEVEL : INT;\nEND_VAR\nLEVEL := LEVEL;\nEND_FUNCTION_BLOCK\n")
    (lib / "silos" / "FILL.st").write_text(
        "FUNCTION_BLOCK FILL\nVAR_INPUT\n    REQ : BOOL;\n    PTTANK : POINTER TO TANK;\nEND_VAR\n"
        "VAR_OUTPUT\n    DONE : BOOL;\nEND_VAR\nDONE := REQ;\nEND_FUNCTION_BLOCK\n")
    monkeypatch.setattr(library, "library_dir", lambda: lib)
    library.fb_catalog.cache_clear()
    library.net_runtime.cache_clear()
    try:
        net = PetriNet("f", [Place("a", 1), Place("b")],
                       [Transition("go", pre={"a": 1}, post={"b": 1}, request="F1.REQ"),
                        Transition("ok", kind="uncontrollable", pre={"b": 1}, post={"a": 1}, event="F1.DONE")],
                       instances={"T1": {"type": "TANK"}, "F1": {"type": "FILL", "tank": "T1"},
                                  "X": {"type": "ELSEWHERE"}})
        p = generate(net, target="st", style="flat")
        assert {"TANK.st", "FILL.st", "F_COORDINATION.st"} <= set(p.files)
        text = p.files["F_COORDINATION.st"].decode()
        assert "F1 : FILL := (PTTANK := ADR(T1));" in text
        # FILL has no NSERVICES output: it is called on its request and once after it (the pin FALSE)
        assert "IF go OR PN_REQ_LAST[1] THEN" in text and "NSERVICES" not in text
        assert "external FB types (not in library/, declared and called only): ELSEWHERE" in p.report
    finally:
        library.fb_catalog.cache_clear()
        library.net_runtime.cache_clear()


def _program_variables(project):
    pou = project.project.pou(project.program)
    return [v.name for vl in pou.var_lists for v in vl.variables]


@pytest.mark.parametrize("target,style,alloc", COMBOS)
def test_program_machinery_is_prefixed_and_listed(target, style, alloc):
    """Every variable of the coordination program is interface, PN_-prefixed
    machinery listed in PROGRAM_INTERNAL, or a name that comes from the net."""
    from pn2plc.codegen.plan import PROGRAM_INTERFACE, PROGRAM_INTERNAL, timer_names

    project = generate(reference_net(), target=target, style=style, alloc=alloc)
    m = project.mapping
    from_net = ({i["name"] for i in m["inputs"]} | {t["request"] for t in m["transitions"].values() if "request" in t}
                | {i["name"] for i in m["instances"].values()})
    for name in _program_variables(project):
        if name in from_net or name in PROGRAM_INTERFACE:
            continue
        assert name in PROGRAM_INTERNAL + timer_names(project.plan.net), name


@pytest.mark.parametrize("target,style,alloc", COMBOS)
def test_net_names_like_the_old_machinery_names_are_kept(target, style, alloc):
    """A signal K, a request READY or an instance MEM keep their names: the
    program's own variables are prefixed and cannot clash with them."""
    places = [Place("a", 1), Place("b")]
    transitions = [Transition("READY", pre={"a": 1}, post={"b": 1}, guard="CAND", request="MEM.REQ"),
                   Transition("back", kind="uncontrollable", signal="K", pre={"b": 1}, post={"a": 1}),
                   Transition("wait", kind="timed", delay_ms=10, pre={"b": 1}, post={"b": 1}),
                   Transition("transitions", pre={"a": 1}, post={"a": 1}, guard="TMR")]
    net = PetriNet("plain", places, transitions, instances={"MEM": {"type": "VALVE"}})
    project = generate(net, target=target, style=style, alloc=alloc)
    m = project.mapping
    assert sorted(i["name"] for i in m["inputs"]) == ["CAND", "K", "TMR"]
    assert "PN_TMR_1" in _program_variables(project) or "PN_TMR" in _program_variables(project)
    assert m["transitions"]["READY"]["request"] == "READY"
    assert m["transitions"]["transitions"]["request"] == "transitions"
    assert m["instances"]["MEM"]["name"] == "MEM"
    names = [n.upper() for n in _program_variables(project)]
    assert len(names) == len(set(names))


def test_report_lists_every_rename():
    project = generate(hostile_names_net(), target="st", style="flat")
    report = project.report
    for entry in project.mapping["inputs"]:
        if entry["name"] != entry["original"]:
            assert f"input {entry['original']!r} -> {entry['name']}" in report
    assert "request of 'IF' -> IF_REQ" in report
    assert "input 'FAULT' -> FAULT_2" in report
    assert "names changed" not in generate(reference_net(), target="st", style="flat").report


@pytest.mark.parametrize("transitions,instances,message", [
    ([Transition("go", pre={"a": 1}, request="V.OPEN", guard="V.Ready"),
      Transition("done", kind="uncontrollable", pre={"a": 1}, event="V.READY")],
     {"V": {"type": "VALVE"}}, "'V.Ready' and 'V.READY' are the same FB pin"),
    ([Transition("go", pre={"a": 1}, request="V.open"), Transition("go2", pre={"a": 1}, request="V.OPEN")],
     {"V": {"type": "VALVE"}}, "'V.OPEN' and 'V.open' are the same FB pin"),
    ([Transition("go", pre={"a": 1}, request="V.OPEN")], {"V": {"type": "VALVE", "call": "never"}},
     "call: never, but the net drives"),
    ([Transition("go", pre={"a": 1}, request="V.OPEN")], {"V": {"type": "VALVE", "OPEN": 5}},
     "'OPEN' is both a parameter and a request input"),
    ([Transition("done", kind="uncontrollable", pre={"a": 1}, event="V.OK")], {"V": {"type": "VALVE", "OK": True}},
     "'OK' is both a parameter (an input) and an output"),
    ([Transition("go", pre={"a": 1}, request="V.OK"),
      Transition("done", kind="uncontrollable", pre={"a": 1}, event="V.OK")], {"V": {"type": "VALVE"}},
     "'OK' is both a request input and an output"),
])
def test_conflicting_uses_of_an_fb_pin_are_located_errors(transitions, instances, message):
    net = PetriNet("pins", [Place("a", 1)], transitions, instances=instances)
    with pytest.raises(Pn2plcError, match=re.escape(message)) as e:
        generate(net, target="st", style="flat")
    assert e.value.element


@pytest.mark.parametrize("fb_type", ["M", "PN_K", "X_COORDINATION", "PN_PLACE", "places"])
def test_fb_type_names_the_program_needs_are_refused(fb_type):
    net = PetriNet("x", [Place("a", 1)], [Transition("t", pre={"a": 1})],
                   instances={"F": {"type": fb_type}, "G": {"type": fb_type}})
    with pytest.raises(Pn2plcError, match=f"type '{fb_type}' is a name the generated code needs") as e:
        generate(net, target="st", style="flat")
    assert e.value.element == "instance 'F'"


def test_lint_range_of_parameters():
    base = reference_net()
    for value, ok in ((-2 ** 63, True), (2 ** 63 - 1, True), (2 ** 63, False), (-2 ** 63 - 1, False)):
        net = PetriNet("x", base.places, [Transition("a", pre={"idle": 1})], instances={"F": {"type": "X", "P": value}})
        if ok:
            assert f"P := {value}" in generate(net, target="st", style="flat").files["X_COORDINATION.st"].decode()
        else:
            with pytest.raises(Pn2plcError, match="does not fit a LINT"):
                generate(net, target="st", style="flat")


@pytest.mark.parametrize("pointers,expected", [
    ({"A": "B"}, ["B", "A", "C"]),                      # a target first
    ({"A": "A"}, ["A", "B", "C"]),                      # a self-pointer changes nothing
    ({"A": "B", "B": "A"}, ["A", "B", "C"]),            # a cycle keeps the net order
    ({"C": "A", "A": "B", "B": "A"}, ["A", "B", "C"]),  # after the cycle it points at
    ({"A": "C", "B": "C"}, ["C", "A", "B"]),
])
def test_pointer_targets_are_declared_first(pointers, expected):
    from pn2plc.codegen.plan import InstancePlan
    from pn2plc.codegen.program import declaration_order

    instances = [InstancePlan(name, name, "T", None, [], pointers={"PT": pointers[name]} if name in pointers else {})
                 for name in "ABC"]
    assert [i.name for i in declaration_order(instances)] == expected
