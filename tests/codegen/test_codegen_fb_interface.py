"""The contract of external FB types: what the header promises is what the
program uses, and stand-ins built from it run the program."""

import pytest

from pn2plc.codegen import generate
from pn2plc.codegen.fb_interface import external_interfaces, interface_lines, literal_type
from pn2plc.equivalence import external_stubs
from pn2plc.model import PetriNet, Place, Transition
from tests.codegen.codegen_nets import reference_net


def _interfaces(target="codesys"):
    project = generate(reference_net(), target=target, style="flat")
    pointer = "REF_TO" if target == "plcopen" else "POINTER TO"
    return project, {fb.type: fb for fb in external_interfaces(project.plan, pointer)}


def test_pins_types_and_roles_of_the_reference_net():
    _project, fbs = _interfaces()
    assert list(fbs) == ["DRIVE", "AXIS"]
    drive = fbs["DRIVE"]
    assert {n: p.types for n, p in drive.inputs.items()} == {
        "REQ_RUN": ["BOOL"], "PTAXIS": ["POINTER TO AXIS"], "SPEED": ["ANY_INT"]}
    assert {n: p.types for n, p in drive.outputs.items()} == {"RUNOK": ["BOOL"], "NSERVICES": ["INT"]}
    assert drive.inputs["REQ_RUN"].details == ["start"]
    assert drive.inputs["PTAXIS"].details == ["DRV1: AX1"]
    assert drive.outputs["RUNOK"].details == ["finish: rising edge"]
    assert fbs["AXIS"].inputs == {} and fbs["AXIS"].outputs == {}


def test_plcopen_target_uses_ed3_references():
    project, fbs = _interfaces("plcopen")
    assert fbs["DRIVE"].inputs["PTAXIS"].types == ["REF_TO AXIS"]
    xml = next(iter(project.files.values())).decode("utf-8")
    assert "DRV1.PTAXIS := REF(AX1);" in xml and "ADR(" not in xml
    assert 'member="PTAXIS"' not in xml and 'member="SPEED"' in xml  # constants stay initialisers
    assert "PTAXIS : REF_TO AXIS;" in external_stubs(project.plan, "REF_TO")["external_DRIVE.st"].decode()


@pytest.mark.parametrize("target", ["codesys", "plcopen", "st"])
def test_header_states_the_interface_and_how_to_call(target):
    project = generate(reference_net(), target=target, style="flat")
    text = " ".join(b"".join(project.files.values()).decode("utf-8").split())  # header lines are wrapped
    pointer = "REF_TO" if target == "plcopen" else "POINTER TO"
    assert "External FB types: not generated; the project must provide them" in text
    assert "FUNCTION_BLOCK DRIVE (instances DRV1)" in text
    how = "assigned by the program every scan" if target == "plcopen" else "set by the initialiser"
    assert f"VAR_INPUT PTAXIS : {pointer} AXIS - pointer to the bound instance, {how} (DRV1: AX1)" in text
    assert "VAR_OUTPUT NSERVICES : INT - services running: while &gt; 0" in text or \
        "VAR_OUTPUT NSERVICES : INT - services running: while > 0" in text
    assert "once per cycle from exactly one cyclic task" in text


def test_shipped_types_are_not_listed():
    """The st and codesys targets ship the service library: its types are no external ones."""
    net = PetriNet("lib", [Place("a", 1)], [Transition("t", pre={"a": 1})], instances={"S1": {"type": "SILO"}})
    assert "External FB types" not in generate(net, target="st", style="flat").files["LIB_COORDINATION.st"].decode()
    plcopen = generate(net, target="plcopen", style="flat")
    assert [fb.type for fb in external_interfaces(plcopen.plan)] == ["SILO"]


def test_instances_of_different_types_on_one_pin_are_called_out():
    places = [Place("a", 1), Place("b")]
    transitions = [Transition("go1", pre={"a": 1}, post={"b": 1}, request="F1.REQ"),
                   Transition("go2", pre={"b": 1}, post={"a": 1}, request="F2.REQ")]
    net = PetriNet("mix", places, transitions, instances={
        "S1": {"type": "TANK"}, "S2": {"type": "BIG_TANK"},
        "F1": {"type": "FILLER", "silo": "S1"}, "F2": {"type": "FILLER", "silo": "S2"}})
    project = generate(net, target="st", style="flat")
    (filling,) = [fb for fb in external_interfaces(project.plan) if fb.type == "FILLER"]
    pin = filling.inputs["PTSILO"]
    assert pin.types == ["POINTER TO TANK", "POINTER TO BIG_TANK"]
    assert "declare it with a base type they all EXTEND" in pin.text("VAR_INPUT")
    assert all(len(line) <= 110 for line in interface_lines([filling]))


def test_nservices_is_promised_only_when_the_program_reads_it():
    places = [Place("a", 1)]
    net = PetriNet("calls", places, [Transition("t", pre={"a": 1}, post={"a": 1}, request="V.OPEN")],
                   instances={"V": {"type": "VALVE", "call": "always"}})
    project = generate(net, target="st", style="flat")
    (valve,) = external_interfaces(project.plan)
    assert "NSERVICES" not in valve.outputs
    assert "NSERVICES" not in project.files["CALLS_COORDINATION.st"].decode().split("*)", 1)[1]


@pytest.mark.parametrize("text,iec_type", [("TRUE", "BOOL"), ("T#2s", "TIME"), ("-5", "ANY_INT"),
                                           ("1.0E+20", "ANY_REAL"), ("60.0", "ANY_REAL")])
def test_literal_types(text, iec_type):
    assert literal_type(text) == iec_type


def test_fb_outputs_read_as_guards_and_switches_are_promised_and_run():
    """Every FB output the net reads (completion, guard, switch) is in the contract,
    and the stand-ins built from it let the emitted program run like the net."""
    from pn2plc.equivalence import Options, verify_random

    places = [Place("a", 1), Place("b"), Place("mon", 1, kind="monitor", switch="V.ENGAGED", constraint="c")]
    transitions = [Transition("open", pre={"a": 1, "mon": 1}, post={"b": 1}, request="V.OPEN", guard="V.READY"),
                   Transition("opened", kind="uncontrollable", pre={"b": 1}, post={"a": 1, "mon": 1},
                              event="V.OPENOK")]
    net = PetriNet("valves", places, transitions, instances={"V": {"type": "VALVE"}})
    for target in ("st", "plcopen"):
        project = generate(net, target=target, style="flat")
        (valve,) = external_interfaces(project.plan)
        assert {n: p.role.split(":")[0] for n, p in valve.outputs.items()} == {
            "OPENOK": "completion", "READY": "guard", "ENGAGED": "switch", "NSERVICES": "services running"}
        result = verify_random(net, Options(target=target, style="flat"), runs=3, scans=60, seed=1)
        assert result.passed and result.cases == 3 * 60
