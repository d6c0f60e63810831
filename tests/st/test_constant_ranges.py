"""An integer constant that is not a value of its type is refused where it is written, by
``pn2plc st check`` and by the runtime (which never gets to wrap it): a typed literal (``INT#70000``,
``BYTE#16#100``) anywhere, and an untyped one stored as a whole into an integer or bit-string
variable (initial value, struct member, FB input or array initialiser, right-hand side of ``:=``).
A literal inside arithmetic takes the operation's type and is not refused. The ranges here come
from the widths, not from pn2plc's type table, and matiec's iec2c (the IEC compiler the native
tests use) is the oracle for which constants a real compiler refuses."""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pn2plc.cli import main
from pn2plc.st import Runtime, StError, load_project_text
from pn2plc.st.check import check_files
from support.tools import matiec_folder
from tests.st.st_util import run

WIDTHS = {"SINT": (8, True), "INT": (16, True), "DINT": (32, True), "LINT": (64, True),
          "USINT": (8, False), "UINT": (16, False), "UDINT": (32, False), "ULINT": (64, False),
          "BYTE": (8, False), "WORD": (16, False), "DWORD": (32, False), "LWORD": (64, False)}


def bounds(type_name):
    bits, signed = WIDTHS[type_name]
    return (-(1 << bits - 1), (1 << bits - 1) - 1) if signed else (0, (1 << bits) - 1)


def source(decl, body="", extra=""):
    """A PROGRAM MAIN: ``decl`` on line 3 from column 5, ``body`` from line 6."""
    return f"PROGRAM MAIN\nVAR\n    {decl}\n    y : INT;\nEND_VAR\n{body}\ny := y + 1;\nEND_PROGRAM\n{extra}"


CONFIGURATION = """CONFIGURATION CONF
RESOURCE RES ON PLC
TASK TSK(INTERVAL := T#10ms, PRIORITY := 0);
PROGRAM INST WITH TSK : MAIN;
END_RESOURCE
END_CONFIGURATION
"""


def refusal(src, literal, type_name, value, line):
    """The runtime refuses ``src`` at ``literal`` (its first occurrence on ``line``) naming the value
    and the type with its range; nothing runs."""
    with pytest.raises(StError) as caught:
        run(src)
    lo, hi = bounds(type_name)
    err = caught.value
    assert err.message == f"{value} is out of range for {type_name} ({lo}..{hi})"
    assert (err.line, err.column) == (line, src.splitlines()[line - 1].index(literal) + 1)


# (declaration, body, the refused literal or None, its type, the refused value or the one x holds)
MATIEC_CASES = [
    ("x : SINT := 300;", "", "300", "SINT", 300),
    ("x : INT := 40000;", "", "40000", "INT", 40000),
    ("x : INT := INT#70000;", "", "INT#70000", "INT", 70000),
    ("x : USINT := -1;", "", "-1", "USINT", -1),
    ("x : USINT := 255;", "", None, "USINT", 255),
    ("x : INT;", "x := 40000;", "40000", "INT", 40000),
    ("x : INT;", "x := INT#70000;", "INT#70000", "INT", 70000),
    ("x : INT;", "x := -1;", None, "INT", -1),
]


@pytest.mark.parametrize("decl, body, literal, type_name, value", MATIEC_CASES)
def test_st_check_refuses_what_matiec_refuses_at_the_literal(tmp_path, capsys, decl, body, literal, type_name,
                                                             value):
    path = tmp_path / "ranges.st"
    src = source(decl, body)
    path.write_text(src)
    rc = main(["st", "check", str(path)])
    out = capsys.readouterr()
    if literal is None:
        assert rc == 0, out.out + out.err
        assert run(src).read("x") == value
        return
    lo, hi = bounds(type_name)
    line = 3 if literal in decl else 6
    col = src.splitlines()[line - 1].index(literal) + 1
    assert rc == 2
    assert f"error: {path.name}: POU MAIN, line {line}, col {col}: {value} is out of range for {type_name} ({lo}..{hi})" \
        in out.out + out.err
    refusal(src, literal, type_name, value, line)


@pytest.mark.parametrize("type_name", sorted(WIDTHS))
@pytest.mark.parametrize("form", ["initial value", "assignment", "typed literal"])
def test_every_integer_type_keeps_its_bounds_and_refuses_one_past_them(type_name, form):
    lo, hi = bounds(type_name)

    def program(value):
        if form == "initial value":
            return source(f"x : {type_name} := {value};"), str(value), 3
        if form == "assignment":
            return source(f"x : {type_name};", f"x := {value};"), str(value), 6
        return source(f"x : {type_name} := {type_name}#{value};"), f"{type_name}#{value}", 3

    for value in (lo, hi):
        assert run(program(value)[0]).read("x") == value
    for value in (lo - 1, hi + 1):
        src, literal, line = program(value)
        refusal(src, literal, type_name, value, line)


