import pytest

from pn2plc.st import StError
from tests.st.st_util import run

SHAPES = """
INTERFACE I_SHAPE
  METHOD AREA : DINT END_METHOD
  PROPERTY NAME : STRING GET END_GET END_PROPERTY
END_INTERFACE
FUNCTION_BLOCK FB_RECT IMPLEMENTS I_SHAPE
VAR_INPUT w, h : DINT; END_VAR
VAR calls : INT; label : STRING := 'rect'; END_VAR
METHOD AREA : DINT
  calls := calls + 1;
  AREA := w * h;
END_METHOD
METHOD SCALE
  VAR_INPUT k : DINT; END_VAR
  w := w * k; h := THIS^.h * k;
END_METHOD
PROPERTY NAME : STRING
GET NAME := label; END_GET
SET label := NAME; END_SET
END_PROPERTY
END_FUNCTION_BLOCK
FUNCTION_BLOCK FB_SQUARE EXTENDS FB_RECT
METHOD AREA : DINT
  AREA := SUPER^.AREA() + 1000;
END_METHOD
END_FUNCTION_BLOCK
PROGRAM MAIN
VAR r : FB_RECT := (w := 2, h := 3); s : FB_SQUARE; shapes : ARRAY[0..1] OF I_SHAPE;
    a0, a1, direct : DINT; n0, n1 : STRING; i : INT; total : DINT; END_VAR
s.w := 4; s.h := 4;
shapes[0] := r; shapes[1] := s;
a0 := shapes[0].AREA(); a1 := shapes[1].AREA();
s.NAME := 'square';
n0 := shapes[0].NAME; n1 := shapes[1].NAME;
r.SCALE(k := 10);
direct := r.AREA();
FOR i := 0 TO 1 DO total := total + shapes[i].AREA(); END_FOR
END_PROGRAM
"""


def test_methods_interfaces_properties_super():
    rt = run(SHAPES)
    assert rt.read("a0") == 6 and rt.read("a1") == 1016     # override calls SUPER^.AREA()
    assert rt.read("n0") == "rect" and rt.read("n1") == "square"
    assert rt.read("direct") == 600 and rt.read("r.calls") == 3
    assert rt.read("total") == 600 + 1016
    assert rt.read("s.calls") == 2                          # SUPER^ ran the base method on s


def test_interface_must_be_implemented():
    src = SHAPES.replace("shapes[1] := s;", "shapes[1] := s; shapes[0] := tmr;").replace(
        "i : INT;", "i : INT; tmr : FB_PLAIN;") + "FUNCTION_BLOCK FB_PLAIN END_FUNCTION_BLOCK"
    with pytest.raises(StError, match="does not implement 'I_SHAPE'"):
        run(src)


def test_fb_body_super_call_and_inherited_variables():
    src = """FUNCTION_BLOCK FB_BASE VAR_OUTPUT n : INT; END_VAR n := n + 1; END_FUNCTION_BLOCK
FUNCTION_BLOCK FB_CHILD EXTENDS FB_BASE VAR_OUTPUT m : INT; END_VAR SUPER^(); m := n * 10; END_FUNCTION_BLOCK
PROGRAM MAIN VAR c : FB_CHILD; END_VAR c(); END_PROGRAM"""
    rt = run(src, scans=3)
    assert rt.read("c.n") == 3 and rt.read("c.m") == 30


def test_method_outputs_and_actions():
    src = """FUNCTION_BLOCK FB_X VAR cnt : INT; END_VAR
METHOD SPLIT : BOOL VAR_INPUT v : INT; END_VAR VAR_OUTPUT hi, lo : INT; END_VAR
hi := v / 10; lo := v MOD 10; SPLIT := TRUE;
END_METHOD
ACTION BUMP: cnt := cnt + 1; END_ACTION
END_FUNCTION_BLOCK
PROGRAM MAIN VAR x : FB_X; h, l : INT; ok : BOOL; END_VAR
ok := x.SPLIT(47, hi => h, lo => l); x.BUMP(); x.BUMP();
END_PROGRAM"""
    rt = run(src)
    assert (rt.read("ok"), rt.read("h"), rt.read("l"), rt.read("x.cnt")) == (True, 4, 7, 2)


