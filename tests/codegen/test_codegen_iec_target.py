"""``--target iec``: one plain IEC 61131-3 file that a real compiler takes as it is.

Three independent checks: a structural reading of the file written here (units in
order, only declared or standard types, no OOP or vendor syntax, the configuration
names the program and the task interval), matiec's ``iec2c`` compiling it (where
the test tools are present), and the embedded runtime running it trace-identical
with the reference engine."""

from __future__ import annotations

import dataclasses
import json
import re
import subprocess
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from pn2plc.cli import main
from pn2plc.codegen import generate
from pn2plc.errors import Pn2plcError
from tests.codegen.codegen_harness import compare
from tests.codegen.codegen_nets import hostile_names_net, reference_net
from tests.strategies import nets_with_traces

ROOT = Path(__file__).resolve().parents[2]
# IEC 61131-3's standard FBs: matiec declares them itself (lib/), the file must not.
STANDARD_FBS = {"TON", "TOF", "TP", "CTU", "CTD", "CTUD", "R_TRIG", "F_TRIG", "SR", "RS"}
ELEMENTARY = {"BOOL", "SINT", "INT", "DINT", "LINT", "USINT", "UINT", "UDINT", "ULINT", "BYTE", "WORD", "DWORD",
              "LWORD", "REAL", "LREAL", "TIME", "DATE", "TIME_OF_DAY", "DATE_AND_TIME", "STRING", "WSTRING"}
NOT_ED2 = {"METHOD", "PROPERTY", "INTERFACE", "EXTENDS", "IMPLEMENTS", "POINTER", "ADR", "__NEW", "THIS", "SUPER",
           "REF_TO", "REF", "ACTION"}


def without_pointers(net):
    """The net with every pointer binding (a parameter naming another instance) dropped."""
    names = set(net.instances or {})
    instances = {name: {k: v for k, v in spec.items() if k == "type" or not (isinstance(v, str) and v in names)}
                 for name, spec in (net.instances or {}).items()}
    return dataclasses.replace(net, instances=instances)


def cell():
    return without_pointers(reference_net())


def the_file(project) -> str:
    (name, data), = project.files.items()
    assert name == f"{project.stem}.st" == project.mapping["file"]
    return data.decode("utf-8")


def check_structure(project, interval: str = "T#10ms") -> None:
    """The file read here, not by pn2plc: what an ed. 2 compiler needs of it."""
    text = the_file(project)
    lines = text.split("\n")
    assert not re.search(r"\(\*(?:(?!\*\)).)*\(\*", text, re.S), "a comment opens inside a comment"
    code = re.sub(r"\(\*.*?\*\)", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", code.upper()))
    assert not words & NOT_ED2, words & NOT_ED2
    assert "^" not in code
    # Top-level units in order: types, FB types, the program, the configuration, nothing else.
    units = re.findall(r"^(TYPE|FUNCTION_BLOCK|PROGRAM|CONFIGURATION)\b\s*(\w*)", code, re.M)
    kinds = "".join({"TYPE": "t", "FUNCTION_BLOCK": "f", "PROGRAM": "p", "CONFIGURATION": "c"}[k] for k, _n in units)
    assert re.fullmatch(r"t*f*pc", kinds), kinds
    declared = {n.upper() for k, n in units if k in ("FUNCTION_BLOCK", "TYPE")}  # FB types, STRUCTs
    declared |= {m.upper() for m in re.findall(r"^\s+(\w+)\s*:\s*\(", code, re.M)}  # enumerated types
    assert units[-2] == ("PROGRAM", project.program)
    # Every type a declaration names is elementary, declared above, or a standard FB.
    for name in re.findall(r"^\s+\w+\s*:\s*(?:ARRAY\s*\[[^\]]*\]\s*OF\s+)?(\w+)", code, re.M):
        assert name.upper() in ELEMENTARY | declared | STANDARD_FBS, name
    assert not re.search(r"ARRAY\s*\[[^\]]*\]\s*OF\s+(?!(" + "|".join(ELEMENTARY) + r")\b)", code), \
        "an array of FB instances"
    config = code[code.index("CONFIGURATION"):].split()
    c = project.mapping["configuration"]
    assert config == ["CONFIGURATION", c["configuration"], "RESOURCE", c["resource"], "ON", "PLC",
                      "TASK", f"{c['task']}(INTERVAL", ":=", f"{interval},", "PRIORITY", ":=", "0);",
                      "PROGRAM", c["instance"], "WITH", f"{c['task']}", ":", f"{project.program};",
                      "END_RESOURCE", "END_CONFIGURATION"]
    assert c["interval"] == interval
    # body_first_line: the line after the program's last END_VAR.
    start = next(k for k, line in enumerate(lines) if line.startswith(f"PROGRAM {project.program}"))
    end_var = max(k for k in range(start, len(lines)) if lines[k] == "END_VAR" and
                  all(not lines[j].startswith("END_PROGRAM") for j in range(start, k)))
    assert project.mapping["body_first_line"] == end_var + 2
    stand_ins = [n for k, n in units if k == "FUNCTION_BLOCK"]
    assert sorted(project.mapping["stand_ins"], key=str.upper) == sorted(
        stand_ins + [m for m in re.findall(r"^\s+(\w+)\s*:\s*\(", code, re.M)], key=str.upper)


@pytest.mark.parametrize("make", [cell, hostile_names_net])
def test_the_file_has_the_structure_an_ed2_compiler_needs(make):
    check_structure(generate(make(), target="iec", style="flat"))


def test_the_task_interval_is_dt_and_the_output_is_deterministic():
    one = generate(cell(), target="iec", style="flat", dt_ms=25)
    check_structure(one, "T#25ms")
    assert generate(cell(), target="iec", style="flat", dt_ms=25).files == one.files


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces(instances=True))
def test_random_nets_run_trace_identical_in_the_runtime(case):
    net, rows = case
    net = without_pointers(net)
    project = generate(net, target="iec", style="flat", bounds="auto")
    check_structure(project)
    assert compare(net, project, rows) is None


