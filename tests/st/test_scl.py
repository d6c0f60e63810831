"""The SCL front end of the runtime: TIA Portal's external sources (.scl, .db, .udt)."""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from pn2plc.st import Runtime, StError, load_project, load_project_text
from pn2plc.st.check import check_files
from pn2plc.st.scl import mask

DATA = Path(__file__).resolve().parents[1] / "data" / "scl"

# What each real export declares, and what the checker says of it (its POUs' status, and the
# findings that name what the runtime does not execute: library instructions, PLC tags).
FIXTURES = {
    "tia-portal-mcp/AnalogInput.scl": ({"ANALOGINPUT": "ok"}, {"ANALOGINPUTSETTINGS"}, set(),
                                       ["unknown function 'SCALE_X_REAL'", "unknown function 'NORM_X'"]),
    "tia-portal-mcp/AnalogInputSettings.udt": ({}, {"ANALOGINPUTSETTINGS"}, set(), []),
    "tia-portal-mcp/DamperDigital.scl": ({"DAMPERDIGITAL": "ok"}, set(), set(), []),
    "tia-portal-mcp/Simulation_DB.db": ({}, set(), {"SIMULATION_DB"}, []),
    "tia-portal-mcp/nStageHeater.scl": ({"NSTAGEHEATER": "error"}, set(), set(),
                                        ["array bound 'HEATERSTAGES'", "unknown variable 'FIRSTSCAN'"]),
    "SCL-UnitTesting/Main.scl": ({"MAIN": "ok"}, set(), set(), ["unknown function 'IDB_UNITTEST'"]),
    "SCL-UnitTesting/FC_Add.scl": ({"FC_ADD": "ok"}, set(), set(), []),
    "SCL-UnitTesting/UnitTest.scl": ({"UNITTEST": "ok"}, set(), set(), ["type 'UNIT_FC_SUB' is not in the project"]),
    "SCL-UnitTesting/STR_UnitTest.udt": ({}, {"STR_UNITTEST"}, set(), []),
    "SCL-UnitTesting/IDB_UnitTest.db": ({}, set(), {None}, ["type 'UNITTEST' is not in the project"]),
    "SCL-UnitTesting/DB_UnitTest.db": ({}, set(), {None}, ["type 'STR_UNITTEST' is not in the project"]),
    "SCL-UnitTesting/addMessageFail.scl": ({"ADDMESSAGEFAIL": "ok"}, set(), set(),
                                           ["unknown function 'UINT_TO_WSTRING_ABS'"]),
    "SCL-UnitTesting/BeforeAll.scl": ({"BEFOREALL": "ok"}, set(), set(),
                                      ["'DB_UNITTESTCONTROL.START' is from a library"]),
    "plc-seven-segment-display/Main.scl": ({"MAIN": "error"}, set(), set(), ["unknown variable 'P1'"]),
    "plc-seven-segment-display/BCDToChar.scl": ({"BCDTOCHAR": "ok"}, set(), set(),
                                                ["unknown function 'BYTE_TO_CHAR'"]),
    "plc-seven-segment-display/printChar.scl": ({"PRINTCHAR": "error"}, set(), set(), ["unknown variable 'O1'"]),
    # #len is a local and LEN( the function: with the # gone the runtime resolves LEN to the local
    "plc-seven-segment-display/printString.scl": ({"PRINTSTRING": "error"}, set(), set(),
                                                  ["a INT cannot be called"]),
}


def test_every_fixture_is_listed():
    on_disk = {p.relative_to(DATA).as_posix() for p in DATA.rglob("*") if p.suffix in (".scl", ".db", ".udt")}
    assert on_disk == set(FIXTURES)
    sources = (DATA / "SOURCES.md").read_text(encoding="utf-8")
    for name in on_disk:
        assert f"`{name}`" in sources, name
    projects = {name.split("/")[0] for name in on_disk}
    assert len(on_disk) >= 5 and len(projects) >= 3


@pytest.mark.parametrize("name", sorted(FIXTURES))
def test_real_export_parses_and_checks(name):
    pous, types, globals_, findings = FIXTURES[name]
    project = load_project(DATA / name)
    assert set(project.pous) == set(pous)
    assert set(project.types) == types
    assert {g.name for g in project.globals} == globals_
    report = check_files([DATA / name])
    assert {p.name: p.status for p in report.pous} == pous
    said = "\n".join(str(x) for x in report.warnings + report.errors)
    for finding in findings:
        assert finding in said, (finding, said)


