"""--target s7: SCL external sources as TIA Portal imports them.

The structure is read back by a reader of this test's own (not pn2plc's SCL front end):
the block layout TIA Portal's "Generate blocks from source" expects, every local of the FB
written ``#NAME`` in the body, the IEC timers as TIA Portal's multi-instance types. The
behaviour is proven by the embedded runtime, which loads the files through its SCL front
end and runs the OB that calls the FB: trace-identical with the reference engine."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from pn2plc.cli import main
from pn2plc.cli.common import supervised
from pn2plc.codegen import generate
from pn2plc.codegen.targets.s7 import local_references
from pn2plc.equivalence import Options, verify_exhaustive, verify_random
from pn2plc.errors import ModelError, Pn2plcError
from pn2plc.io import load_net
from pn2plc.model import PetriNet, Place, Transition
from tests.codegen.codegen_harness import compare
from tests.codegen.codegen_nets import continuing, hostile_names_net, reference_net
from tests.strategies import nets_with_traces

ROOT = Path(__file__).resolve().parents[2]
SILOS = ROOT / "examples" / "silos" / "net.yaml"


def silos_of_one_type(tmp_path):
    """The supervised silo net with every silo a SILO_WITH_MIXER_AND_HEATER, so that each service FB
    type is declared once (the example itself declares FILLING and EMPTYING once per bound type, see
    test_codegen_bound_type_variants.py). The service types are renamed, as the shipped library's
    FILLING works on SILO."""
    text = SILOS.read_text().replace("{type: SILO}", "{type: SILO_WITH_MIXER_AND_HEATER}")
    for old, new in {"FILLING": "FILL_SVC", "EMPTYING": "EMPTY_SVC", "HEATING": "HEAT_SVC",
                     "MIXING": "MIX_SVC"}.items():
        text = text.replace(f"type: {old},", f"type: {new},")
    path = tmp_path / "net.yaml"
    path.write_text(text)
    return supervised(load_net(str(path)))


def timed_net() -> PetriNet:
    """A delay (a TON multi-instance), a signal, a guard and a switch-free loop."""
    places = [Place("idle", 1), Place("busy"), Place("done")]
    transitions = [Transition("start", pre={"idle": 1}, post={"busy": 1}, guard="GO"),
                   Transition("work", kind="timed", delay_ms=40, pre={"busy": 1}, post={"done": 1}),
                   Transition("back", kind="uncontrollable", signal="BACK", pre={"done": 1}, post={"idle": 1})]
    return PetriNet("timed", places, transitions)


# --- a reader of SCL external sources, this test's own -----------------------------------------

TOKEN = re.compile(r"""(?P<comment>\(\*.*?\*\)|//[^\n]*|^[ \t]*REGION\b[^\n]*)|(?P<string>'(?:\$.|[^'$])*')"""
                   r"""|(?P<quoted>"[^"]*")"""
                   r"""|(?P<typed>[A-Za-z_]\w*\#[\w.:#+-]+)|(?P<hash>\#)?(?P<name>[A-Za-z_]\w*)"""
                   r"""|(?P<op>:=|=>|\S)""", re.S | re.M)
BLOCK = re.compile(r'^(FUNCTION_BLOCK|DATA_BLOCK|ORGANIZATION_BLOCK|TYPE) "(\w+)"\n(.*?)^END_\1$', re.M | re.S)
SECTION = re.compile(r"^   ((?:VAR_INPUT|VAR_OUTPUT|VAR_IN_OUT|VAR_TEMP|VAR)(?: CONSTANT| RETAIN)?) *\n(.*?)^   END_VAR$",
                     re.M | re.S)
# a declaration at the section's indentation; TIA Portal's exports add attributes after the name
DECLARATION = re.compile(r'^      "?(\w+)"?(?: \{[^}]*\})? : ([^;:=]+?)(?: := [^;]+)?;', re.M)


def read_blocks(text: str) -> dict:
    return {name: (kind, body) for kind, name, body in BLOCK.findall(text)}