@pytest.mark.parametrize("make", [cell, hostile_names_net])
def test_reference_nets_run_trace_identical_in_the_runtime(make):
    import random

    net = make()
    rnd = random.Random(3)
    rows = [{n: rnd.random() < 0.3 for n in net.input_names} for _ in range(300)]
    assert compare(net, generate(net, target="iec", style="flat"), rows) is None


def test_stand_ins_are_said_out_loud():
    project = generate(cell(), target="iec", style="flat")
    assert project.mapping["stand_ins"] == ["AXIS", "DRIVE"]
    assert any("DRIVE is an interface-only stand-in" in w for w in project.warnings)
    assert "(* pn2plc stand-in: interface only" in the_file(project)


def test_a_pointer_binding_is_refused_naming_pin_and_instance():
    with pytest.raises(Pn2plcError, match="pointer pin PTAXIS of instance DRV1 to AX1"):
        generate(reference_net(), target="iec", style="flat")


def test_the_oop_style_is_refused_and_nothing_is_written(tmp_path, capsys):
    from support.nets import PRESS

    path = tmp_path / "press.yaml"
    path.write_text(PRESS)
    out = tmp_path / "out"
    assert main(["generate", str(path), "-o", str(out), "--target", "iec", "--style", "oop"]) == 2
    err = capsys.readouterr().err
    assert "iec target has no OOP extensions: use --style flat" in err and "Traceback" not in err
    assert not out.exists()
    assert main(["generate", str(path), "-o", str(out), "--target", "iec", "--dt", "20ms"]) == 0
    mapping = json.loads((out / "mapping.json").read_text())
    assert mapping["style"] == "flat" and mapping["configuration"]["interval"] == "T#20ms"
    assert mapping["files"] == ["press.st"]


# --- matiec ----------------------------------------------------------------------------

def iec2c() -> Path:
    """matiec's iec2c (see tests/support/tools.py for where it comes from)."""
    from support.tools import matiec_folder

    return matiec_folder() / "iec2c"


def compile_with_matiec(project, folder: Path) -> str:
    compiler = iec2c()
    source = folder / project.mapping["file"]
    source.write_text(the_file(project), encoding="utf-8")
    done = subprocess.run([str(compiler), "-I", str(compiler.parent / "lib"), "-T", str(folder), str(source)],
                          capture_output=True, text=True, timeout=120)
    messages = [line for line in (done.stdout + done.stderr).splitlines()
                if line.strip() and not re.fullmatch(r"[\w.-]+\.(c|h|csv)", line.strip())]
    assert done.returncode == 0 and not messages, "\n".join(messages)
    resource = project.mapping["configuration"]["resource"]
    assert (folder / f"{resource}.c").is_file()
    return (folder / "VARIABLES.csv").read_text(encoding="utf-8")


@pytest.mark.parametrize("make", [cell, hostile_names_net])
def test_iec2c_compiles_the_file_as_it_is(make, tmp_path):
    project = generate(make(), target="iec", style="flat")
    variables = compile_with_matiec(project, tmp_path)
    c = project.mapping["configuration"]
    assert f"{c['configuration']}.{c['resource']}.{c['instance']};{project.program}" in variables


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(nets_with_traces(instances=True))
def test_iec2c_compiles_random_nets(tmp_path_factory, case):
    net, _rows = case
    compile_with_matiec(generate(without_pointers(net), target="iec", style="flat", bounds="auto"),
                        tmp_path_factory.mktemp("iec"))


def arcless_event_net():
    """A rising event that changes no marking: its THEN branch would be empty."""
    from pn2plc.model import PetriNet, Place, Transition

    return PetriNet("arcless", [Place("p", 1)],
                    [Transition("t", kind="uncontrollable", signal="U", pre={}, post={}),
                     Transition("c", pre={"p": 1}, post={"p": 1})])


def test_an_empty_then_branch_is_written_with_the_condition_negated(tmp_path):
    net = arcless_event_net()
    project = generate(net, target="iec", style="flat")
    text = the_file(project)
    # no input place: never disabled, so the fault branch is under IF FALSE
    assert "IF FALSE THEN" in text and not re.search(r"THEN\s*ELSE", text)
    check_structure(project)
    assert compare(net, project, [{"U": k % 3 == 0} for k in range(30)]) is None
    compile_with_matiec(project, tmp_path)