def test_the_unit_test_project_loads_as_a_whole():
    """The SCL-UnitTesting files together: the OB calls the FB through its instance DB, the DB of a
    UDT holds a TON_TIME, the functions read and write global DBs with "DB".member."""
    project = load_project(sorted((DATA / "SCL-UnitTesting").iterdir()))
    assert {"MAIN", "UNITTEST", "FC_ADD", "BEFOREALL", "ADDMESSAGEFAIL"} <= set(project.pous)
    instances = {v.name: v.type.name for g in project.globals for v in g.vars}
    assert instances == {"IDB_UNITTEST": "UNITTEST", "DB_UNITTEST": "STR_UNITTEST"}
    udt = {f.name: f.type.name for f in project.types["STR_UNITTEST"].spec.fields}
    assert udt["DELAYBEFOREALL"] == "TON"


def test_real_export_declarations():
    """Spot checks against the text of the exports: quoted names, inline structs, attributes."""
    damper = load_project(DATA / "tia-portal-mcp/DamperDigital.scl").pous["DAMPERDIGITAL"]
    sections = {v.name: v.section for v in damper.vars}
    assert sections["TYPE"] == "VAR_INPUT"  # "Type", a quoted name that is a keyword elsewhere
    assert sections["MANUALOPEN"] == "VAR_IN_OUT"
    # IEC_TIMER instances called as #t.TON(...) are read as TON instances called as #t(...)
    assert [v.name for v in damper.vars if v.type.name == "TON"] == [
        "NOTOPENEDTON", "NOTCLOSEDTON", "DOUBLESIGNALTON"]
    analog = load_project(DATA / "tia-portal-mcp/AnalogInput.scl")
    timers = [v for v in analog.pous["ANALOGINPUT"].vars if v.name.startswith("TON_")]
    assert {v.type.name for v in timers} == {"TON"}  # TON_TIME is the IEC TON
    limits = {f.name: f for f in analog.types["ANALOGINPUTSETTINGS"].spec.fields}["LIMITS"]
    assert [f.name for f in limits.type.fields] == ["REGMIN", "REGMAX", "REGALARMDELAY"]
    db = load_project(DATA / "tia-portal-mcp/Simulation_DB.db").globals[0]
    assert [v.name for v in db.vars] == ["SIMULATION", "DIGITALINPUTS", "TANKLEVEL"]


SCL = """// a project in SCL
TYPE "udt_Pair"
VERSION : 0.1
   STRUCT
      a : Int;
      b : Int := INT#7;
   END_STRUCT;
END_TYPE

DATA_BLOCK "Settings"
{ S7_Optimized_Access := 'TRUE' }
VERSION : 0.1
NON_RETAIN
   VAR
      Limit : Int;
      Delay : Time := T#30ms;
      Note : String := 'REGION "x" // not a comment';
   END_VAR
BEGIN
   Limit := 3;
END_DATA_BLOCK

FUNCTION "Twice" : Int
{ S7_Optimized_Access := 'TRUE' }
VERSION : 0.1
   VAR_INPUT
      x : Int;
   END_VAR
BEGIN
   #Twice := 2 * #x;
END_FUNCTION

FUNCTION_BLOCK "Counter"
TITLE = A block's title: free text (with a quote ' and a paren
{ S7_Optimized_Access := 'TRUE' }
AUTHOR : me
FAMILY : demo
VERSION : 0.1
   VAR_INPUT
      Pulse { ExternalAccessible := 'False'} : Bool;   // counted on its rising edge
   END_VAR
   VAR_OUTPUT
      Count : Int;
      Late : Bool;
      Mask : Word;
   END_VAR
   VAR
      edge : R_TRIG;
      "hold" : TON_TIME;
      pair : "udt_Pair";
   END_VAR
   VAR_TEMP
      t : Int;
   END_VAR
BEGIN
   REGION counting (the "edge" part)
      #edge(CLK := #Pulse);
      IF #edge.Q AND #Count < "Settings".Limit THEN
         #Count += INT#1;   (* += is SCL's *)
      END_IF;
      REGION nested
         #t := "Twice"(x := #Count);
         #pair.a := #t;
      END_REGION
   END_REGION ;
   #"hold"(IN := #Pulse, PT := "Settings".Delay);
   #Late := #hold.Q;
   #Mask := W#16#00F0 OR WORD#16#000F;
END_FUNCTION_BLOCK

DATA_BLOCK "Counter_DB"
{ S7_Optimized_Access := 'TRUE' }
VERSION : 0.1
NON_RETAIN
"Counter"
BEGIN
END_DATA_BLOCK

ORGANIZATION_BLOCK "Main"
TITLE = "Main Program Sweep (Cycle)"
{ S7_Optimized_Access := 'TRUE' }
VERSION : 0.1
   VAR_INPUT
      Pulse : Bool;
   END_VAR
BEGIN
   "Counter_DB"(Pulse := #Pulse);
END_ORGANIZATION_BLOCK
"""


