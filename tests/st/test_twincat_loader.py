"""TwinCAT 3 object files (.TcPOU, .TcDUT, .TcIO, .TcGVL) read by the runtime's front end.

Real files from a public TwinCAT project are in tests/data/twincat (SOURCES.md there). The
oracle for their structure is the XML itself, read here with lxml: every POU, method,
property and accessor TwinCAT wrote must be in the loaded project, and an error inside any
CDATA piece must point at its line and column of the .TcPOU file.
"""

from pathlib import Path

import pytest
from lxml import etree

from pn2plc.cli import main
from pn2plc.st import Runtime, StError, load_project, load_project_text
from pn2plc.st.check import check_files

FIXTURES = Path(__file__).resolve().parents[1] / "data" / "twincat"
OBJECTS = sorted(p.name for p in FIXTURES.iterdir() if p.suffix.lower().startswith(".tc"))
# file -> text its one error must contain (constructs the runtime does not read)
KNOWN_GAPS = {"tcunit_FB_TcUnitRunner.TcPOU": "line 16, col 49: FB_init arguments"}


def test_every_object_has_a_source_row():
    sources = (FIXTURES / "SOURCES.md").read_text()
    assert len(OBJECTS) >= 8
    for name in OBJECTS:
        assert f"| {name} |" in sources, name


@pytest.mark.parametrize("name", [n for n in OBJECTS if n not in KNOWN_GAPS])
def test_every_pou_method_and_property_of_the_xml_is_loaded(name):
    root = etree.parse(str(FIXTURES / name)).getroot()
    project = load_project(FIXTURES / name)
    for pou in root.iter("POU"):
        loaded = project.pous[pou.get("Name").upper()]
        assert {m.get("Name").upper() for m in pou.iter("Method")} == {m.name for m in loaded.methods}
        properties = {p.name: p for p in loaded.properties}
        assert {p.get("Name").upper() for p in pou.iter("Property")} == set(properties)
        for prop in pou.iter("Property"):
            got = properties[prop.get("Name").upper()]
            assert (got.getter is not None, got.setter is not None) == \
                (prop.find("Get") is not None, prop.find("Set") is not None)
    for itf in root.iter("Itf"):
        loaded = project.interfaces[itf.get("Name").upper()]
        assert {m.get("Name").upper() for m in itf.iter("Method")} == {m.name for m in loaded.methods}
    for dut in root.iter("DUT"):
        assert dut.get("Name").upper() in project.types
    for gvl in root.iter("GVL"):
        assert gvl.get("Name").upper() in {g.name for g in project.globals}


def test_the_folder_checks_as_one_project_and_names_the_known_gap(capsys):
    report = check_files([FIXTURES])
    assert sorted(report.files) == sorted(OBJECTS)
    statuses = {p.name: p.status for p in report.pous}
    assert statuses.pop("FB_TCUNITRUNNER") == "error"
    assert set(statuses.values()) == {"ok"} and len(statuses) == 5  # 4 POUs and the interface
    assert [str(e) for e in report.errors] == [
        "tcunit_FB_TcUnitRunner.TcPOU: POU FB_TCUNITRUNNER, line 16, col 49: FB_init arguments (an instance "
        "declared as fb : FB(value)) are not supported here: set the instance's inputs by name, fb : FB(a := value)"]
    # the enum of another file resolves: no "not in the project" warning about it
    assert not [w for w in report.warnings if "E_ASSERTIONTYPE" in str(w).upper()]
    assert main(["st", "check", str(FIXTURES)]) == 2
    assert "FB_TCUNITRUNNER" in capsys.readouterr().out


@pytest.mark.parametrize("needle", ["_Length := _Length + 1; // set new buffer length",
                                    "BufferSize := _BufferSize;", "Count : UDINT;"])
def test_an_error_in_any_piece_points_at_its_line_and_column_in_the_file(tmp_path, needle):
    source = (FIXTURES / "tcunit_FB_StreamBuffer.TcPOU").read_text(encoding="utf-8-sig")
    at = source.index(needle)
    broken = source[:at] + "#" + source[at + 1:]  # a character no IEC text may hold
    line = source.count("\n", 0, at) + 1
    column = at - source.rfind("\n", 0, at)
    target = tmp_path / "FB_StreamBuffer.TcPOU"
    target.write_text(broken, encoding="utf-8")
    with pytest.raises(StError) as caught:
        load_project(target)
    assert (caught.value.line, caught.value.column) == (line, column), str(caught.value)