def fb_layout(body: str) -> dict:
    head, sep, statements = body.partition("\nBEGIN\n")
    assert sep, "no BEGIN line between the declarations and the statements"
    lines = head.split("\n")
    assert lines[:2] == ["{ S7_Optimized_Access := 'TRUE' }", "VERSION : 0.1"], lines[:2]
    sections = [(kind, dict(DECLARATION.findall(decls))) for kind, decls in SECTION.findall(head)]
    return {"sections": sections, "statements": statements}


def bare_locals(statements: str, local_names: set) -> list:
    """Names of locals written without ``#`` in the statements (not after '.', not a parameter
    name of a call, ``pin :=`` / ``pin =>``)."""
    tokens = [m for m in TOKEN.finditer(statements) if m.lastgroup not in ("string", "comment")]
    found = []
    for k, m in enumerate(tokens):
        if m.lastgroup != "name" or m.group("hash") is not None or m.group("name").upper() not in local_names:
            continue
        before = tokens[k - 1].group(0) if k else ""
        after = tokens[k + 1].group(0) if k + 1 < len(tokens) else ""
        if before == "." or (after in (":=", "=>") and before in ("(", ",")):
            continue
        found.append(m.group("name"))
    return found


def s7_files(net):
    project = generate(net, target="s7", style="flat")
    return project, {name: data.decode("utf-8") for name, data in project.files.items()}


def test_the_reader_can_fail():
    layout = fb_layout("{ S7_Optimized_Access := 'TRUE' }\nVERSION : 0.1\n   VAR\n      A : BOOL;\n   END_VAR\n"
                       "\nBEGIN\nA := 'A' = (* A *) #B.A;\n")
    assert layout["sections"] == [("VAR", {"A": "BOOL"})]
    assert bare_locals(layout["statements"], {"A", "B"}) == ["A"]
    assert bare_locals("#F(A := 1, B => #A);\nA := 2;\n", {"A", "B"}) == ["A"]
    with pytest.raises(AssertionError):
        fb_layout("VERSION : 0.1\n   VAR\n   END_VAR\n#A := 1;\n")


REAL_FBS = ["tia-portal-mcp/AnalogInput.scl", "tia-portal-mcp/DamperDigital.scl", "tia-portal-mcp/nStageHeater.scl",
            "SCL-UnitTesting/UnitTest.scl"]


@pytest.mark.parametrize("name", REAL_FBS)
def test_the_reader_describes_real_tia_portal_exports(name):
    """The rules the emitted FB is held to hold for FBs TIA Portal wrote: the attribute and
    VERSION lines, the sections, BEGIN, and no local without its ``#``."""
    text = (ROOT / "tests" / "data" / "scl" / name).read_text(encoding="utf-8-sig")
    ((kind, body),) = read_blocks(text.split("\nEND_TYPE\n")[-1]).values()
    assert kind == "FUNCTION_BLOCK"
    layout = fb_layout(body)
    local_names = {n.upper() for _, decls in layout["sections"] for n in decls}
    assert local_names and bare_locals(layout["statements"], local_names) == []


@pytest.mark.parametrize("make", [reference_net, hostile_names_net, timed_net])
def test_blocks_are_laid_out_as_tia_portal_imports_them(make):
    net = supervised(make()) if make is reference_net else make()
    project, files = s7_files(net)
    program = project.mapping["program"]
    fb, db, ob = f"{program}.scl", f"{program}_DB.db", f"{program}_CYCLE.scl"
    assert {fb, db, ob} <= set(files) and all(n.endswith((".scl", ".db", ".udt")) for n in files)
    blocks = read_blocks(files[fb])
    assert list(blocks) == [program] and blocks[program][0] == "FUNCTION_BLOCK"
    layout = fb_layout(blocks[program][1])
    kinds = [kind.split(" ")[0] for kind, _ in layout["sections"]]
    assert kinds == sorted(kinds, key=["VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT", "VAR", "VAR_TEMP"].index)
    local_names = {name.upper() for _, decls in layout["sections"] for name in decls}
    assert bare_locals(layout["statements"], local_names) == []
    assert "#" in layout["statements"]
    types = {t for _, decls in layout["sections"] for t in decls.values()}
    assert not types & {"TON", "TOF", "TP", "CTU", "CTD"}  # TIA Portal's names of the IEC timers
    db_blocks = read_blocks(files[db])
    assert db_blocks[f"{program}_DB"][0] == "DATA_BLOCK"
    assert f'\nNON_RETAIN\n"{program}"\n\nBEGIN\n' in db_blocks[f"{program}_DB"][1]
    ob_kind, ob_body = read_blocks(files[ob])[f"{program}_CYCLE"]
    assert ob_kind == "ORGANIZATION_BLOCK" and f'\n   "{program}_DB"();\n' in ob_body
    assert "set its cyclic time to T#10ms" in files[ob]
    assert project.mapping["entry"] == {"program": f"{program}_CYCLE", "instance": f"{program}_DB",
                                        "interval": "T#10ms"}


