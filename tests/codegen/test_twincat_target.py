"""``--target twincat``: TwinCAT 3 PLC objects (.TcPOU, .TcIO, .TcDUT) in a folder.

Three independent checks of what is written here:

- its XML structure against real TwinCAT files (TcUnit's sources in tests/data/twincat),
  read with lxml: the rules below are asserted on those files first, so they describe
  what TwinCAT writes, then on every emitted file;
- blark, a TwinCAT parser made for this format, parses every declaration and body of
  the emitted objects (it is slow, 10-40 ms a line: the suite gives it the silo example's
  objects but its oop program, and small nets of both styles);
- the embedded runtime runs the folder trace-identical with the reference engine
  (``verify`` and ``simulate --engine st`` included).
"""

from __future__ import annotations

import random
import re
import uuid
from functools import lru_cache
from pathlib import Path

import blark.parse
import pytest
from hypothesis import HealthCheck, given, settings
from lxml import etree

from pn2plc.cli import main
from pn2plc.codegen import generate
from pn2plc.model import PetriNet, Place, Transition
from tests.codegen.codegen_harness import compare
from tests.codegen.codegen_nets import hostile_names_net, reference_net
from tests.strategies import nets_with_traces

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = sorted(p for p in (ROOT / "tests" / "data" / "twincat").iterdir()
                  if p.suffix in (".TcPOU", ".TcIO", ".TcDUT"))
SILOS = ROOT / "examples" / "silos" / "net.yaml"
SUFFIX_OF = {"POU": ".TcPOU", "Itf": ".TcIO", "DUT": ".TcDUT"}
GUID = re.compile(r"\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\}")
# The children of each element, as tag sequences: (element, parent) -> pattern. ``in-itf``: the
# element sits in an interface, whose members have declarations only.
CHILDREN = {
    "TcPlcObject": r"(POU|Itf|DUT)",
    "POU": r"Declaration Implementation( (Method|Property|Action))*",
    "Itf": r"Declaration( (Method|Property))*",
    "DUT": r"Declaration",
    "Method": r"Declaration Implementation",
    "Method in-itf": r"Declaration",
    "Property": r"Declaration( Get)?( Set)?",
    "Property in-itf": r"Declaration( Get)?( Set)?",
    "Get": r"Declaration Implementation", "Set": r"Declaration Implementation",
    "Get in-itf": r"Declaration", "Set in-itf": r"Declaration",
    "Action": r"Implementation",
    "Implementation": r"ST",
    "Declaration": r"", "ST": r"",
}
# TwinCAT writes the attribute since 3.1.4022 at the latest (tcunit_FB_XmlControl.TcPOU has it);
# TcUnit removed it from its other files.
OPTIONAL_ATTRIBUTES = {"TcPlcObject": {"ProductVersion"}}


@lru_cache(maxsize=None)
def fixture_attributes() -> dict:
    """{tag: attribute names} as the real files have them (the same on every element of a tag)."""
    seen: dict = {}
    for path in FIXTURES:
        for element in etree.parse(str(path)).getroot().iter():
            names = set(element.attrib) - OPTIONAL_ATTRIBUTES.get(element.tag, set())
            seen.setdefault(element.tag, set()).add(tuple(sorted(names)))
    assert all(len(sets) == 1 for sets in seen.values()), seen
    return {tag: sets.pop() for tag, sets in seen.items()}


