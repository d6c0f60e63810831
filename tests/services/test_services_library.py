"""The shipped service library: every spec loads, its FBs emit, validate and parse.

XML: the TC6 v2.01 XSD plus the deep check of the 3S addData content (as for
the coordination program). ST: the independent tree-sitter grammar, on the
.st files and on every ST fragment of the XML.
"""

import pytest

from pn2plc import iec
from pn2plc.services.library import Library
from tests.codegen.codegen_tscheck import problems, xml_st_units
from tests.codegen.codegen_xmlcheck import check_file
from tests.services.harness import emit_files
from tests.support.hash_seed import in_another_process

LIB = Library()
ALL = LIB.names()


def library_project(form):
    interfaces, pous = LIB.units(ALL, form=form)
    return iec.Project("silo_library", (), pous, interfaces)


def test_library_contents():
    assert ALL == ["EMPTYING", "FILLING", "HEATING", "MIXING", "SILO", "SILO_WITH_MIXER_AND_HEATER",
                   "SUSPEND_AND_RESET", "WH_CONVEYOR", "WH_DIVERTER", "WH_ELEVATOR", "WH_INPUT", "WH_MAP",
                   "WH_NODE", "WH_STORAGE"]
    kinds = {n: LIB.spec(n).kind for n in ALL}
    assert kinds["SUSPEND_AND_RESET"] == "interface"
    assert kinds["SILO"] == kinds["SILO_WITH_MIXER_AND_HEATER"] == "device"
    for name in ("FILLING", "EMPTYING", "HEATING", "MIXING"):
        spec = LIB.spec(name)
        assert spec.kind == "service" and "SUSPEND_AND_RESET" in spec.implements
        assert spec.dfb.name == "PTSILO" and spec.dfb.parameter == "silo"
        assert spec.services[0].name == "INIT" and spec.services[0].completion == "INITOK"


def test_dependency_order():
    order = [s.name for s in LIB.closure(["HEATING", "FILLING"])]
    assert order == ["SUSPEND_AND_RESET", "SILO", "SILO_WITH_MIXER_AND_HEATER", "HEATING", "FILLING"]


def test_silo_dfbs():
    silo = LIB.spec("SILO")
    assert [v.name for v in silo.inputs] == ["EMPTY_LEVEL", "FULL_LEVEL", "INIT"]
    assert [v.name for v in silo.outputs] == ["IN", "OUT", "NSERVICES", "INITOK"]
    assert [m.name for m in silo.methods] == ["Set_Init", "Set_In", "Set_Out"]
    derived = LIB.spec("SILO_WITH_MIXER_AND_HEATER")
    assert derived.extends == "SILO"
    assert [p.name for p in derived.properties] == ["TEMPERATURE"]
    assert LIB.field_io("SILO_WITH_MIXER_AND_HEATER") == (
        [("EMPTY_LEVEL", "BOOL"), ("FULL_LEVEL", "BOOL"), ("THERMOMETER", "REAL")],
        [("IN", "BOOL"), ("OUT", "BOOL"), ("MIX", "BOOL"), ("RES", "BOOL")])
    assert LIB.is_a("SILO_WITH_MIXER_AND_HEATER", "SILO") and not LIB.is_a("SILO", "SILO_WITH_MIXER_AND_HEATER")


def test_service_fb_interface():
    pou = next(p for p in LIB.units(["HEATING"], "sfc")[1] if p.name == "HEATING")
    lists = {vl.kind: [v.name for v in vl.variables] for vl in pou.var_lists}
    assert lists["VAR_INPUT"] == ["PTSILO", "INIT", "REQ_HEAT", "T_HEAT"]
    assert lists["VAR_OUTPUT"] == ["INITOK", "HEATOK", "NSERVICES", "SERVICE"]
    assert pou.implements == ("SUSPEND_AND_RESET",)
    assert [m.name for m in pou.methods] == ["Suspend", "Reset"]
    ptr = pou.var_lists[0].variables[0].type
    assert ptr == iec.Pointer(iec.Derived("SILO_WITH_MIXER_AND_HEATER"))
    body = pou.body
    assert isinstance(body, iec.SfcBody)
    assert body.steps[0].name == "IDLE" and body.steps[0].initial
    # the selection divergence of IDLE: INIT left of HEAT
    assert [(t.target, t.condition) for t in body.transitions if t.source == "IDLE"] == \
        [("INIT_OFF", "INIT"), ("HEAT_ON", "REQ_HEAT")]
    # suspension is tried before the algorithm's own transition
    assert [t.target for t in body.transitions if t.source == "HEAT_ON"] == ["HEAT_SUSPENDED", "HEAT_OFF"]
    assert {a.name for a in pou.actions} == {f"A_{s.name}" for s in body.steps}


@pytest.mark.parametrize("form", ["sfc", "st"])
def test_emitted_xml_validates(form):
    data = emit_files(library_project(form), "sfc")["bench.xml"]
    assert check_file(data) == []
    bad = [(label, p) for label, text in xml_st_units(data) for p in problems(text)]
    assert bad == []


def test_emitted_st_files_load():
    from pn2plc.st import load_project_text

    files = emit_files(library_project("st"), "st")
    assert sorted(files) == sorted(f"{n}.st" for n in ALL)
    for name, data in files.items():
        load_project_text(data.decode("utf-8"), name)


def test_emitted_st_files_parse_with_tree_sitter():
    files = emit_files(library_project("st"), "st")
    bad = {name: problems(data.decode("utf-8")) for name, data in files.items()}
    assert {name: p for name, p in bad.items() if p} == {}


@pytest.mark.parametrize("form", ["sfc", "st"])
def test_emission_is_deterministic(form):
    fresh = Library()  # specs read again from disk
    again = iec.Project("silo_library", (), fresh.units(ALL, form=form)[1], fresh.units(ALL, form=form)[0])
    files = library_files(form)
    assert files == emit_files(again, form)
    assert in_another_process(library_files, form) == files  # another process, another hash seed


def library_files(form):
    return emit_files(library_project(form), form)