def test_timers_are_tia_multi_instances():
    _project, files = s7_files(timed_net())
    decls = {name: t for _, d in fb_layout(read_blocks(files["TIMED_COORDINATION.scl"])
                                          ["TIMED_COORDINATION"][1])["sections"] for name, t in d.items()}
    assert "TON_TIME" in " ".join(decls.values())


def test_body_first_line_is_the_first_statement():
    project, files = s7_files(timed_net())
    lines = files[project.mapping["file"]].split("\n")
    first = project.mapping["body_first_line"]
    assert lines[first - 2] == "BEGIN" and lines[first - 1].strip()


def test_output_is_deterministic():
    first = generate(reference_net(), target="s7", style="flat")
    second = generate(reference_net(), target="s7", style="flat")
    assert first.files == second.files


def test_in_out_bindings_are_passed_at_every_call(tmp_path):
    project, files = s7_files(silos_of_one_type(tmp_path))
    layout = fb_layout(read_blocks(files["SILOS_COORDINATION.scl"])["SILOS_COORDINATION"][1])
    calls = re.findall(r"^\s*#(FIL\d|EMP\d|HEA\d|MIX\d)\((.*)\);$", layout["statements"], re.M)
    assert {callee for callee, _ in calls} == {f"{k}{n}" for k in ("FIL", "EMP") for n in "1234"} | {
        "HEA2", "HEA4", "MIX3", "MIX4"}
    for callee, args in calls:
        assert re.search(rf"\bSILO := #S{callee[-1]}\b", args), (callee, args)
    assert "ADR(" not in files["SILOS_COORDINATION.scl"] and "POINTER" not in files["SILOS_COORDINATION.scl"]


def test_parameters_are_start_values_of_the_instance_db(tmp_path):
    from pn2plc.st import Runtime, load_project_text

    project, files = s7_files(silos_of_one_type(tmp_path))
    fb = files["SILOS_COORDINATION.scl"]
    assert re.search(r"^      HEA2 : \"HEAT_SVC\";$", fb, re.M)  # no structured initialiser in the FB
    db = read_blocks(files["SILOS_COORDINATION_DB.db"])["SILOS_COORDINATION_DB"][1]
    starts = db.split("\nBEGIN\n", 1)[1].split()
    assert " ".join(starts) == ("HEA2.T_HEAT := 60.0; MIX3.T_MIX := T#15s; MIX4.T_MIX := T#15s; "
                                "HEA4.T_HEAT := 60.0;")
    stub = "FUNCTION_BLOCK HEAT_SVC\nVAR_INPUT T_HEAT : REAL; END_VAR\nEND_FUNCTION_BLOCK\n"
    loaded = load_project_text(stub, "stub.st")
    loaded.merge(load_project_text("DATA_BLOCK \"D\" \"HEAT_SVC\"\nBEGIN\n   T_HEAT := 60.0;\nEND_DATA_BLOCK\n"
                                   "ORGANIZATION_BLOCK \"M\"\nBEGIN\nEND_ORGANIZATION_BLOCK\n", "db.scl"))
    assert Runtime(loaded, program="M").read("D.T_HEAT") == 60.0


