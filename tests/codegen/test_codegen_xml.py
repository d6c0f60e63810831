"""PLCopen XML: the official TC6 v2.01 schema (after the tc6_0200 -> tc6_0201
rewrite for the codesys target), a deep check of every 3S addData block, and
structural conformance with real CODESYS exports."""

import re
import uuid
from pathlib import Path

import pytest
from lxml import etree

from tests.codegen.codegen_nets import hostile_names_net, reference_net
from tests.codegen.codegen_oop_sample import sample_project
from tests.codegen.codegen_tscheck import problems, xml_st_units
from tests.codegen.codegen_xmlcheck import NS201, check_file, deep_errors, embedded_units, schema_errors, to_tc6_0201
from pn2plc.codegen import generate
from pn2plc.codegen.emit_xml import emit, object_id

FIXTURES = Path(__file__).resolve().parents[1] / "data" / "codesys"


def fixture_files():
    files = sorted(FIXTURES.glob("*.xml"))
    assert files, f"the real CODESYS exports are missing from {FIXTURES}"
    return files


def sample_xml() -> bytes:
    return emit(sample_project(), vendor=True, creation="2000-01-01T00:00:00")


@pytest.mark.parametrize("target,style,alloc", [("codesys", "oop", "static"), ("codesys", "oop", "dynamic"),
                                                ("codesys", "flat", "static"), ("plcopen", "flat", "static")])
@pytest.mark.parametrize("make", [reference_net, hostile_names_net])
def test_generated_xml_validates(make, target, style, alloc):
    (data,) = generate(make(), target=target, style=style, alloc=alloc).files.values()
    if target == "plcopen":
        assert b"tc6_0201" in data[:200] and not data.startswith(b"\xef\xbb\xbf")
        assert b"3s-software" not in data
        root = etree.fromstring(data)
        assert schema_errors(root) == []
    else:
        assert data.startswith(b"\xef\xbb\xbf<?xml version=\"1.0\" encoding=\"utf-8\"?>")
        assert b'<project xmlns="http://www.plcopen.org/xml/tc6_0200">' in data
        assert check_file(data) == []


def test_sample_with_every_construct_validates_deeply():
    data = sample_xml()
    root = to_tc6_0201(data)
    labels = [label for label, _ in embedded_units(root)]
    assert "method start" in labels and "property Busy GetAccessor" in labels
    assert "property Busy SetAccessor" in labels and "interface I_SERVICE method start" in labels
    assert schema_errors(root) == [] and deep_errors(root) == []


def test_sample_st_texts_parse():
    for label, text in xml_st_units(sample_xml()):
        assert problems(text) == [], (label, text)


def test_deep_check_catches_what_the_xsd_misses():
    data = sample_xml().decode("utf-8-sig")
    # body before interface inside a Method: the XSD alone accepts it (addData is lax)
    mutated = re.sub(r'(<Method name="helper"[^>]*>)(\s*<interface>.*?</interface>)(\s*<body>.*?</body>)',
                     lambda m: m.group(1) + m.group(3) + m.group(2), data, count=1, flags=re.DOTALL)
    assert mutated != data
    root = to_tc6_0201(mutated.encode())
    assert schema_errors(root) == []
    assert deep_errors(root)


@pytest.mark.parametrize("path", fixture_files(), ids=lambda p: p.name)
def test_checker_accepts_real_codesys_exports(path):
    assert check_file(path.read_bytes()) == []


def test_object_ids_are_stable_uuid5():
    a, b = sample_xml(), sample_xml()
    assert a == b
    root = to_tc6_0201(a)
    flat = [el.get("ObjectId") for el in root.iter() if isinstance(el.tag, str) and el.get("ObjectId")
            and etree.QName(el).localname != "Object"]
    flat += [el.text for el in root.iter(f"{{{NS201}}}ObjectId")]
    assert flat and len(set(flat)) == len(flat)
    assert all(uuid.UUID(i).version == 5 for i in flat)
    listed = {el.get("ObjectId") for el in root.iter(f"{{{NS201}}}Object")}
    assert listed == set(flat) - {None}  # the project structure lists every object
    assert object_id("pou", "SERVICE_FB").encode() in a