@pytest.mark.parametrize("decl, literal, type_name, value", [
    ("x : INT := INT#16#7FFF;", None, "INT", 32767),
    ("x : INT := INT#16#8000;", "INT#16#8000", "INT", 32768),
    ("x : WORD := WORD#16#FFFF;", None, "WORD", 65535),
    ("x : WORD := WORD#16#1_0000;", "WORD#16#1_0000", "WORD", 65536),
    ("x : BYTE := BYTE#2#1111_1111;", None, "BYTE", 255),
    ("x : BYTE := BYTE#2#1_0000_0000;", "BYTE#2#1_0000_0000", "BYTE", 256),
    ("x : SINT := SINT#8#177;", None, "SINT", 127),
    ("x : SINT := SINT#8#200;", "SINT#8#200", "SINT", 128),
    ("x : BYTE := BYTE#-1;", "BYTE#-1", "BYTE", -1),
    ("x : INT := 16#8000;", "16#8000", "INT", 32768),
    ("x : DWORD := 16#FFFF_FFFF;", None, "DWORD", 0xFFFF_FFFF),
    ("x : UDINT := 8#40000000000;", "8#40000000000", "UDINT", 1 << 32),
    ("x : LINT := LINT#-9223372036854775808;", None, "LINT", -(1 << 63)),
    # the minus negates the typed literal, which is already out of range (matiec refuses it too)
    ("x : LINT := -LINT#9223372036854775808;", "LINT#9223372036854775808", "LINT", 1 << 63),
    ("x : INT := -32768;", None, "INT", -32768),
])
def test_based_and_signed_literals(decl, literal, type_name, value):
    src = source(decl)
    if literal is None:
        assert run(src).read("x") == value
    else:
        refusal(src, literal, type_name, value, 3)


def test_a_typed_literal_is_refused_inside_an_expression_too():
    src = source("x : DINT;", "x := y + INT#40000;")
    refusal(src, "INT#40000", "INT", 40000, 6)


@pytest.mark.parametrize("decl, body, read, value", [
    ("x : INT;", "x := y + 1;", "x", 1),
    # the literal takes SINT from the product, which wraps like every SINT operation
    ("x : SINT := 100;", "x := x * 300;", "x", (100 * 300 + 128) % 256 - 128),
    ("x : DINT;", "x := 40000 + 40000;", "x", 80000),
    ("r : REAL := 100000;", "", "r", 100000.0),
    ("b : BOOL := 1;", "", "b", True),
    ("x : ARRAY[0..3] OF SINT := [-128, 127, 2(0)];", "", "x", [-128, 127, 0, 0]),
])
def test_literals_that_are_not_stored_whole_or_fit_are_accepted(decl, body, read, value):
    assert run(source(decl, body)).read(read) == value


def test_struct_members_fb_inputs_array_items_and_globals_are_checked():
    cases = [
        (source("s : S;", extra="TYPE S : STRUCT\n    a : SINT := 300;\nEND_STRUCT\nEND_TYPE\n"),
         "300", "SINT", 300, 10),
        (source("fb : F := (a := 256);",
                extra="FUNCTION_BLOCK F\nVAR_INPUT\n    a : USINT;\nEND_VAR\nEND_FUNCTION_BLOCK\n"),
         "256", "USINT", 256, 3),
        (source("x : ARRAY[0..1] OF SINT := [1, 128];"), "128", "SINT", 128, 3),
        (source("x : ARRAY[0..3] OF BYTE := [4(-1)];"), "-1", "BYTE", -1, 3),
        (source("s : ARRAY[0..1] OF S := [(a := -129)];",
                extra="TYPE S : STRUCT\n    a : SINT;\nEND_STRUCT\nEND_TYPE\n"), "-129", "SINT", -129, 3),
        ("VAR_GLOBAL CONSTANT\n    LIMIT : UINT := 65536;\nEND_VAR\n" + source("x : UINT;", "x := LIMIT;"),
         "65536", "UINT", 65536, 2),
    ]
    for src, literal, type_name, value, line in cases:
        refusal(src, literal, type_name, value, line)