def problems(name: str, data: bytes) -> list:
    """How ``data`` differs from the way TwinCAT writes an object file (empty: it does not)."""
    found = []
    if not data.startswith(b'\xef\xbb\xbf<?xml version="1.0" encoding="utf-8"?>\n<TcPlcObject '):
        found.append("not BOM + XML declaration + LF + <TcPlcObject")
    if b"\r" in data:
        found.append("CR in the file (the files have LF line ends)")
    if not data.endswith(b"</TcPlcObject>"):
        found.append("does not end right after </TcPlcObject>")
    text = data.decode("utf-8-sig")
    root = etree.fromstring(data)
    if root.get("Version") != "1.1.0.1":
        found.append(f"TcPlcObject Version {root.get('Version')}")
    (obj,) = root
    if not name.endswith(SUFFIX_OF[obj.tag]):
        found.append(f"<{obj.tag}> in a {Path(name).suffix} file")
    attributes = fixture_attributes()
    lines = text.split("\n")
    for element in root.iter():
        in_itf = obj.tag == "Itf" and element is not obj
        key = f"{element.tag} in-itf" if in_itf and f"{element.tag} in-itf" in CHILDREN else element.tag
        children = " ".join(child.tag for child in element)
        if key not in CHILDREN or not re.fullmatch(CHILDREN[key], children):
            found.append(f"<{element.tag}> line {element.sourceline}: children {children!r}")
        names = set(element.attrib) - OPTIONAL_ATTRIBUTES.get(element.tag, set())
        if element.tag in attributes and tuple(sorted(names)) != attributes[element.tag]:
            found.append(f"<{element.tag}> line {element.sourceline}: attributes {sorted(element.attrib)}")
        if "Id" in element.attrib and not GUID.fullmatch(element.get("Id")):
            found.append(f"<{element.tag}> Id {element.get('Id')}")
        depth = sum(1 for _ in element.iterancestors())
        if not lines[element.sourceline - 1].startswith(" " * (2 * depth) + "<" + element.tag):
            found.append(f"<{element.tag}> line {element.sourceline}: not indented {2 * depth} spaces")
        if element.tag in ("Declaration", "ST"):
            if not lines[element.sourceline - 1].lstrip().startswith(f"<{element.tag}><![CDATA["):
                found.append(f"<{element.tag}> line {element.sourceline}: its text is not CDATA")
        members = [m.get("Name").upper() for m in element if m.tag in ("Method", "Property", "Action")]
        if members != sorted(members):
            found.append(f"<{element.tag}>: members not sorted by name: {members}")
    return found


@pytest.mark.parametrize("path", FIXTURES, ids=lambda p: p.name)
def test_the_structural_rules_describe_the_real_twincat_files(path):
    assert problems(path.name, path.read_bytes()) == []
    assert fixture_attributes()["POU"] == ("Id", "Name", "SpecialFunc")


def test_the_structural_rules_can_fail():
    good = (FIXTURES[0].parent / "tcunit_FB_StreamBuffer.TcPOU").read_bytes()
    swapped = good.replace(b'<Property Name="Append"', b'<Property Name="ZAppend"', 1)
    no_cdata = good.replace(b"<ST><![CDATA[BufferSize := _BufferSize;]]></ST>", b"<ST>BufferSize := _BufferSize;</ST>", 1)
    for bad in (good.replace(b"\n", b"\r\n"), good[3:], swapped, no_cdata,
                good.replace(b' SpecialFunc="None"', b"", 1), good.replace(b"\n    <Implementation>", b"\n <Implementation>", 1)):
        assert bad != good and problems("FB_StreamBuffer.TcPOU", bad), bad[:200]


@lru_cache(maxsize=None)
def silos(style: str):
    from pn2plc.codegen.bounds import place_bounds
    from pn2plc.io import load_net
    from pn2plc.supervisor import synthesize

    net = load_net(str(SILOS))
    if net.constraints and not net.monitor_places:
        net = synthesize(net)
    return net, generate(net, target="twincat", style=style, bounds=place_bounds(net))


@pytest.mark.parametrize("style", ["oop", "flat"])
def test_every_silo_file_is_structured_like_twincat_writes_it(style):
    _net, project = silos(style)
    assert {".TcPOU", ".TcIO"} <= {Path(name).suffix for name in project.files}
    assert project.mapping["files"] == sorted(project.files)
    assert project.mapping["file"] == "SILOS_COORDINATION.TcPOU"
    for name, data in project.files.items():
        assert problems(name, data) == [], name
    # one object per POU, interface and type of the model, in a file named after it
    model = project.project
    expected = {p.name + ".TcPOU" for p in model.pous} | {i.name + ".TcIO" for i in model.interfaces} \
        | {d.name + ".TcDUT" for d in model.data_types}
    assert set(project.files) == expected