def test_interface_as_plain_text_for_every_declaration():
    root = to_tc6_0201(sample_xml())
    q = lambda t: f"{{{NS201}}}{t}"  # noqa: E731
    for tag in ("Method", "Property", "Interface", "GetAccessor", "SetAccessor"):
        for el in root.iter(q(tag)):
            assert el.find(q("InterfaceAsPlainText")) is not None, (tag, el.get("name"))
    for el in list(root.iter(q("pou"))) + list(root.iter(q("dataType"))):
        names = [d.get("name") for d in el.find(q("addData"))]
        assert names[-1].endswith("/objectid")
        assert any(n.endswith("/interfaceasplaintext") for n in names)
    text = etree.tostring(root).decode()
    assert "FUNCTION_BLOCK SERVICE_FB EXTENDS BASE_FB IMPLEMENTS I_SERVICE, I_OTHER" in text
    assert "INTERFACE I_SERVICE EXTENDS I_BASE" in text


def test_creation_datetime(monkeypatch):
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    (data,) = generate(reference_net(), target="codesys").files.values()
    assert b'creationDateTime="2000-01-01T00:00:00"' in data
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    (data,) = generate(reference_net(), target="codesys").files.values()
    assert b'creationDateTime="2023-11-14T22:13:20"' in data
    (data,) = generate(reference_net(), target="codesys", creation_datetime="2024-05-01T08:00:00").files.values()
    assert b'creationDateTime="2024-05-01T08:00:00"' in data


def test_text_escaping_as_codesys_writes_it():
    data = sample_xml().decode("utf-8-sig")
    assert "start := speed &gt; 0;" in data
    assert "<![CDATA[" not in data and "&#" not in data


# --- structural conformance with real exports ------------------------------------

# Children CODESYS writes only with "export declarations as plain text" (absent in the fixtures),
# and interface members none of the fixtures has; their place is documented in the reference notes.
DOCUMENTED = {"Method": ["interface", "body", "InterfaceAsPlainText", "addData"],
              "Property": ["interface", "SetAccessor", "GetAccessor", "InterfaceAsPlainText", "addData"],
              "GetAccessor": ["interface", "body", "InterfaceAsPlainText", "addData"],
              "SetAccessor": ["interface", "body", "InterfaceAsPlainText", "addData"],
              "Interface": ["Methods", "Properties", "Inheritance", "InterfaceAsPlainText", "addData"]}
CONSTRUCTS = ["Method", "Property", "GetAccessor", "SetAccessor", "Interface", "Inheritance", "pou", "pointer",
              "step", "transition", "selectionDivergence", "jumpStep", "actionBlock", "inVariable",
              "SFCSettings", "Flags", "actions", "action"]


def _children(el):
    return [etree.QName(c).localname for c in el if isinstance(c.tag, str)]


def _orders(roots, tag):
    pairs, seen = set(), set()
    for root in roots:
        for el in root.iter(f"{{{NS201}}}{tag}"):
            kids = _children(el)
            seen.update(kids)
            for i, a in enumerate(kids):
                for b in kids[i + 1:]:
                    if a != b:
                        pairs.add((a, b))
    return pairs, seen


@pytest.mark.parametrize("tag", CONSTRUCTS)
def test_structure_matches_real_exports(tag):
    real = [to_tc6_0201(p.read_bytes()) for p in fixture_files()]
    ours = [to_tc6_0201(sample_xml()),
            to_tc6_0201(next(iter(generate(reference_net(), target="codesys").files.values())))]
    real_pairs, real_seen = _orders(real, tag)
    our_pairs, our_seen = _orders(ours, tag)
    assert our_seen, f"the sample emits no {tag}"
    allowed = real_seen | set(DOCUMENTED.get(tag, []))
    assert our_seen <= allowed, f"{tag}: children never written by CODESYS: {our_seen - allowed}"
    documented = DOCUMENTED.get(tag, [])
    for a, b in our_pairs:
        # an order the exports show both ways (CODESYS SP17 writes a Property's accessors either way) is free
        assert (b, a) not in real_pairs or (a, b) in real_pairs, \
            f"{tag}: {a} before {b}, CODESYS writes {b} before {a}"
        if a in documented and b in documented:
            assert documented.index(a) < documented.index(b), f"{tag}: {a} before {b}"