def test_dialect_executes():
    rt = Runtime(load_project_text(SCL, "project.scl"), program="MAIN", dt_ms=10)
    counts = []
    for pulse in [True, False, True, True, False, True, False, True, False]:
        rt.scan({"PULSE": pulse})
        counts.append(rt.read("COUNTER_DB.COUNT"))
    assert counts == [1, 1, 2, 2, 2, 3, 3, 3, 3]  # three rising edges up to "Settings".Limit
    assert rt.read("COUNTER_DB.PAIR.A") == 6 and rt.read("COUNTER_DB.PAIR.B") == 7
    assert rt.read("COUNTER_DB.MASK") == 0xFF
    assert rt.read("SETTINGS.NOTE") == 'REGION "x" // not a comment'


def test_ton_time_is_the_iec_on_delay():
    rt = Runtime(load_project_text(SCL, "project.scl"), program="MAIN", dt_ms=10)
    late = []
    for _ in range(6):
        rt.scan({"PULSE": True})
        late.append(rt.read("COUNTER_DB.LATE"))
    assert late == [False, False, False, True, True, True]  # T#30ms at 10 ms a scan


# The same logic in the ST dialect: an independent reading of what the SCL text means.
ST_TWIN = """
FUNCTION_BLOCK Mix
VAR_INPUT a : Int; b : Bool; END_VAR
VAR_OUTPUT y : Int; z : Bool; END_VAR
VAR n : Int; END_VAR
IF b THEN n := n + a; ELSE n := n - 1; END_IF;
CASE n MOD 3 OF 0: y := n * 2; 1: y := -n; ELSE y := 16#7 AND n; END_CASE;
z := b XOR (n > 5);
END_FUNCTION_BLOCK
PROGRAM Main
VAR_INPUT a : Int; b : Bool; END_VAR
VAR m : Mix; END_VAR
m(a := a, b := b);
END_PROGRAM
"""

SCL_TWIN = """FUNCTION_BLOCK "Mix"
{ S7_Optimized_Access := 'TRUE' }
VERSION : 0.1
   VAR_INPUT
      a : Int;
      b : Bool;
   END_VAR
   VAR_OUTPUT
      y : Int;
      z : Bool;
   END_VAR
   VAR
      n : Int;
   END_VAR
BEGIN
   REGION update
      IF #b THEN
         #n += #a;
      ELSE
         #n -= 1;
      END_IF;
   END_REGION
   CASE #n MOD 3 OF
      0:
         #y := #n * 2;
      1:
         #y := -#n;
      ELSE
         #y := 16#7 AND #n;
   END_CASE;
   #z := #b XOR (#n > 5);
END_FUNCTION_BLOCK

DATA_BLOCK "Mix_DB" "Mix"
BEGIN
END_DATA_BLOCK

ORGANIZATION_BLOCK "Main"
   VAR_INPUT
      a : Int;
      b : Bool;
   END_VAR
BEGIN
   "Mix_DB"(a := #a, b := #b);
END_ORGANIZATION_BLOCK
"""


def test_scl_runs_like_its_st_twin():
    st = Runtime(load_project_text(ST_TWIN, "twin.st"), program="MAIN", dt_ms=10)
    scl = Runtime(load_project_text(SCL_TWIN, "twin.scl"), program="MAIN", dt_ms=10)
    rng = random.Random(5)
    for _ in range(300):
        inputs = {"A": rng.randint(-20, 20), "B": rng.random() < 0.5}
        st.scan(inputs)
        scl.scan(inputs)
        assert (st.read("M.Y"), st.read("M.Z")) == (scl.read("MIX_DB.Y"), scl.read("MIX_DB.Z"))


def test_mask_keeps_positions():
    text = SCL
    masked = mask(text, "project.scl")
    assert len(masked) == len(text) and masked.count("\n") == text.count("\n")
    assert "VERSION" not in masked and "REGION counting" not in masked and "TITLE" not in masked
    assert "'REGION \"x\" // not a comment'" in masked  # strings are left alone


