"""Writing a mapping of inputs (scan(inputs)) and polling several paths (reader) are compiled
into one function each; they must behave exactly like write() and read() path by path."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from pn2plc.st import StError

from tests.st.st_util import prog, runtime

PLANT = """
TYPE POINT : STRUCT X : INT; Y : REAL; END_STRUCT END_TYPE
FUNCTION_BLOCK DEV
VAR_INPUT GO : BOOL; LEVEL : UINT; END_VAR
VAR_OUTPUT DONE : BOOL; END_VAR
DONE := GO AND LEVEL > 3;
END_FUNCTION_BLOCK
"""
DECLS = """
    B : BOOL; I : INT; U : USINT; D : DINT; R : REAL; L : LREAL; S : STRING(4);
    A : ARRAY[1..3] OF BOOL; P : POINT; F : DEV; K : INT := 2; N : DINT;
"""
BODY = "N := N + 1; F(); IF B THEN I := I + 1; END_IF"
PATHS = ["B", "I", "U", "D", "R", "L", "S", "A[1]", "A[3]", "P.X", "P.Y", "F.GO", "F.LEVEL"]

values = st.one_of(st.booleans(), st.integers(-70000, 70000), st.floats(allow_nan=False, width=32),
                   st.text(max_size=6), st.none())


def _state(rt):
    return {p: rt.read(p) for p in PATHS + ["N", "F.DONE"]}


def _outcome(rt, fn):
    try:
        fn()
    except StError as e:
        return ("error", str(e), _state(rt))
    return ("ok", None, _state(rt))


@given(st.lists(st.tuples(st.sampled_from(PATHS), values), min_size=1, max_size=8), st.integers(1, 3))
def test_scan_with_inputs_is_write_path_by_path(pairs, repeats):
    inputs = dict(pairs)
    bulk, single = runtime(prog(BODY, DECLS, PLANT)), runtime(prog(BODY, DECLS, PLANT))

    def one_by_one():
        for name, value in inputs.items():
            single.write(name, value)
        single.scan()
    for _ in range(repeats):                     # the second scan runs the compiled writer again
        assert _outcome(bulk, lambda: bulk.scan(inputs)) == _outcome(single, one_by_one)


def test_a_bad_value_is_named_with_its_path_and_earlier_inputs_are_written():
    rt = runtime(prog(BODY, DECLS, PLANT))
    rt.scan({"I": 5, "B": True})
    with pytest.raises(StError, match="'A\\[1\\]' is BOOL, got 'yes'"):
        rt.scan({"I": 7, "A[1]": "yes", "U": 3})
    assert rt.read("I") == 7 and rt.read("U") == 0 and rt.read("N") == 1


def test_inputs_wrap_and_convert_like_write():
    rt = runtime(prog(BODY, DECLS, PLANT))
    rt.scan({"I": 40000, "U": -1, "B": 2, "R": 0.1, "S": "abcdefg", "F.LEVEL": 7, "F.GO": 1})
    assert (rt.read("I"), rt.read("U"), rt.read("B"), rt.read("S")) == (40000 - 65536 + 1, 255, True, "abcd")  # B: I + 1
    assert rt.read("R") == pytest.approx(0.1) and rt.read("R") != 0.1          # single precision
    assert rt.read("F.DONE") is True


def test_side_effect_paths_are_written_once():
    """A property setter runs code: such a path is never part of a compiled batch, so a failing
    write later in the mapping cannot run the setter twice."""
    src = """
    FUNCTION_BLOCK CNT
    VAR n : INT; END_VAR
    PROPERTY V : INT
    SET n := n + 1; END_SET
    END_PROPERTY
    END_FUNCTION_BLOCK
    PROGRAM MAIN
    VAR C : CNT; B : BOOL; END_VAR
    END_PROGRAM
    """
    rt = runtime(src)
    rt.scan({"C.V": 1})
    with pytest.raises(StError, match="is BOOL"):
        rt.scan({"C.V": 1, "B": "no"})
    assert rt.read("C.n") == 2


def test_variable_indexes_are_read_when_written():
    rt = runtime(prog("", "K : INT := 1; A : ARRAY[1..3] OF INT;"))
    rt.scan({"K": 3, "A[K]": 9})
    rt.scan({"K": 2, "A[K]": 8})
    assert rt.read("A") == [0, 8, 9]
    with pytest.raises(StError, match="out of range"):
        rt.scan({"K": 4, "A[K]": 1})


def test_many_different_input_sets():
    rt = runtime(prog("", "A : ARRAY[0..39] OF INT;"))
    for k in range(40):                          # more sets than are compiled: the rest go one by one
        rt.scan({f"A[{k}]": k, f"A[{(k + 1) % 40}]": -k})
    assert rt.read("A") == [-39] + list(range(1, 40))


@pytest.mark.parametrize("path", [
    "B; import os", "B = 1 or __import__('os').system('true')", "A[1]) ; x = (1", "__class__",
    "B.__class__", "A[1 if 1 else 2]", "B\nimport os", "B # c", "'B'",
])
def test_hostile_paths_are_refused(path):
    rt = runtime(prog(BODY, DECLS, PLANT))
    with pytest.raises(StError):
        rt.scan({"B": True, path: True})
    if not path.startswith("'"):                 # a literal reads as its value
        with pytest.raises(StError):
            rt.reader(["B", path])


def test_a_literal_path_reads_as_its_text():
    text = "x\"); __import__('os').system('false'); (\""
    rt = runtime(prog(BODY, DECLS, PLANT))
    assert rt.reader(["B", "'" + text.replace("'", "$'") + "'"])() == (False, text)


def test_reader_matches_read():
    rt = runtime(prog(BODY, DECLS, PLANT))
    rt.scan({"I": 3, "A[3]": True, "P.X": -4, "F.GO": True, "F.LEVEL": 9})
    read_all = rt.reader(PATHS + ["F.DONE", "I.0", "I.1", "N"])
    assert read_all() == tuple(rt.read(p) for p in PATHS + ["F.DONE", "I.0", "I.1", "N"])
    rt.scan({"I": 4})
    assert read_all()[1] == 4 and read_all()[-1] == 2


def test_reader_follows_the_current_state():
    rt = runtime(prog("N := N + 1;", "N : INT; M : ARRAY[0..2] OF INT;"))
    read = rt.reader(["N", "M[1]"])
    snap = rt.snapshot()
    rt.run(3)
    assert read() == (3, 0)
    rt.restore(snap)
    assert read() == (0, 0)
