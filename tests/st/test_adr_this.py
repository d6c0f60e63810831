"""ADR(THIS^): an FB hands its own address on, e.g. to register itself in a directory."""

from tests.st.st_util import run

SRC = """
FUNCTION_BLOCK NODE
VAR_INPUT ID : INT; END_VAR
METHOD Kind : INT
Kind := 1;
END_METHOD
METHOD Join : BOOL
VAR_INPUT DIR : POINTER TO DIRECTORY; END_VAR
Join := DIR^.Add(ID, ADR(THIS^));
END_METHOD
END_FUNCTION_BLOCK
FUNCTION_BLOCK LIFT EXTENDS NODE
METHOD Kind : INT
Kind := 2;
END_METHOD
END_FUNCTION_BLOCK
FUNCTION_BLOCK DIRECTORY
VAR ENTRIES : ARRAY[1..4] OF POINTER TO NODE; END_VAR
METHOD Add : BOOL
VAR_INPUT ID : INT; P : POINTER TO NODE; END_VAR
ENTRIES[ID] := P;
Add := TRUE;
END_METHOD
METHOD At : POINTER TO NODE
VAR_INPUT ID : INT; END_VAR
At := ENTRIES[ID];
END_METHOD
END_FUNCTION_BLOCK
PROGRAM MAIN
VAR d : DIRECTORY; a : NODE := (ID := 1); b : LIFT := (ID := 2); ok1, ok2 : BOOL; k1, k2, id2 : INT;
    unset : BOOL; END_VAR
IF NOT ok2 THEN
  ok1 := a.Join(ADR(d));
  ok2 := b.Join(ADR(d));
END_IF;
k1 := d.At(1)^.Kind();
k2 := d.At(2)^.Kind();
id2 := d.At(2)^.ID;
unset := d.At(3) = 0;
b.ID := 7;
END_PROGRAM
"""


def test_adr_this_is_the_instance_itself():
    rt = run(SRC, scans=2)
    assert rt.read("ok1") and rt.read("ok2")
    assert rt.read("k1") == 1 and rt.read("k2") == 2  # the derived FB's method, called through the base pointer
    assert rt.read("id2") == 7  # the pointer reaches the instance, not a copy
    assert rt.read("unset")