TWINCAT_COUNTER = """<?xml version="1.0" encoding="utf-8"?>
<TcPlcObject Version="1.1.0.1">
  <POU Name="FB_Counter" Id="{00000000-0000-0000-0000-000000000001}" SpecialFunc="None">
    <Declaration><![CDATA[FUNCTION_BLOCK FB_Counter
VAR_INPUT
    step : INT := 1;
END_VAR
VAR
    _count : INT;
END_VAR]]></Declaration>
    <Implementation>
      <ST><![CDATA[_count := _count + step;]]></ST>
    </Implementation>
    <Method Name="Reset" Id="{00000000-0000-0000-0000-000000000002}">
      <Declaration><![CDATA[METHOD PUBLIC Reset : BOOL;
VAR_INPUT
    toValue : INT;
END_VAR]]></Declaration>
      <Implementation>
        <ST><![CDATA[_count := toValue;
Reset := TRUE;]]></ST>
      </Implementation>
    </Method>
    <Property Name="Count" Id="{00000000-0000-0000-0000-000000000003}">
      <Declaration><![CDATA[PROPERTY Count : INT]]></Declaration>
      <Get Name="Get" Id="{00000000-0000-0000-0000-000000000004}">
        <Declaration><![CDATA[]]></Declaration>
        <Implementation>
          <ST><![CDATA[Count := _count;]]></ST>
        </Implementation>
      </Get>
    </Property>
  </POU>
</TcPlcObject>
"""

TWINCAT_MAIN = """<?xml version="1.0" encoding="utf-8"?>
<TcPlcObject Version="1.1.0.1">
  <POU Name="MAIN" Id="{00000000-0000-0000-0000-000000000005}" SpecialFunc="None">
    <Declaration><![CDATA[PROGRAM MAIN
VAR
    counter : FB_Counter;
    seen : INT;
    button AT %IX0.0 : BOOL;
    lamp AT %Q* : BOOL;
END_VAR]]></Declaration>
    <Implementation>
      <ST><![CDATA[counter(step := 2);
IF counter.Count >= 6 THEN
    counter.Reset(toValue := 0);
END_IF
seen := counter.Count;
lamp := button;]]></ST>
    </Implementation>
  </POU>
</TcPlcObject>
"""

THE_SAME_AS_ST = """FUNCTION_BLOCK FB_Counter
VAR_INPUT step : INT := 1; END_VAR
VAR _count : INT; END_VAR
METHOD PUBLIC Reset : BOOL
VAR_INPUT toValue : INT; END_VAR
_count := toValue;
Reset := TRUE;
END_METHOD
PROPERTY Count : INT
GET
Count := _count;
END_GET
END_PROPERTY
_count := _count + step;
END_FUNCTION_BLOCK
PROGRAM MAIN
VAR counter : FB_Counter; seen : INT; button : BOOL; lamp : BOOL; END_VAR
counter(step := 2);
IF counter.Count >= 6 THEN
    counter.Reset(toValue := 0);
END_IF
seen := counter.Count;
lamp := button;
END_PROGRAM
"""


def test_a_twincat_folder_runs_as_the_same_code_written_as_st(tmp_path):
    (tmp_path / "POUs").mkdir()
    (tmp_path / "POUs" / "FB_Counter.TcPOU").write_text(TWINCAT_COUNTER, encoding="utf-8")
    (tmp_path / "MAIN.TcPOU").write_text(TWINCAT_MAIN, encoding="utf-8")
    twincat = Runtime(load_project(tmp_path), program="MAIN")
    text = Runtime(load_project_text(THE_SAME_AS_ST, "main.st"), program="MAIN")
    seen = []
    for scan in range(9):
        inputs = {"button": scan % 3 == 0}
        twincat.scan(inputs)
        text.scan(inputs)
        assert twincat.read("seen") == text.read("seen")
        assert twincat.read("lamp") == text.read("lamp") == inputs["button"]
        seen.append(twincat.read("seen"))
    assert seen == [2, 4, 0] * 3  # the body, the property and the method all ran