@pytest.mark.parametrize("text, message, line, column", [
    ("FUNCTION_BLOCK \"F\"\nVERSION : 0.1\n   VAR\n      x : Int;\n   END_VAR\n   #x := 1;\nEND_FUNCTION_BLOCK\n",
     "expected BEGIN", 6, 4),
    ("FUNCTION_BLOCK \"F\"\nBEGIN\n   END_REGION\nEND_FUNCTION_BLOCK\n", "END_REGION without its REGION", 3, 4),
    ("FUNCTION_BLOCK \"F\"\nBEGIN\n   REGION a\n   ;\nEND_FUNCTION_BLOCK\n", "REGION without its END_REGION", 3, 4),
    ("FUNCTION_BLOCK \"F\"\nBEGIN\n   # x := 1;\nEND_FUNCTION_BLOCK\n", "'#' must be followed", 3, 4),
    ("DATA_BLOCK \"D\"\n   VAR\n      x : Int;\n   END_VAR\nBEGIN\n   y := 1;\nEND_DATA_BLOCK\n",
     "start value of 'Y'", 6, 4),
    ("FUNCTION_BLOCK \"F\"\nBEGIN\n   #x := 'open;\nEND_FUNCTION_BLOCK\n", "unterminated string", 3, 10),
    ("PROGRAM P\nEND_PROGRAM\n", "expected FUNCTION_BLOCK, FUNCTION, ORGANIZATION_BLOCK", 1, 1),
])
def test_errors_are_located(text, message, line, column):
    with pytest.raises(StError) as caught:
        load_project_text(text, "bad.scl")
    e = caught.value
    assert message in e.message, e.message
    assert (e.file, e.line, e.column) == ("bad.scl", line, column)


