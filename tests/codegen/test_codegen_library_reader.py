"""The IEC declarations of library/*.st as the generator reads them (pn2plc.iec.from_st, on the
runtime's parser) against two other readings: the runtime's symbol table after loading the
library, and the model read again from the text the st emitter prints for it."""

from __future__ import annotations

from dataclasses import replace

import pytest

from pn2plc import iec
from pn2plc.codegen import library
from pn2plc.codegen.emit_st import emit
from pn2plc.errors import Pn2plcError
from pn2plc.iec.from_st import read_declarations, read_declarations_file, type_from_text
from pn2plc.services.build import parse_type
from pn2plc.services.spec import Located
from pn2plc.st import load_project_text
from pn2plc.st.symbols import Symbols

MARKING = "INT"  # what the generator declares PN_MARKING as for a small net


def _library_files():
    return sorted(library.library_dir().rglob("*.st"))


def _runtime_symbols() -> Symbols:
    text = f"TYPE PN_MARKING : {MARKING}; END_TYPE\n" + "\n".join(p.read_text() for p in _library_files())
    return Symbols(load_project_text(text, "library.st"))


def _as_runtime_names(t: iec.Type) -> str:
    """The runtime's name of a model type (the PN_MARKING alias resolved)."""
    return iec.type_text(t).upper().replace("PN_MARKING", MARKING)


def test_every_library_fb_pin_is_what_the_runtime_declares():
    symbols = _runtime_symbols()
    catalog = library.fb_catalog()
    assert {"PN_PLACE", "PN_TRANSITION"} <= set(catalog)
    for name, entry in catalog.items():
        pou = entry["pou"]
        runtime = symbols.pous[name]
        for kind in ("VAR_INPUT", "VAR_OUTPUT", "VAR"):
            mine = [(v.name.upper(), _as_runtime_names(v.type)) for vl in pou.var_lists if vl.kind == kind
                    for v in vl.variables]
            theirs = [(info.name, info.type.name) for info in runtime.vars.values() if info.section == kind]
            assert mine == theirs, (name, kind)
        assert entry["inputs"] == [n for n, info in runtime.vars.items() if info.section == "VAR_INPUT"]
        assert entry["outputs"] == [n for n, info in runtime.vars.items() if info.section == "VAR_OUTPUT"]
        assert sorted(m.name.upper() for m in pou.methods) == sorted(runtime.methods)
        for m in pou.methods:
            info = runtime.methods[m.name.upper()]
            assert [v.name.upper() for vl in m.var_lists for v in vl.variables] == \
                [d.name for d in info.node.vars], (name, m.name)
            assert (m.return_type is None) == (info.node.return_type is None)


def test_every_library_struct_member_is_what_the_runtime_declares():
    symbols = _runtime_symbols()
    structs = [item for p in _library_files() for item in read_declarations_file(p)
               if isinstance(item, iec.StructType)]
    assert {s.name for s in structs} >= {"PN_ARC", "PN_LINK"}
    for s in structs:
        runtime = symbols.types[s.name.upper()]
        assert [(m.name.upper(), _as_runtime_names(m.type)) for m in s.members] == \
            [(n, t.name) for n, (t, _) in runtime.fields.items()]


def test_the_library_read_again_from_its_printed_text_is_the_same_model():
    for path in _library_files():
        items = read_declarations_file(path)
        project = iec.Project("lib", tuple(i for i in items if not isinstance(i, iec.Pou)),
                              tuple(i for i in items if isinstance(i, iec.Pou)))
        printed = "\n".join(emit(project).values())
        again = read_declarations(printed, "printed.st")
        # the printer adds comments of its own (file headers); declarations and bodies are the same
        strip = [_without_comments(i) for i in items]
        assert [_without_comments(i) for i in again] == strip, path.name


def _without_comments(item):
    return replace(item, comment=None)


SAMPLE = """(* first *)
(* second *)
TYPE Pair :
STRUCT
    lo, hi : INT := -3; (* both ends *)
    grid : ARRAY[-2..2, 0..1] OF BOOL;
END_STRUCT;
END_TYPE
TYPE Count : DINT; END_TYPE
FUNCTION_BLOCK Fb_One EXTENDS Base IMPLEMENTS I_a, Lib.I_b
VAR_INPUT
    Go : BOOL; // pulse
    Link : POINTER TO Pair := 0;
END_VAR
VAR CONSTANT
    Limit : Count := 10;
END_VAR
METHOD PRIVATE Check : BOOL
VAR_INPUT
    n : INT;
END_VAR
Check := n > Limit;
END_METHOD
IF Go THEN
    Go := FALSE; (* inside the body *)
END_IF
END_FUNCTION_BLOCK
"""


