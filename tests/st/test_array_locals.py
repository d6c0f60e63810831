"""A body that calls nothing reaches its arrays through locals taken once per call; whatever
makes a variable hold another list (a whole-array assignment, a write through a pointer, a
structure assignment) must still be seen by the element accesses that follow it."""

from tests.st.st_util import prog, run

DECLS = "K : INT; A, B, C : ARRAY[1..3] OF INT;"


def test_whole_array_assignments_between_element_accesses():
    body = ("A[1] := A[1] + 1; IF A[1] > 2 THEN B := A; B[2] := 7; END_IF C := A; C[1] := 9; "
            "FOR K := 1 TO 3 DO A[K] := A[K] + B[K]; END_FOR")
    rt = run(prog(body, DECLS), scans=4)
    # scan 3 copies A = [3, 0, 0] into B and adds it; scan 4 starts from A = [6, 7, 0]
    assert (rt.read("A"), rt.read("B"), rt.read("C")) == ([14, 14, 0], [7, 7, 0], [9, 7, 0])


def test_assigned_whole_before_the_first_element_access():
    rt = run(prog("B := A; B[1] := B[1] + 5; A := B; A[2] := A[1] * 2;", DECLS), scans=2)
    assert (rt.read("A"), rt.read("B")) == ([10, 20, 0], [10, 10, 0])


def test_a_write_through_a_pointer_replaces_the_array():
    src = prog("A[1] := 1; P^ := B; A[2] := 5; B[3] := B[3] + 1;",
               "A : ARRAY[1..3] OF INT; B : ARRAY[1..3] OF INT := [7, 8, 9]; "
               "P : POINTER TO ARRAY[1..3] OF INT := ADR(A);")
    rt = run(src, scans=2)
    assert (rt.read("A"), rt.read("B")) == ([7, 5, 10], [7, 8, 11])


def test_a_structure_assignment_replaces_its_arrays():
    src = """
    TYPE S : STRUCT V : ARRAY[0..1] OF INT; END_STRUCT END_TYPE
    FUNCTION_BLOCK F
    VAR_INPUT SRC : S; END_VAR
    VAR V : ARRAY[0..1] OF INT; COPY : S; END_VAR
    V[0] := V[0] + 1; COPY := SRC; COPY.V[1] := COPY.V[1] + V[0];
    END_FUNCTION_BLOCK
    PROGRAM MAIN
    VAR X : F; END_VAR
    X.SRC.V[1] := 10;
    X();
    END_PROGRAM
    """
    rt = run(src, scans=3)
    assert (rt.read("X.V"), rt.read("X.COPY.V"), rt.read("X.SRC.V")) == ([3, 0], [0, 13], [0, 10])
