"""PNML out and back in: equal models, kept ids and layout, same bytes every time."""

import importlib.util
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from lxml import etree

from pnml.pnml_helpers import GOOD, REAL
from strategies import nets
from pn2plc.errors import Pn2plcError
from pn2plc.io.pnml import read_pnml, read_pnml_document, write_pnml
from pn2plc.io.pnml_write import PNML_NS, PTNET_TYPE, pnml_bytes
from pn2plc.io.yaml_net import dump_net_yaml, parse_net_yaml
from pn2plc.model import Constraint, PetriNet, Place, Transition

READABLE = sorted(["yanntm_Philosophers-PT-000005_model.pnml", "yanntm_SharedMemory-PT-000005_model.pnml",
                   "ekkart_samplePTnet.pnml", "ekkart_multi_mutex.pnml", "woped_MailboxUnbounded.pnml",
                   "pipe_Producer_Consumer.xml", "pm4py_running-example.pnml", "pipe_Simple_Coloured_Net.xml",
                   "pipe_Dining_philosophers.xml"])
NS = {"p": PNML_NS}


def silo_net():
    spec = importlib.util.spec_from_file_location(
        "silo_net_for_pnml", Path(__file__).resolve().parents[1] / "export" / "silo_net.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.silo_net()


def check_structure(data: bytes):
    """What other tools rely on: the 2009 namespace, ptnet type, unique NCName ids, arcs between nodes."""
    root = etree.fromstring(data)
    assert root.tag == f"{{{PNML_NS}}}pnml"
    (net,) = root.findall("p:net", NS)
    assert net.get("type") == PTNET_TYPE
    objects = net.findall(".//p:page/*", NS)
    object_ids = [o.get("id") for o in objects]
    assert len(object_ids) == len(set(object_ids))
    nodes = {o.get("id"): etree.QName(o).localname for o in objects if etree.QName(o).localname != "arc"}
    for arc in net.findall(".//p:page/p:arc", NS):
        kinds = {nodes[arc.get("source")], nodes[arc.get("target")]}
        assert kinds == {"place", "transition"}
    for marking in net.findall(".//p:initialMarking/p:text", NS):
        assert int(marking.text) > 0


@pytest.mark.parametrize("name", READABLE)
def test_real_file_round_trip(tmp_path, name):
    doc = read_pnml_document(REAL / name)
    out = tmp_path / "out.pnml"
    write_pnml(doc.net, out, graphics=doc.layout)
    check_structure(out.read_bytes())
    back = read_pnml_document(out)
    assert back.net == doc.net
    assert back.layout == doc.layout
    assert back.ids == {n: doc.ids[n] for n in back.ids}  # node ids survive
    assert pnml_bytes(back.net, back.layout) == out.read_bytes()


@pytest.mark.parametrize("name", READABLE)
def test_pnml_yaml_pnml(tmp_path, name):
    doc = read_pnml_document(REAL / name)
    again = parse_net_yaml(dump_net_yaml(doc.net))
    assert again == doc.net
    first = tmp_path / "first.pnml"
    second = tmp_path / "second.pnml"
    write_pnml(doc.net, first, graphics=doc.layout)
    write_pnml(again, second, graphics=doc.layout)
    assert first.read_bytes() == second.read_bytes()
    # the PNML ids of the original file are the ids of the written one
    written = {e.get("id") for e in etree.parse(str(second)).iterfind(".//p:page/*", NS)
               if etree.QName(e).localname != "arc"}
    assert written == set(doc.ids.values())


def test_yaml_pnml_yaml_rich_net(tmp_path):
    net = silo_net()
    out = tmp_path / "silos.pnml"
    write_pnml(net, out)
    back = read_pnml(out)
    assert back == net
    assert back.place("mon_power").kind == "monitor" and back.place("mon_power").switch == "POWER"
    assert back.constraints == net.constraints and back.instances == net.instances
    assert back.transition("SETTLE2").delay_ms == 2000
    assert dump_net_yaml(back) == dump_net_yaml(net)


@settings(max_examples=60)
@given(nets(), st.sampled_from(["hold", "continue"]))
def test_random_nets_round_trip(net, on_fault):
    net = replace(net, on_fault=on_fault)  # pn2plc's toolspecific block carries the fault policy
    data = pnml_bytes(net)
    check_structure(data)
    assert pnml_bytes(net) == data  # deterministic
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "net.pnml"
        path.write_bytes(data)
        assert read_pnml(path) == net


def test_negative_switchable_monitor_marking_and_unused_fields(tmp_path):
    net = PetriNet("n", (Place("a", 1, label="free text, not an id"), Place("m", -1, kind="monitor", switch="SW",
                                                                            constraint="c")),
                   (Transition("t", "uncontrollable", pre={"a": 1}, post={"m": 2}, edge="level", signal="S",
                               observable=False, priority=-4, label="T 1"),),
                   (Constraint("c", {"a": 2}, 3, switch="SW", text="2*a <= 3"),), {"x": [1, 2, {"y": None}]})
    out = tmp_path / "n.pnml"
    write_pnml(net, out)
    text = out.read_text()
    assert "<initialMarking>" in text and text.count("<initialMarking>") == 1  # only the positive one
    assert read_pnml(out) == net


def test_written_ids_use_labels_when_they_are_valid_ids():
    net = PetriNet("n", (Place("S1_idle", 1, label="p1"), Place("other", label="p1"), Place("x", label="9 bad")),
                   (Transition("go", pre={"S1_idle": 1}, label="t.1"),))
    root = etree.fromstring(pnml_bytes(net))
    ids = [e.get("id") for e in root.iterfind(".//p:page/*", NS)]
    assert ids[:4] == ["p1", "other", "x", "t.1"]


def test_write_is_atomic_on_failure(tmp_path):
    net = PetriNet("n", (Place("bad\x01name"),), ())
    out = tmp_path / "n.pnml"
    out.write_text("old")
    with pytest.raises(Pn2plcError, match="cannot be written as XML"):
        write_pnml(net, out)
    assert out.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["n.pnml"]


def test_auto_layout_is_used_for_nodes_without_position(tmp_path):
    net = read_pnml(GOOD / "nested_pages_references.pnml")
    out = tmp_path / "n.pnml"
    write_pnml(net, out, graphics={"ready": (10, 20)})
    back = read_pnml_document(out)
    assert back.layout["ready"] == (10.0, 20.0)
    assert set(back.layout) == set(net.place_names + net.transition_names)
    assert len(set(back.layout.values())) == len(back.layout)  # no two nodes on one spot


def test_other_tools_edits_are_tolerated(tmp_path):
    """A tool that deleted a node keeps our toolspecific block: the leftover entry is dropped."""
    net = silo_net()
    data = pnml_bytes(net).decode()
    root = etree.fromstring(data.encode())
    page = root.find(".//p:page", NS)
    for element in list(page):
        if element.get("id") == "S2_idle" or element.get("source") == "S2_idle" or element.get("target") == "S2_idle":
            page.remove(element)
    path = tmp_path / "edited.pnml"
    path.write_bytes(etree.tostring(root))
    back = read_pnml(path)
    assert "S2_idle" not in back.place_index
    assert back.transition("END_FIL1").event == "FIL1.FILLOK"


def test_broken_pn2plc_toolspecific_is_located(tmp_path):
    data = pnml_bytes(silo_net()).decode().replace('kind="uncontrollable"', 'kind="sometimes"', 1)
    path = tmp_path / "bad.pnml"
    path.write_text(data)
    with pytest.raises(Pn2plcError) as info:
        read_pnml(path)
    assert "unknown kind 'sometimes'" in str(info.value)
    assert info.value.line is not None and 'toolspecific "pn2plc"' in info.value.element


def test_other_tools_node_data_is_kept_and_net_level_data_dropped(tmp_path):
    doc = read_pnml_document(REAL / "pm4py_running-example.pnml")
    assert len(doc.toolspecific) == 19  # ProM's localNodeID on every place and transition
    first, second = tmp_path / "a.pnml", tmp_path / "b.pnml"
    write_pnml(doc.net, first, graphics=doc)
    again = read_pnml_document(first)
    assert again.toolspecific == doc.toolspecific and again.layout == doc.layout and again.net == doc.net
    write_pnml(again.net, second, graphics=again)
    assert first.read_bytes() == second.read_bytes()
    root = etree.parse(str(first)).getroot()
    place = root.find(".//p:place[@id='n1']", NS)
    (block,) = place.findall("p:toolspecific", NS)
    assert block.get("tool") == "ProM" and block.get("localNodeID") == "7f1c3aed-e921-4a3a-9797-2112565fa242"
    # the NUPN unit structure describes the whole net: not carried over
    mcc = read_pnml_document(REAL / "yanntm_Philosophers-PT-000005_model.pnml")
    write_pnml(mcc.net, first, graphics=mcc)
    assert b'tool="nupn"' not in first.read_bytes()


def test_the_supervised_silo_example_reimports_equal(tmp_path):
    from pn2plc.io import load_net
    from pn2plc.supervisor import synthesize

    example = Path(__file__).resolve().parents[2] / "examples" / "silos" / "net.yaml"
    net = synthesize(load_net(str(example)))
    path = tmp_path / "silos.pnml"
    write_pnml(net, path)
    back = read_pnml(path)
    assert back == net
    # the pour requests drive two FB inputs each; both survive the round trip
    assert back.transition("REQ_POUR_S1_S4").requests == ("EMP1.REQ_EMPTY", "FIL4.REQ_FILL")
    assert [p.name for p in back.monitor_places] == ["mon_pipe", "mon_power"]


def test_a_bad_fault_policy_in_the_toolspecific_block_is_a_located_error(tmp_path):
    net = PetriNet("n", (Place("a", 1),), (Transition("t", pre={"a": 1}),), on_fault="continue")
    data = pnml_bytes(net)
    assert b'on_fault="continue"' in data and b"on_fault" not in pnml_bytes(replace(net, on_fault="hold"))
    path = tmp_path / "net.pnml"
    path.write_bytes(data.replace(b'on_fault="continue"', b'on_fault="stop"'))
    with pytest.raises(Pn2plcError, match=r"on_fault must be hold or continue, not 'stop'") as error:
        read_pnml(path)
    assert error.value.line is not None and str(path) in str(error.value)