def test_st_check_reports_every_pou_with_an_out_of_range_constant(tmp_path):
    path = tmp_path / "two.st"
    path.write_text(source("x : SINT := 300;") + source("x : WORD;", "x := -1;").replace("MAIN", "OTHER"))
    report = check_files([str(path)])
    assert sorted((e.pou, e.line, e.message) for e in report.errors) == [
        ("MAIN", 3, "300 is out of range for SINT (-128..127)"),
        ("OTHER", 14, "-1 is out of range for WORD (0..65535)")]


PLCOPEN = """<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0200">
  <fileHeader companyName="" productName="CODESYS" productVersion="CODESYS V3.5 SP18" creationDateTime="2024-01-01T00:00:00"/>
  <contentHeader name="ranges.project"><coordinateInfo><fbd><scaling x="1" y="1"/></fbd><ld><scaling x="1" y="1"/></ld>
  <sfc><scaling x="1" y="1"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes/><pous>
  <pou name="MAIN" pouType="program">
    <interface><localVars>
      <variable name="x"><type><TYPE/></type><initialValue><simpleValue value="VALUE"/></initialValue></variable>
    </localVars></interface>
    <body><ST><xhtml xmlns="http://www.w3.org/1999/xhtml">x := x;</xhtml></ST></body>
  </pou>
  </pous></types>
  <instances><configurations/></instances>
</project>
"""


@pytest.mark.parametrize("type_name, value, refused", [
    ("SINT", "-128", None), ("SINT", "128", 128), ("WORD", "-1", -1), ("WORD", "16#FFFF", None)])
def test_a_plcopen_initial_value_is_checked_like_st_text(type_name, value, refused):
    text = PLCOPEN.replace("TYPE", type_name).replace("VALUE", value)
    if refused is None:
        assert Runtime(load_project_text(text, "ranges.xml")).read("x") == int(value.replace("16#", "0x"), 0)
        return
    lo, hi = bounds(type_name)
    with pytest.raises(StError, match=rf"^ranges\.xml: POU MAIN, line 1, col 1: {refused} is out of range for "
                                      rf"{type_name} \({lo}\.\.{hi}\)$"):
        Runtime(load_project_text(text, "ranges.xml"))


# ---------------------------------------------------------------------------- against matiec
def _iec2c_accepts(iec2c: Path, text: str) -> bool:
    with tempfile.TemporaryDirectory() as scratch:
        st_file = Path(scratch) / "ranges.st"
        st_file.write_text(text)
        done = subprocess.run([str(iec2c), "-I", str(iec2c.parent / "lib"), "-T", scratch, str(st_file)],
                              capture_output=True, text=True, timeout=60)
        return done.returncode == 0


def _pn2plc_accepts(text: str) -> bool:
    with tempfile.TemporaryDirectory() as scratch:
        st_file = Path(scratch) / "ranges.st"
        st_file.write_text(text)
        return check_files([str(st_file)]).ok


@pytest.fixture(scope="module")
def iec2c():
    return matiec_folder() / "iec2c"


@pytest.mark.parametrize("decl, body, literal, type_name, value", MATIEC_CASES)
def test_the_cases_above_are_matiecs(iec2c, decl, body, literal, type_name, value):
    text = source(decl, body) + CONFIGURATION
    assert _iec2c_accepts(iec2c, text) is (literal is None)
    assert _pn2plc_accepts(text) is (literal is None)


@st.composite
def initial_values(draw):
    type_name = draw(st.sampled_from(sorted(WIDTHS)))
    lo, hi = bounds(type_name)
    value = draw(st.sampled_from((lo, hi))) + draw(st.integers(-2, 2))
    typed = draw(st.booleans())
    # a based literal has no sign in IEC 61131-3
    digits = f"16#{value:X}" if value >= 0 and draw(st.booleans()) else str(value)
    return type_name, value, f"{type_name}#{digits}" if typed else digits


BIT_STRINGS = ("BYTE", "WORD", "DWORD", "LWORD")


@settings(max_examples=25)
@given(case=initial_values())
def test_st_check_agrees_with_matiec_on_initial_values_near_the_bounds(iec2c, case):
    type_name, value, literal = case
    text = source(f"x : {type_name} := {literal};") + CONFIGURATION
    if literal.startswith(BIT_STRINGS) and value > bounds(type_name)[1]:
        # matiec 6bb2c33 does not range-check typed bit-string literals (it takes BYTE#256, not
        # BYTE := 256); IEC 61131-3 has no such BYTE value, and pn2plc refuses both
        assert not _pn2plc_accepts(text) and _iec2c_accepts(iec2c, text), text
        return
    assert _pn2plc_accepts(text) == _iec2c_accepts(iec2c, text), text
