"""A function block's VAR_IN_OUT at a call: connected at every call, to an instance of its type
(or of a type derived from it) where the pin is a function block (IEC 61131-3 2013, 6.6.1.2)."""

import pytest

from pn2plc.errors import Pn2plcError
from tests.st.st_util import run

TYPES = """FUNCTION_BLOCK SILO VAR_OUTPUT level : INT; END_VAR level := level + 1; END_FUNCTION_BLOCK
FUNCTION_BLOCK BIG_SILO EXTENDS SILO level := level + 10; END_FUNCTION_BLOCK
FUNCTION_BLOCK MIXER VAR_OUTPUT on : BOOL; END_VAR END_FUNCTION_BLOCK
FUNCTION_BLOCK FILLING VAR_IN_OUT S : SILO; END_VAR VAR_OUTPUT seen : INT; END_VAR
seen := S.level;
END_FUNCTION_BLOCK
"""


def program(decls, body):
    return TYPES + f"PROGRAM MAIN VAR {decls} END_VAR\n{body}\nEND_PROGRAM\n"


def test_instance_of_the_type_and_of_a_derived_type_are_passed():
    rt = run(program("f1, f2 : FILLING; s1 : SILO; s2 : BIG_SILO;",
                     "s1(); s2(); f1(S := s1); f2(S := s2);"), scans=3)
    assert (rt.read("f1.seen"), rt.read("f2.seen")) == (3, 30)


@pytest.mark.parametrize("decls, body, message", [
    ("f1 : FILLING; m : MIXER;", "f1(S := m);", "VAR_IN_OUT 'S' of 'FILLING' takes an instance of SILO, not of MIXER"),
    ("f1 : FILLING; s1 : SILO;", "f1(S := s1);\nf1();", "VAR_IN_OUT 'S' of 'FILLING' must be given at every call"),
])
def test_a_wrong_or_missing_in_out_is_a_located_error(decls, body, message):
    with pytest.raises(Pn2plcError) as caught:
        run(program(decls, body))
    text = str(caught.value)
    assert message in text
    assert f"line {len(TYPES.splitlines()) + 2 + body.count(chr(10))}, col" in text  # at the call