@pytest.mark.parametrize("initial, want", [
    ("(T_HEAT := 60.0)", ["X.T_HEAT := 60.0;"]),
    ("(A := 1, B := (C := 'x,y', D := [1, 2(0)]), E := MIN(1, 2))",
     ["X.A := 1;", "X.B.C := 'x,y';", "X.B.D := [1, 2(0)];", "X.E := MIN(1, 2);"]),
])
def test_structured_initialisers_become_member_paths(initial, want):
    from pn2plc.codegen.targets.s7 import start_values

    assert start_values("X", initial) == want


def test_silo_example_declares_an_fb_type_per_bound_type():
    """SCL has no EXTENDS: FIL1 (on the SILO S1) is a FILLING, FIL2 (on S2, a
    SILO_WITH_MIXER_AND_HEATER) a FILLING_SILO_WITH_MIXER_AND_HEATER."""
    project, files = s7_files(supervised(load_net(str(SILOS))))
    sections = dict(fb_layout(read_blocks(files["SILOS_COORDINATION.scl"])["SILOS_COORDINATION"][1])["sections"])
    kept = sections["VAR RETAIN"]  # the bound FB instances, kept by a warm start with the marking
    assert kept["FIL1"] == '"FILLING"' and kept["FIL2"] == '"FILLING_SILO_WITH_MIXER_AND_HEATER"'
    assert kept["HEA2"] == '"HEATING"'
    assert {"SILOS_COORDINATION.scl", "SILOS_COORDINATION_CYCLE.scl", "SILOS_COORDINATION_DB.db"} <= set(files)


def test_oop_style_is_refused():
    with pytest.raises(Pn2plcError, match="no OOP"):
        generate(reference_net(), target="s7", style="oop")


def test_a_block_name_taken_by_an_fb_type_is_refused():
    net = PetriNet("n", [Place("a", 1), Place("b")],
                   [Transition("t", pre={"a": 1}, post={"b": 1}, request="X.GO")],
                   instances={"X": {"type": "N_COORDINATION_DB"}})
    with pytest.raises(Pn2plcError, match="N_COORDINATION_DB, which is an FB type"):
        generate(net, target="s7", style="flat")


# --- the # rewriting ----------------------------------------------------------------------------

@pytest.mark.parametrize("text, want", [
    ("A AND NOT B.Q", "#A AND NOT #B.Q"),
    ("M[K + 1] > 0", "#M[#K + 1] > 0"),
    ("BOOL_TO_INT(X) + T#5s", "BOOL_TO_INT(#X) + T#5s"),
    ("S = 'A B' (* C *)", "#S = 'A B' (* C *)"),
    ("E_STATE#IDLE = ST", "E_STATE#IDLE = #ST"),
    ("TRUE", "TRUE"),
])
def test_locals_are_prefixed_by_tokens(text, want):
    assert local_references(text) == want


# --- behaviour: the runtime runs the SCL files through the OB and the instance DB ---------------

@pytest.mark.parametrize("make", [reference_net, hostile_names_net, timed_net])
def test_fixed_nets_verify_trace_identical(make):
    net = supervised(make()) if make is reference_net else make()
    result = verify_random(net, Options(target="s7", style="flat"), runs=5, scans=120, seed=3)
    assert result.passed, result.describe(net)


def test_silo_net_with_in_out_bindings_verifies(tmp_path):
    net = continuing(silos_of_one_type(tmp_path))
    result = verify_random(net, Options(target="s7", style="flat"), runs=4, scans=200, seed=1)
    assert result.passed, result.describe(net)
    assert not result.never_fired(net)


def test_exhaustive_on_a_small_net():
    result = verify_exhaustive(timed_net(), Options(target="s7", style="flat"), max_states=2000)
    assert result.passed and result.complete, result.describe(timed_net())


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces(instances=True, max_places=5, max_transitions=5))
def test_random_nets_run_trace_identical(case):
    net, rows = case
    try:
        project = generate(net, target="s7", style="flat")
    except ModelError as error:  # an instance called without the VAR_IN_OUT its FB type has (IEC wants it)
        assert "which every call must pass" in error.message, error
        return
    assert compare(net, project, rows) is None