def test_command_line_check_names_the_file(tmp_path, capsys):
    from pn2plc.cli import main

    bad = tmp_path / "bad.scl"
    bad.write_text("FUNCTION_BLOCK \"F\"\nBEGIN\n   END_REGION\nEND_FUNCTION_BLOCK\n", encoding="utf-8")
    assert main(["st", "check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.scl" in err and "line 3" in err and "Traceback" not in err


def test_slices_typed_strings_and_quoted_names_that_are_no_identifiers():
    text = """FUNCTION_BLOCK "Bits and text"
   VAR_OUTPUT
      b : Byte;
      x : Bool;
      s : WString;
      c : String;
   END_VAR
BEGIN
   #b.%X0 := TRUE;
   #b.%X3 := TRUE;
   #x := #b.%X3 AND NOT #b.%X1;
   #s := WSTRING#'it$'s ok';
   #c := STRING#'#b.%X0 // (* not code *)';
END_FUNCTION_BLOCK

DATA_BLOCK "Bits and text DB" "Bits and text"
BEGIN
END_DATA_BLOCK

ORGANIZATION_BLOCK "Cyclic interrupt"
BEGIN
   "Bits and text DB"();
END_ORGANIZATION_BLOCK
"""
    project = load_project_text(text, "bits.scl")
    assert set(project.pous) == {"BITS__20AND__20TEXT", "CYCLIC__20INTERRUPT"}
    rt = Runtime(project, program="CYCLIC__20INTERRUPT", dt_ms=10)
    rt.scan()
    assert rt.read("BITS__20AND__20TEXT__20DB.B") == 0b1001
    assert rt.read("BITS__20AND__20TEXT__20DB.X") is True
    assert rt.read("BITS__20AND__20TEXT__20DB.C") == "#b.%X0 // (* not code *)"
    assert rt.read("BITS__20AND__20TEXT__20DB.S") == "it's ok"
    with pytest.raises(StError, match="unterminated string"):
        load_project_text('FUNCTION "F" : Void\nBEGIN\n   #s := WSTRING#\'open;\nEND_FUNCTION\n', "bad.scl")


def test_start_values_of_data_blocks():
    text = """TYPE "udt_Limits"
   STRUCT
      lo : Int;
      hi : Int := 9;
   END_STRUCT;
END_TYPE

FUNCTION_BLOCK "Inner"
   VAR_INPUT
      gain : Int := 1;
   END_VAR
   VAR_OUTPUT
      y : Int;
   END_VAR
BEGIN
   #y := 10 * #gain;
END_FUNCTION_BLOCK

FUNCTION_BLOCK "Outer"
   VAR_OUTPUT
      y : Int;
   END_VAR
   VAR
      inner : "Inner";
      limits : "udt_Limits";
   END_VAR
BEGIN
   #inner();
   #y := #inner.y + #limits.lo + #limits.hi;
END_FUNCTION_BLOCK

DATA_BLOCK "Outer_DB"
NON_RETAIN
"Outer"
BEGIN
   inner.gain := 4;
   limits.lo := 200;
END_DATA_BLOCK

DATA_BLOCK "Globals"
   VAR
      limits : "udt_Limits";
      count : Int;
   END_VAR
BEGIN
   limits.hi := 70;
   count := 3;
END_DATA_BLOCK

ORGANIZATION_BLOCK "Main"
BEGIN
   "Outer_DB"();
END_ORGANIZATION_BLOCK
"""
    rt = Runtime(load_project_text(text, "db.scl"), program="MAIN", dt_ms=10)
    rt.scan()
    assert rt.read("OUTER_DB.Y") == 40 + 200 + 9
    assert (rt.read("GLOBALS.LIMITS.LO"), rt.read("GLOBALS.LIMITS.HI"), rt.read("GLOBALS.COUNT")) == (0, 70, 3)
    with pytest.raises(StError, match="array elements' start values") as caught:
        load_project_text('DATA_BLOCK "D"\n   VAR\n      a : Array[1..2] of Int;\n   END_VAR\nBEGIN\n'
                          '   a[1] := 5;\nEND_DATA_BLOCK\n', "bad.db")
    assert (caught.value.line, caught.value.column) == (6, 4)


def test_mask_reads_escapes_and_nested_comments_as_the_lexer_does():
    text = ("FUNCTION_BLOCK \"F\"\nVERSION : 0.1\n   VAR\n      s : String;\n   END_VAR\nBEGIN\n"
            "   #s := 'it$'s';\n   (* (* nested *) REGION not one *)\n   REGION real\n   #s := 'a';\n"
            "   END_REGION\nEND_FUNCTION_BLOCK\n")
    masked = mask(text, "m.scl")
    assert "REGION not one" in masked and "REGION real" not in masked and "'it$'s'" in masked
    pou = load_project_text(text, "m.scl").pous["F"]
    assert len(pou.body.stmts) == 2


def test_st_check_reads_a_folder_of_scl_sources(capsys):
    from pn2plc.cli import main

    assert main(["st", "check", str(DATA / "SCL-UnitTesting")]) == 0
    out = capsys.readouterr().out
    assert "FUNCTION_BLOCK  UNITTEST" in out and "PROGRAM         MAIN" in out


def test_a_real_export_with_iec_timers_runs():
    """DamperDigital as TIA Portal exported it, called from an OB written here: its alarm for a
    damper that does not open rises when the open command has lasted MovementTime, as a TON
    (modelled here in Python) says."""
    caller = """DATA_BLOCK "Damper_DB" "DamperDigital"
BEGIN
   MovementTime := T#50ms;
   Info := TRUE;
END_DATA_BLOCK

ORGANIZATION_BLOCK "Main"
   VAR_INPUT
      open : Bool;
      opened : Bool;
   END_VAR
   VAR_TEMP
      manualOpen : Bool;
      manualClose : Bool;
   END_VAR
BEGIN
   "Damper_DB"(AutoOpen := #open, Opened := #opened, ManualOpen := #manualOpen, ManualClose := #manualClose);
END_ORGANIZATION_BLOCK
"""
    project = load_project(DATA / "tia-portal-mcp/DamperDigital.scl")
    project.merge(load_project_text(caller, "main.scl"))
    rt = Runtime(project, program="MAIN", dt_ms=10)
    rng = random.Random(11)
    held_since = None   # the model: NotOpened (Open AND NOT Opened) of the previous scan feeds the TON
    not_opened = False
    for scan in range(400):
        inputs = {"OPEN": rng.random() < 0.8, "OPENED": rng.random() < 0.15}
        if not_opened:
            held_since = scan if held_since is None else held_since
        else:
            held_since = None
        rt.scan(inputs)
        want = held_since is not None and (scan - held_since) * 10 >= 50
        assert rt.read("DAMPER_DB.ERRORNOTOPENED") == want, scan
        not_opened = rt.read("DAMPER_DB.OPEN") and not inputs["OPENED"]
        assert rt.read("DAMPER_DB.NOTOPENED") == not_opened


def test_an_iec_timer_called_as_two_instructions_is_refused():
    text = ("FUNCTION_BLOCK \"F\"\n   VAR\n      t : IEC_TIMER;\n   END_VAR\nBEGIN\n"
            "   #t.TON(IN := TRUE, PT := T#1s);\n   #t.TOF(IN := TRUE, PT := T#1s);\nEND_FUNCTION_BLOCK\n")
    with pytest.raises(StError, match="called as TON and as TOF") as caught:
        load_project_text(text, "t.scl")
    assert (caught.value.line, caught.value.column) == (7, 4)