def test_pointers_to_fb_instances_and_array_elements():
    src = """FUNCTION_BLOCK SILO VAR_OUTPUT level : INT; END_VAR END_FUNCTION_BLOCK
FUNCTION_BLOCK FILLING
VAR_INPUT PTSILO : POINTER TO SILO; END_VAR
PTSILO^.level := PTSILO^.level + 10;
END_FUNCTION_BLOCK
PROGRAM MAIN
VAR S1 : SILO; FIL1 : FILLING(PTSILO := ADR(S1)); arr : ARRAY[1..5] OF INT := [1, 2, 3, 4, 5];
    p : POINTER TO INT; v, w : INT; isnull : BOOL; q : POINTER TO INT; END_VAR
FIL1();
p := ADR(arr[2]);
v := p^;
p[2] := 40;          (* pointer indexing: arr[4] *)
p := p + SIZEOF(INT);  (* now arr[3] *)
w := p^;
isnull := q = 0;
END_PROGRAM"""
    rt = run(src, scans=2)
    assert rt.read("S1.level") == 20
    assert rt.read("v") == 2 and rt.read("arr[4]") == 40 and rt.read("w") == 3 and rt.read("isnull") is True


def test_ed3_references_ref_to_ref_and_null():
    """IEC 61131-3 ed. 3 references: REF_TO, REF(), NULL, dereference with ^,
    also in an FB instance initialiser (the plcopen target's pointer bindings)."""
    src = """FUNCTION_BLOCK SILO VAR_OUTPUT level : INT; END_VAR END_FUNCTION_BLOCK
FUNCTION_BLOCK FILLING
VAR_INPUT PTSILO : REF_TO SILO; END_VAR
IF PTSILO <> NULL THEN PTSILO^.level := PTSILO^.level + 10; END_IF
END_FUNCTION_BLOCK
PROGRAM MAIN
VAR S1 : SILO; FIL1 : FILLING := (PTSILO := REF(S1)); IDLE : FILLING;
    r : REF_TO INT; x : INT := 5; wasnull, isnull : BOOL; END_VAR
wasnull := r = NULL;
r := REF(x);
r^ := r^ + 1;
isnull := NULL = r;
FIL1();
IDLE();
END_PROGRAM"""
    rt = run(src, scans=2)
    assert rt.read("S1.level") == 20 and rt.read("x") == 7
    assert rt.read("wasnull") is False and rt.read("isnull") is False


def test_ed3_reference_to_a_derived_fb():
    src = """FUNCTION_BLOCK SILO VAR_OUTPUT level : INT; END_VAR END_FUNCTION_BLOCK
FUNCTION_BLOCK BIG_SILO EXTENDS SILO END_FUNCTION_BLOCK
PROGRAM MAIN VAR b : BIG_SILO; r : REF_TO SILO; END_VAR
r := REF(b); r^.level := 3;
END_PROGRAM"""
    assert run(src).read("b.level") == 3


@pytest.mark.parametrize("body,msg", [
    ("r := 0;", "cannot assign"),
    ("r := REF(5);", "REF takes one variable"),
    ("r := REF(x) + 2;", "'+' on REF_TO INT"),
    ("r := REF(y);", "cannot assign REF_TO REAL to REF_TO INT"),
    ("r := ADR(x);", "cannot assign POINTER TO INT to REF_TO INT"),
    ("r := REF(c);", "REF of the constant 'C'"),
    ("r := REF(x + 1);", "REF takes one variable"),
    ("f := REF(s);", "cannot assign REF_TO SILO to REF_TO PUMP"),
    ("r := REF(ca[2]);", "REF of the constant 'CA'"),
    ("r := F0();", "cannot assign"),
])
def test_ed3_references_refuse_what_the_standard_refuses(body, msg):
    src = ("FUNCTION_BLOCK SILO END_FUNCTION_BLOCK FUNCTION_BLOCK PUMP END_FUNCTION_BLOCK "
           "FUNCTION F0 VAR_INPUT a : INT; END_VAR END_FUNCTION "
           f"PROGRAM MAIN VAR r : REF_TO INT; x : INT; y : REAL; s : SILO; f : REF_TO PUMP; END_VAR "
           f"VAR CONSTANT c : INT := 1; ca : ARRAY[1..2] OF INT := [1, 2]; END_VAR {body} END_PROGRAM")
    with pytest.raises(StError) as ei:
        run(src)
    assert msg in str(ei.value)