@pytest.mark.parametrize("style", ["oop", "flat"])
def test_members_are_child_elements_with_their_own_ids(style):
    _net, project = silos(style)
    model = project.project
    ids = []
    for pou in (*model.pous, *model.interfaces):
        suffix = ".TcIO" if pou in model.interfaces else ".TcPOU"
        root = etree.fromstring(project.files[pou.name + suffix])
        (obj,) = root
        assert obj.get("Name") == pou.name
        assert sorted(m.get("Name") for m in obj.findall("Method")) == sorted(m.name for m in pou.methods)
        assert sorted(p.get("Name") for p in obj.findall("Property")) == sorted(p.name for p in pou.properties)
        for prop in pou.properties:
            element = obj.find(f"Property[@Name='{prop.name}']")
            assert (element.find("Get") is not None, element.find("Set") is not None) == (prop.has_get, prop.has_set)
        ids += [e.get("Id") for e in root.iter() if "Id" in e.attrib]
    assert len(ids) == len(set(ids)), "an Id is used twice"
    assert all(uuid.UUID(i).version == 5 for i in ids)


def test_the_output_is_deterministic_and_ids_come_from_names_only():
    net = reference_net()
    one = generate(net, target="twincat", style="oop")
    assert generate(net, target="twincat", style="oop").files == one.files
    flat = generate(net, target="twincat", style="flat")

    def ids(project):
        return {(name, e.tag, e.get("Name")): e.get("Id") for name, data in project.files.items()
                for e in etree.fromstring(data).iter() if "Id" in e.attrib}

    program = "CELL_COORDINATION.TcPOU"
    assert ids(one)[(program, "POU", "CELL_COORDINATION")] == ids(flat)[(program, "POU", "CELL_COORDINATION")]
    assert one.files[program] != flat.files[program]
    assert generate(net, target="twincat", style="oop", alloc="dynamic").files[program] != one.files[program]
    renamed = PetriNet("other", net.places, net.transitions, instances=net.instances)
    other = generate(renamed, target="twincat", style="oop")
    assert set(ids(other).values()).isdisjoint(ids(one).values())  # the project is part of the path


def test_body_first_line_is_where_the_program_body_starts():
    _net, project = silos("flat")
    lines = project.files[project.mapping["file"]].decode("utf-8-sig").split("\n")
    body = etree.fromstring(project.files[project.mapping["file"]]).find("POU/Implementation/ST").text
    line = lines[project.mapping["body_first_line"] - 1]
    assert line == "      <ST><![CDATA[" + body.split("\n")[0]


def cdata_breaker_net() -> PetriNet:
    """Names that end a CDATA section (``]]>``) in comments the program carries."""
    places = [Place("a]]>b", 1), Place("c"), Place("]]>")]
    transitions = [Transition("t]]>1", pre={"a]]>b": 1}, post={"c": 1}, guard="G]]>"),
                   Transition("back", kind="uncontrollable", signal="S]]>x", pre={"c": 1}, post={"]]>": 1, "a]]>b": 1})]
    return PetriNet("net ]]> <![CDATA[ & </ST>", places, transitions)


def test_text_holding_a_cdata_end_cannot_break_out():
    net = cdata_breaker_net()
    project = generate(net, target="twincat", style="oop")
    program = project.files[project.mapping["file"]]
    assert b"]]]]><![CDATA[>" in program  # a section was split where the text holds "]]>"
    root = etree.fromstring(program)  # well-formed
    assert [e.tag for e in root.iter()] == [e.tag for e in etree.fromstring(
        program.replace(b"]]]]><![CDATA[>", b"")).iter()]  # the splits add no elements
    declaration = root.find("POU/Declaration").text
    assert "Net: net ]]> <![CDATA[ & </ST>" in declaration  # the text as the IEC comment had it
    for name, data in project.files.items():
        assert problems(name, data) == [], name
    rnd = random.Random(5)
    rows = [{n: rnd.random() < 0.4 for n in net.input_names} for _ in range(120)]
    assert compare(net, project, rows) is None
    flat = generate(net, target="twincat", style="flat")  # the smaller program, for the slow parser
    assert b"]]]]><![CDATA[>" in flat.files[flat.mapping["file"]]
    assert blark_problems({flat.mapping["file"]: flat.files[flat.mapping["file"]]}) == []