def test_names_initial_values_comments_and_bodies_as_written():
    pair, count, fb = read_declarations(SAMPLE, "sample.st")
    INT, BOOL = iec.Elementary("INT"), iec.Elementary("BOOL")
    assert pair == iec.StructType("Pair", (
        iec.Variable("lo", INT, "-3", "both ends"), iec.Variable("hi", INT, "-3", "both ends"),
        iec.Variable("grid", iec.Array(((-2, 2), (0, 1)), BOOL))), "first\nsecond")
    assert count == iec.AliasType("Count", iec.Elementary("DINT"))
    assert fb.name == "Fb_One" and fb.extends == "Base" and fb.implements == ("I_a", "Lib.I_b")
    assert fb.var_lists == (
        iec.VarList("VAR_INPUT", (iec.Variable("Go", BOOL, None, "pulse"),
                                  iec.Variable("Link", iec.Pointer(iec.Derived("Pair")), "0"))),
        iec.VarList("VAR", (iec.Variable("Limit", iec.Derived("Count"), "10"),), constant=True))
    (check,) = fb.methods
    assert check == iec.Method("Check", (iec.VarList("VAR_INPUT", (iec.Variable("n", INT),)),),
                              iec.StBody("Check := n > Limit;"), BOOL, "PRIVATE")
    assert fb.body == iec.StBody("IF Go THEN\n    Go := FALSE; (* inside the body *)\nEND_IF")


@pytest.mark.parametrize("text, line, column, words", [
    ("FUNCTION_BLOCK F\nVAR_INPUT\n    GO BOOL;\nEND_VAR\nEND_FUNCTION_BLOCK\n", 3, 8, "expected"),
    ("FUNCTION_BLOCK F\nVAR_INPUT\n    GO : BOOL;\n", 4, 1, "END_VAR"),
    ("FUNCTION_BLOCK F\nVAR\n    R : REF_TO INT;\nEND_VAR\nEND_FUNCTION_BLOCK\n", 3, 9, "REF_TO"),
    ("FUNCTION_BLOCK F\nVAR\n    A : ARRAY[1..N] OF INT;\nEND_VAR\nEND_FUNCTION_BLOCK\n", 3, 18, "integer literals"),
    ("TYPE E : (RED, GREEN); END_TYPE\n", 1, 6, "only STRUCT"),
    ("PROGRAM P\nEND_PROGRAM\n", 1, 1, "expected TYPE or FUNCTION_BLOCK"),
    ("FUNCTION_BLOCK F\nVAR RETAIN\n    X : INT;\nEND_VAR\nEND_FUNCTION_BLOCK\n", 2, 1, "RETAIN"),
    ("FUNCTION_BLOCK F\nINITIAL_STEP S0 : END_STEP\nEND_FUNCTION_BLOCK\n", 2, 1, "SFC"),
    ("FUNCTION_BLOCK F\nPROPERTY P : INT\nGET\nP := 1;\nEND_GET\nEND_PROPERTY\nEND_FUNCTION_BLOCK\n", 2, 1,
     "not supported"),
])
def test_a_malformed_library_file_is_a_located_error(tmp_path, text, line, column, words):
    path = tmp_path / "BAD.st"
    path.write_text(text)
    with pytest.raises(Pn2plcError) as info:
        read_declarations_file(path)
    error = info.value
    assert (error.file, error.line, error.column) == (str(path), line, column), str(error)
    assert words in error.message


def test_a_type_of_a_spec_is_read_by_the_st_parser_and_located_at_the_spec():
    assert type_from_text("ARRAY[0..3] OF POINTER TO Pn_Arc") == \
        iec.Array(((0, 3),), iec.Pointer(iec.Derived("Pn_Arc")))
    assert parse_type(" time ") == iec.Elementary("TIME")
    where = Located("spec.yaml", 7, 9)
    with pytest.raises(Pn2plcError) as info:
        parse_type("STRING(20)", where)
    assert (info.value.file, info.value.line, info.value.column) == ("spec.yaml", 7, 9)
    assert "type 'STRING(20)' is not supported" in info.value.message
    with pytest.raises(Pn2plcError, match="not supported"):
        parse_type("ARRAY[1..] OF INT")