def test_new_delete_and_references():
    src = """FUNCTION_BLOCK FB_C VAR_OUTPUT n : INT; END_VAR n := n + 1; END_FUNCTION_BLOCK
PROGRAM MAIN
VAR pa : POINTER TO INT; pf : POINTER TO FB_C; i : INT; s : INT; x : INT := 5; r : REFERENCE TO INT;
    ok, gone : BOOL; END_VAR
pa := __NEW(INT, 4);
FOR i := 0 TO 3 DO pa[i] := i * i; END_FOR
FOR i := 0 TO 3 DO s := s + pa[i]; END_FOR
__DELETE(pa);
gone := pa = 0;
pf := __NEW(FB_C);
pf^(); pf^();
r REF= x;
r := r + 1;
ok := __ISVALIDREF(r);
END_PROGRAM"""
    rt = run(src)
    assert rt.read("s") == 0 + 1 + 4 + 9 and rt.read("gone") is True
    assert rt.read("pf^.n") == 2
    assert rt.read("x") == 6 and rt.read("ok") is True


def test_var_in_out_of_fb():
    src = """FUNCTION_BLOCK INC VAR_IN_OUT v : INT; END_VAR v := v + 1; END_FUNCTION_BLOCK
PROGRAM MAIN VAR a : INT; i : INC; END_VAR i(v := a); i(v := a); END_PROGRAM"""
    assert run(src).read("a") == 2


def test_adr_of_function_local():
    src = """FUNCTION F : INT VAR_INPUT x : INT; END_VAR VAR p : POINTER TO INT; END_VAR
p := ADR(x); p^ := p^ * 2; F := x;
END_FUNCTION
PROGRAM MAIN VAR r : INT; END_VAR r := F(21); END_PROGRAM"""
    assert run(src).read("r") == 42


@pytest.mark.parametrize("src,msg", [
    ("PROGRAM MAIN VAR x : INT; END_VAR x := T_HEET; END_PROGRAM", "unknown variable 'T_HEET'"),
    ("PROGRAM MAIN VAR x : INT; t : TON; END_VAR x := t.QQ; END_PROGRAM", "'TON' has no member 'QQ'"),
    ("PROGRAM MAIN VAR x : INT; b : BOOL; END_VAR x := b; END_PROGRAM", "cannot assign BOOL to INT"),
    ("PROGRAM MAIN VAR x : INT; END_VAR IF x THEN x := 1; END_IF END_PROGRAM", "expected a BOOL condition"),
    ("PROGRAM MAIN VAR a : ARRAY[1..3] OF INT; END_VAR a[4] := 1; END_PROGRAM", "index 4 out of range 1..3"),
    ("PROGRAM MAIN VAR t : TON; END_VAR t(IN := TRUE, XX := 1); END_PROGRAM", "'TON' has no input or output"),
    ("PROGRAM MAIN VAR CONSTANT c : INT := 1; END_VAR c := 2; END_PROGRAM", "cannot assign to the constant"),
    ("PROGRAM MAIN VAR x : INT; END_VAR EXIT; END_PROGRAM", "EXIT outside a loop"),
    ("PROGRAM MAIN VAR s : STRING; END_VAR s := 'a' + 'b'; END_PROGRAM", "use CONCAT"),
    ("PROGRAM MAIN VAR x : INT; X : REAL; END_VAR x := 1; END_PROGRAM", "variable 'X' is declared twice"),
    ("PROGRAM MAIN VAR_INPUT a : BOOL; END_VAR VAR A : BOOL; END_VAR END_PROGRAM", "'A' is declared twice"),
])
def test_type_errors_are_located(src, msg):
    with pytest.raises(StError) as ei:
        run(src)
    assert msg in str(ei.value) and str(ei.value).startswith("test.st: POU MAIN, line 1, col ")


def test_fb_init_runs_for_every_instance_with_declared_arguments():
    src = """FUNCTION_BLOCK FB_DEV
VAR_OUTPUT id : STRING; calls : INT; END_VAR
METHOD FB_INIT : BOOL
VAR_INPUT bInitRetains : BOOL; bInCopyCode : BOOL; name : STRING := 'anon'; END_VAR
id := name; calls := calls + 1;
END_METHOD
END_FUNCTION_BLOCK
PROGRAM MAIN VAR a : FB_DEV(name := 'pump'); b : FB_DEV; c : ARRAY[0..1] OF FB_DEV; END_VAR
END_PROGRAM"""
    rt = run(src)
    assert (rt.read("a.id"), rt.read("a.calls")) == ("pump", 1)
    assert (rt.read("b.id"), rt.read("b.calls")) == ("anon", 1)
    assert rt.read("c[1].id") == "anon"