# --- blark --------------------------------------------------------------------------


def blark_problems(files: dict) -> list:
    """What blark cannot parse in ``files``, or an object part it did not see."""
    import tempfile

    found = []
    with tempfile.TemporaryDirectory(prefix="pn2plc-blark-") as folder:
        for name, data in sorted(files.items()):
            path = Path(folder) / name
            path.write_bytes(data)
            results = list(blark.parse.parse(path))
            found += [f"{name}: {r.identifier}: {r.exception}" for r in results if r.exception is not None]
            seen = {r.identifier for r in results}
            root = etree.fromstring(data)
            (obj,) = root
            for element in root.iter("Method", "Property"):
                owner = f"{obj.get('Name')}.{element.get('Name')}"
                wanted = ({f"{owner}/declaration"} if element.tag == "Method" else
                          {f"{owner}.{a.tag.lower()}/declaration" for a in element if a.tag in ("Get", "Set")})
                if not wanted <= seen:
                    found.append(f"{name}: blark did not read {sorted(wanted - seen)}")
            body = obj.find("Implementation/ST")
            code = re.sub(r"\(\*.*?\*\)|//[^\n]*", "", body.text or "", flags=re.S) if body is not None else ""
            if code.strip() and f"{obj.get('Name')}/implementation" not in seen:  # blark skips comments only
                found.append(f"{name}: blark did not read the body of {obj.get('Name')}")
    return found


def test_blark_reports_what_it_cannot_parse():
    _net, project = silos("oop")
    name = "SILO.TcPOU"
    broken = project.files[name].replace(b"IN := VALUE;", b"IN := := VALUE;", 1)
    assert broken != project.files[name] and blark_problems({name: broken})


def test_blark_parses_the_silo_objects_of_both_styles():
    """Every silo object but the oop program, whose 640 lines take blark 20 s of CPU (it parses
    them: the random nets below give it oop programs of the same form, smaller)."""
    _net, oop = silos("oop")
    _net, flat = silos("flat")
    program = flat.mapping["file"]
    assert blark_problems({name: data for name, data in oop.files.items() if name != program}) == []
    # The flat style's other files are the oop style's but for the header's style name.
    for name, data in flat.files.items():
        if name != program:
            assert data.replace(b"style: flat", b"style: oop") == oop.files[name], name
    assert blark_problems({program: flat.files[program]}) == []


@settings(max_examples=2, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces(instances=True, max_places=3, max_transitions=3))
def test_blark_parses_random_nets_and_they_run_trace_identical(case):
    net, rows = case
    for style in ("oop", "flat"):
        project = generate(net, target="twincat", style=style)
        assert compare(net, project, rows) is None
        assert blark_problems({project.mapping["file"]: project.files[project.mapping["file"]]}) == []


# --- the runtime ----------------------------------------------------------------------


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces(instances=True))
def test_random_nets_run_trace_identical_in_the_runtime(case):
    net, rows = case
    for style in ("oop", "flat"):
        project = generate(net, target="twincat", style=style)
        for name, data in project.files.items():
            assert problems(name, data) == [], name
        assert compare(net, project, rows) is None


@pytest.mark.parametrize("make", [reference_net, hostile_names_net])
@pytest.mark.parametrize("style", ["oop", "flat"])
def test_reference_nets_run_trace_identical_in_the_runtime(make, style):
    net = make()
    rnd = random.Random(3)
    rows = [{n: rnd.random() < 0.3 for n in net.input_names} for _ in range(300)]
    project = generate(net, target="twincat", style=style)
    for name, data in project.files.items():
        assert problems(name, data) == [], name
    assert compare(net, project, rows) is None