def test_a_twincat_object_held_in_a_string_is_read_by_its_name():
    """load_project_text (the closed loop's way of loading emitted files) tells a TwinCAT object
    from PLCopen XML by the suffix of its name."""
    counter = load_project_text(TWINCAT_COUNTER, "FB_Counter.TcPOU")
    main_pou = load_project_text(TWINCAT_MAIN, "MAIN.TcPOU")
    assert set(counter.pous) == {"FB_COUNTER"} and set(main_pou.pous) == {"MAIN"}
    assert {m.name for m in counter.pous["FB_COUNTER"].methods} == {"RESET"}
    with pytest.raises(StError, match="not a PLCopen project"):
        load_project_text(TWINCAT_MAIN, "MAIN.xml")


def test_a_graphical_body_is_not_executable_and_the_rest_of_the_folder_is_still_checked(tmp_path):
    ladder = TWINCAT_COUNTER.replace("<ST><![CDATA[_count := _count + step;]]></ST>",
                                     "<LD><Network/></LD>")
    broken = TWINCAT_MAIN.replace("seen := counter.Count;", "seen := counter.Count +;")
    (tmp_path / "FB_Counter.TcPOU").write_text(ladder, encoding="utf-8")
    (tmp_path / "MAIN.TcPOU").write_text(broken, encoding="utf-8")
    report = check_files([tmp_path])
    assert {p.name: p.status for p in report.pous} == {"FB_COUNTER": "not executable", "MAIN": "error"}
    assert [(e.line, e.column) for e in report.errors] == [(16, 24)]  # the ';' after '+', in MAIN.TcPOU
    project = load_project(tmp_path / "FB_Counter.TcPOU")
    counter = project.pous["FB_COUNTER"]
    assert counter.body.language == "LD" and [m.body.language for m in counter.methods] == ["ST"]


def test_sfc_bodies_and_foreign_xml_are_refused_where_they_are(tmp_path):
    sfc = TWINCAT_MAIN.replace("<ST><![CDATA[counter(step := 2);", "<SFC><![CDATA[counter(step := 2);") \
        .replace("lamp := button;]]></ST>", "lamp := button;]]></SFC>")
    (tmp_path / "MAIN.TcPOU").write_text(sfc, encoding="utf-8")
    with pytest.raises(StError, match="MAIN: a SFC body; only ST is read here") as caught:
        load_project(tmp_path / "MAIN.TcPOU")
    assert caught.value.line == 12
    assert check_files([tmp_path / "MAIN.TcPOU"]).pous[0].status == "error"  # reported, not a crash
    (tmp_path / "x.TcPOU").write_text("<project/>", encoding="utf-8")
    with pytest.raises(StError, match="not a TwinCAT PLC object"):
        load_project(tmp_path / "x.TcPOU")
    (tmp_path / "y.TcPOU").write_text("<TcPlcObject><POU Name='A'>", encoding="utf-8")
    with pytest.raises(StError, match="not well-formed XML"):
        load_project(tmp_path / "y.TcPOU")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(StError, match="holds no TwinCAT object files"):
        load_project(empty)


@pytest.mark.parametrize("address", ["%IX0.1", "%QW4", "%MD10", "%I*", "%Q*", "%ix1.2.3"])
def test_direct_addresses_are_read_in_declarations(address):
    project = load_project_text(f"PROGRAM P\nVAR x AT {address} : BOOL; END_VAR\nx := NOT x;\nEND_PROGRAM\n")
    rt = Runtime(project, program="P")
    rt.scan()
    assert rt.read("x") is True


@pytest.mark.parametrize("bad", ["%Z0", "%I", "%IX"])
def test_a_malformed_direct_address_is_located(bad):
    with pytest.raises(StError, match="line 2, col 10: a direct address is"):
        load_project_text(f"PROGRAM P\nVAR x AT {bad} : BOOL; END_VAR\nEND_PROGRAM\n", "p.st")