def test_pou_add_data_order_matches_real_exports():
    def sequences(root):
        out = []
        for pou in root.iter(f"{{{NS201}}}pou"):
            add = pou.find(f"{{{NS201}}}addData")
            if add is not None:
                out.append([d.get("name").rsplit("/", 1)[-1] for d in add])
        return out
    order = ["method", "property", "sfcsettings", "interfaceasplaintext", "objectid"]
    real = [s for p in fixture_files() for s in sequences(to_tc6_0201(p.read_bytes()))]
    for seq in real:  # the reference order holds for the real exports...
        known = [x for x in seq if x in order]
        assert known == sorted(known, key=order.index)
    for seq in sequences(to_tc6_0201(sample_xml())):  # ...and for ours
        assert seq == sorted(seq, key=order.index) and seq[-1] == "objectid"


def test_sfc_layout():
    root = to_tc6_0201(sample_xml())
    sfc = next(root.iter(f"{{{NS201}}}SFC"))
    kinds = [etree.QName(c).localname for c in sfc]
    assert kinds[0] == "step" and sfc[0].get("initialStep") == "true"
    assert "selectionDivergence" in kinds and kinds.count("jumpStep") == 2
    assert kinds.count("inVariable") == kinds.count("transition") == 4
    ids = [int(c.get("localId")) for c in sfc.iter() if c.get("localId") is not None]
    assert sorted(ids) == list(range(len(ids)))
    timed = [a for a in sfc.iter(f"{{{NS201}}}action") if a.get("qualifier") == "L"]
    assert timed and timed[0].get("duration") == "T#2s"
    for c in sfc:
        pos = c.find(f"{{{NS201}}}position")
        assert pos is not None and pos.get("x") == "0" and pos.get("y") == "0"


def test_sfc_in_plain_tc6_validates():
    from pn2plc import iec

    project = sample_project()
    sfc_only = iec.Project("seq", (), (project.pou("SEQUENCE"),))
    data = emit(sfc_only, vendor=False, creation="2000-01-01T00:00:00")
    assert b"3s-software" not in data
    assert schema_errors(etree.fromstring(data)) == []


def test_sfc_unreachable_step_is_refused():
    from pn2plc import iec

    body = iec.SfcBody((iec.SfcStep("A", initial=True), iec.SfcStep("B")), ())
    pou = iec.Pou("P", "program", (), body)
    from pn2plc.errors import Pn2plcError

    with pytest.raises(Pn2plcError, match="not reachable"):
        emit(iec.Project("p", (), (pou,)), vendor=True, creation="2000-01-01T00:00:00")


@pytest.mark.parametrize("vendor", [True, False], ids=["codesys", "plcopen"])
def test_emitted_sfc_runs_in_the_iec_runtime(vendor):
    from pn2plc import iec
    from pn2plc.st import Runtime, load_project_text

    seq = sample_project().pou("SEQUENCE")
    data = emit(iec.Project("seq", (), (seq,)), vendor=vendor, creation="2000-01-01T00:00:00")
    rt = Runtime(load_project_text(data.decode("utf-8-sig")), program="SEQUENCE")
    active = []
    for go, stop in [(0, 0), (1, 0), (1, 0), (1, 1), (0, 1), (0, 0)]:
        rt.write("go", bool(go))
        rt.write("stop", bool(stop))
        rt.scan({})
        active.append([s for s in ("Init", "Run", "Halt") if rt.read(f"{s}.X")][0])
        if active[-1] == "Run" and len(active) > 2:
            assert rt.read("lamp")  # N action of Run
    # the divergence tries 'stop AND NOT go' before 'NOT go' (left-to-right priority)
    assert active == ["Init", "Run", "Run", "Run", "Halt", "Init"]


@pytest.mark.parametrize("target,element", [("plcopen", "p"), ("codesys", "xhtml")])
def test_texts_sit_in_the_xhtml_element_each_importer_reads(target, element):
    """CODESYS writes <xhtml>; Beremiz/OpenPLC's importer reads only a <p> directly
    under ST and documentation (both are formattedText: any XHTML element)."""
    project = generate(reference_net(), target=target, style="flat")
    root = etree.fromstring(next(iter(project.files.values())))
    holders = [el for el in root.iter() if isinstance(el.tag, str) and etree.QName(el).localname in
               ("ST", "documentation")]
    assert len(holders) > 5
    for el in holders:
        kids = [etree.QName(k).localname for k in el if isinstance(k.tag, str)]
        assert kids == [element], (etree.QName(el).localname, kids)
        assert etree.QName(el[0]).namespace == "http://www.w3.org/1999/xhtml"