@pytest.mark.parametrize("style", ["oop", "flat"])
def test_the_runtime_loads_the_written_folder_as_it_is(tmp_path, style):
    from pn2plc.st import load_project

    out, again = tmp_path / "out", tmp_path / "again"
    for folder in (out, again):
        assert main(["generate", str(SILOS), "--target", "twincat", "--style", style, "-o", str(folder)]) == 0
    written = sorted(p.name for p in out.iterdir() if p.suffix.startswith(".Tc"))
    assert all((again / name).read_bytes() == (out / name).read_bytes() for name in written)  # same bytes
    _net, project = silos(style)
    assert written == sorted(project.files)
    loaded = load_project(out)  # the folder, as a TwinCAT PLC project's would be read
    assert {name.upper() for name in (*loaded.pous, *loaded.interfaces, *loaded.types)} == \
        {Path(name).stem.upper() for name in written}
    assert main(["verify", str(SILOS), "--artefact", str(out), "--runs", "3", "--scans", "150"]) == 0


@pytest.mark.parametrize("style", ["oop", "flat"])
def test_verify_and_simulate_prove_the_silo_example(tmp_path, style, capsys):
    assert main(["verify", str(SILOS), "--target", "twincat", "--style", style, "--runs", "4",
                 "--scans", "200"]) == 0
    assert "equivalent" in capsys.readouterr().out
    inputs = SILOS.parent / "inputs.csv"
    reference, emitted = tmp_path / "reference.csv", tmp_path / "emitted.csv"
    assert main(["simulate", str(SILOS), "--inputs", str(inputs), "--trace", str(reference)]) == 0
    assert main(["simulate", str(SILOS), "--inputs", str(inputs), "--engine", "st", "--target", "twincat",
                 "--style", style, "--trace", str(emitted)]) == 0
    assert emitted.read_bytes() == reference.read_bytes()


def test_the_closed_loop_runs_the_twincat_objects_as_the_st_files(capsys):
    """simulate --plant loads the emitted files from memory (by name: .TcPOU is a TwinCAT object)."""
    import json

    plant = SILOS.parent / "plant.py"
    runs = {}
    for target in ("twincat", "st"):
        assert main(["simulate", str(SILOS), "--plant", str(plant), "--engine", "st", "--target", target,
                     "--seconds", "3", "--json"]) == 0
        runs[target] = json.loads(capsys.readouterr().out)
    assert runs["twincat"].pop("target") == "twincat" and runs["st"].pop("target") == "st"
    assert runs["twincat"] == runs["st"] and runs["st"]["scans"] == 300


def test_the_header_is_said_once_and_every_other_object_points_to_it():
    from dataclasses import replace

    from pn2plc.codegen.targets.twincat import object_views

    project = generate(reference_net(), target="twincat", style="oop").project
    header = "(* " + project.header + " *)"
    pointer = "The project header is in CELL_COORDINATION.TcPOU. *)"
    texts = {name: etree.fromstring(data).find("*/Declaration").text
             for name, data in generate(reference_net(), target="twincat", style="oop").files.items()}
    assert [name for name, text in texts.items() if header in text] == ["CELL_COORDINATION.TcPOU"]
    assert all(text.split("\n", 1)[0].endswith(pointer) for name, text in texts.items()
               if name != "CELL_COORDINATION.TcPOU")
    # Without a POU that carries it, the first object says it.
    pous = tuple(replace(p, comment=None) if p.comment == project.header else p for p in project.pous)
    views = object_views(replace(project, pous=pous))
    first = views[0]["name"] + ".TcDUT"
    assert views[0]["tag"] == "DUT" and header in views[0]["declaration"]
    assert all(f"The project header is in {first}. *)" in v["declaration"] for v in views[1:])


def test_a_hand_edited_object_is_refused_at_its_line_and_column(tmp_path, capsys):
    assert main(["generate", str(SILOS), "--target", "twincat", "-o", str(tmp_path)]) == 0
    capsys.readouterr()
    silo = tmp_path / "SILO.TcPOU"
    lines = silo.read_bytes().decode("utf-8-sig").split("\n")
    (number, line), = [(k + 1, text) for k, text in enumerate(lines) if text.endswith("[IN := VALUE;]]></ST>")]
    silo.write_bytes(silo.read_bytes().replace(b"IN := VALUE;", b"IN := := VALUE;"))
    assert main(["verify", str(SILOS), "--artefact", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"pn2plc: SILO.TcPOU: POU SILO, line {number}, col {line.index('VALUE') + 1}: "
                   f"expected an expression, found ':='")