def test_verify_command_line(tmp_path, capsys):
    net = tmp_path / "net.yaml"
    net.write_text(SILOS.read_text())
    assert main(["verify", str(net), "--target", "s7", "--runs", "1", "--scans", "20"]) == 0
    out = tmp_path / "out"
    one = silos_of_one_type(tmp_path)  # writes tmp_path/net.yaml again, of one silo type
    assert one is not None
    assert main(["generate", str(tmp_path / "net.yaml"), "--target", "s7", "-o", str(out)]) == 0
    mapping = json.loads((out / "mapping.json").read_text())
    assert mapping["entry"]["instance"] == "SILOS_COORDINATION_DB"
    assert sorted(p.name for p in out.iterdir()) == sorted(mapping["files"] + ["mapping.json", "silos.report.txt"])
    assert main(["verify", str(tmp_path / "net.yaml"), "--target", "s7", "--artefact", str(out), "--runs", "2",
                 "--scans", "60"]) == 0


def test_block_names_over_the_limit_are_a_warning():
    from pn2plc.codegen.names import too_long

    long_name = "N" * 112  # the program N..._COORDINATION fits 125, its _CYCLE OB and _DB do not
    net = PetriNet(long_name, [Place("a", 1), Place("b")], [Transition("t", pre={"a": 1}, post={"b": 1})])
    project = generate(net, target="s7", style="flat")
    program = project.mapping["program"]
    assert not too_long([program], 125)
    said = "\n".join(project.warnings)
    assert f"block name {program}_DB is longer than 125" in said and f"{program}_CYCLE" in said


def test_scl_words_are_never_generated_names():
    net = PetriNet("n", [Place("BEGIN", 1), Place("region"), Place("Version")],
                   [Transition("GOTO", pre={"BEGIN": 1}, post={"region": 1}, guard="TITLE"),
                    Transition("network", pre={"region": 1}, post={"Version": 1})])
    project, files = s7_files(net)
    layout = fb_layout(read_blocks(files["N_COORDINATION.scl"])["N_COORDINATION"][1])
    names = {n.upper() for _, decls in layout["sections"] for n in decls}
    udts = " ".join(text for name, text in files.items() if name.endswith(".udt"))
    members = {m.upper() for m in re.findall(r"^      (\w+) :", udts, re.M)}
    from pn2plc.codegen.targets.s7 import SCL_WORDS

    assert not (names | members) & set(SCL_WORDS)
    assert compare(net, project, [{"TITLE": True}] * 3) is None


def test_simulate_with_the_s7_files_writes_the_reference_trace(tmp_path):
    net_file = tmp_path / "timed.yaml"
    from pn2plc.io import save_net

    save_net(timed_net(), str(net_file))
    inputs = tmp_path / "in.csv"
    inputs.write_text("scan,GO,BACK\n0,1,0\n3,0,0\n9,0,1\n10,0,0\n12,1,0\n")
    traces = {}
    for engine in ("reference", "st"):
        out = tmp_path / f"{engine}.csv"
        extra = ["--target", "s7", "--style", "flat"] if engine == "st" else []
        assert main(["simulate", str(net_file), "--inputs", str(inputs), "--scans", "30", "--engine", engine,
                     *extra, "--trace", str(out)]) == 0
        traces[engine] = out.read_bytes()
    assert traces["st"] == traces["reference"] and traces["st"].count(b"\n") > 20


def test_an_fb_type_named_like_the_targets_own_blocks_is_refused_at_its_line(tmp_path, capsys):
    path = tmp_path / "n.yaml"
    path.write_text("""name: n
places: [{name: a, marking: 1}, {name: b}]
transitions:
  - {name: go, pre: {a: 1}, post: {b: 1}, request: V1.REQ}
  - {name: back, kind: uncontrollable, pre: {b: 1}, post: {a: 1}, event: V1.DONE}
instances:
  V1: {type: N_COORDINATION_CYCLE}
""", encoding="utf-8")
    assert main(["generate", str(path), "-o", str(tmp_path / "out"), "--target", "s7"]) == 2
    err = capsys.readouterr().err
    assert f"{path}:7:" in err and "instance 'V1'" in err and "cyclic OB N_COORDINATION_CYCLE" in err
    assert "Traceback" not in err and not (tmp_path / "out").exists()
