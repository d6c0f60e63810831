"""Instance bindings written as VAR_IN_OUT (a target's ``bindings = "in_out"``): the FB that binds
an instance gets it as a VAR_IN_OUT, and every call of that FB passes it (IEC 61131-3 requires a
VAR_IN_OUT at every call). The emitted file is read back by a parser of this test's own, and the
embedded runtime runs the in_out form trace-identical with the reference engine."""

from __future__ import annotations

import re
from contextlib import contextmanager
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

from tests.codegen.codegen_harness import compare
from tests.codegen.codegen_nets import continuing
from strategies import nets_with_traces

from pn2plc.cli.common import supervised
from pn2plc.codegen import generate
from pn2plc.codegen.fb_pins import in_out_pin
from pn2plc.codegen.targets import base
from pn2plc.codegen.targets.iec import Iec
from pn2plc.codegen.targets.plcopen import Plcopen
from pn2plc.equivalence import Options, external_stubs, verify_exhaustive, verify_random
from pn2plc.errors import ModelError
from pn2plc.io import load_net

ROOT = Path(__file__).resolve().parents[2]
SILOS = ROOT / "examples" / "silos" / "net.yaml"
IN_OUT = "iec-in-out"


class IecInOut(Iec):
    """The iec dialect with in_out bindings: ed. 2, no EXTENDS, ed. 2 stand-ins in the file."""

    name = IN_OUT
    bindings = "in_out"


@contextmanager
def registered(target):
    """``target`` a choice of every command for the duration (the registry as it was afterwards)."""
    base._REGISTRY[target.name] = target
    try:
        yield target.name
    finally:
        del base._REGISTRY[target.name]


@pytest.fixture
def in_out_target(monkeypatch):
    monkeypatch.setitem(base._REGISTRY, IN_OUT, IecInOut)
    return IN_OUT


SERVICES = {"FILLING": "FILL_SVC", "EMPTYING": "EMPTY_SVC", "HEATING": "HEAT_SVC", "MIXING": "MIX_SVC"}


def one_silo_type(tmp_path, silo_type: str = "SILO"):
    """The supervised silo net with all four silos of one FB type (ed. 2 has no common base type), its
    service FB types renamed (the shipped library's FILLING works on SILO, HEATING on the silo with
    heater: a net binding them otherwise is refused before any target)."""
    text = SILOS.read_text().replace("{type: SILO_WITH_MIXER_AND_HEATER}", f"{{type: {silo_type}}}")
    text = text.replace("{type: SILO}", f"{{type: {silo_type}}}")
    for old, new in SERVICES.items():
        text = text.replace(f"type: {old},", f"type: {new},")
    path = tmp_path / "net.yaml"
    path.write_text(text)
    return supervised(load_net(str(path)))


# --- a reader of the emitted file, independent of pn2plc's own parser ----------------------------

POU = re.compile(r"^(FUNCTION_BLOCK|PROGRAM) (\w+)\n(.*?)^END_\1", re.M | re.S)
SECTION = re.compile(r"^(VAR_INPUT|VAR_OUTPUT|VAR_IN_OUT|VAR)(?: RETAIN)?\n(.*?)^END_VAR", re.M | re.S)
DECLARATION = re.compile(r"^\s*(\w+) : (\w+)\b", re.M)
CALL = re.compile(r"^\s*(\w+)\((.*)\);\s*$", re.M)


def read_back(text: str) -> dict:
    """{pou: {"sections": {section: {name: type}}, "calls": [(callee, {pin: value})]}}."""
    pous = {}
    for kind, name, body in POU.findall(text):
        sections = {}
        for section, lines in SECTION.findall(body):
            sections.setdefault(section, {}).update(dict(DECLARATION.findall(lines)))
        calls = [(callee, dict(arg.split(" := ", 1) for arg in re.split(r", (?=\w+ := )", args)) if args else {})
                 for callee, args in CALL.findall(body)]
        pous[name] = {"kind": kind, "sections": sections, "calls": calls}
    return pous


def missing_in_outs(text: str) -> list:
    """(caller, instance, pin) for every call of an FB instance that does not pass one of the FB
    type's VAR_IN_OUT pins: IEC 61131-3 requires each at every call."""
    pous = read_back(text)
    missing = []
    for caller, pou in pous.items():
        instances = pou["sections"].get("VAR", {})
        for callee, args in pou["calls"]:
            fb_type = instances.get(callee)
            if fb_type not in pous:
                continue
            for pin in pous[fb_type]["sections"].get("VAR_IN_OUT", {}):
                if pin not in args:
                    missing.append((caller, callee, pin))
    return missing


def called_without_its_binding(net) -> bool:
    """Whether the program calls an instance whose FB type another instance binds to an instance,
    without that binding: its call could not pass the VAR_IN_OUT."""
    specs = net.instances or {}
    requested = set()
    for t in net.transitions:
        listed = [t.request] if isinstance(t.request, str) else list(t.request or ())
        requested |= {path.split(".")[0] for path in listed}
    keys = {}  # FB type -> binding keys
    for spec in specs.values():
        keys.setdefault(spec["type"].upper(), set()).update(
            k for k, v in spec.items() if k not in ("type", "call") and isinstance(v, str) and v in specs)
    for name, spec in specs.items():
        called = spec["call"] != "never" if "call" in spec else name in requested
        if called and not keys[spec["type"].upper()] <= set(spec):
            return True
    return False


# --- the name rule --------------------------------------------------------------------------------

def test_the_in_out_pin_is_the_key_in_upper_case_unless_a_type_has_that_name():
    assert in_out_pin("silo", frozenset({"FILLING"})) == "SILO"
    assert in_out_pin("silo", frozenset({"SILO", "FILLING"})) == "SILO_IO"
    assert in_out_pin("Silo", frozenset({"SILO", "SILO_IO"})) == "SILO_IO_IO"


# --- the emitted code -------------------------------------------------------------------------------

def test_every_call_of_a_binding_fb_passes_its_bound_instance(in_out_target, tmp_path):
    net = one_silo_type(tmp_path)
    project = generate(net, target=in_out_target, style="flat")
    (_name, data), = project.files.items()
    text = data.decode()
    pous = read_back(text)
    program = pous[project.plan.program]
    # the contract and the stand-in: VAR_IN_OUT SILO_IO : SILO (SILO names the FB type, so _IO)
    for fb_type in SERVICES.values():
        assert pous[fb_type]["sections"]["VAR_IN_OUT"] == {"SILO_IO": "SILO"}, fb_type
        assert "SILO_IO" not in pous[fb_type]["sections"].get("VAR_INPUT", {})
    assert "VAR_IN_OUT SILO_IO : SILO - the bound instance, passed by the program at every call" in text
    # no pointer, no initialiser, no assignment of the binding
    assert "REF(" not in text and "PTSILO" not in text and "SILO_IO :=" not in text.split("END_VAR")[0]
    expected = {original: spec["silo"] for original, spec in net.instances.items() if "silo" in spec}
    called = {callee: args for callee, args in program["calls"] if callee in expected}
    assert set(called) == set(expected)  # every binding FB is called (each has a request)
    for callee, args in program["calls"]:
        if callee in expected:
            assert args["SILO_IO"] == expected[callee], callee
    assert missing_in_outs(text) == []
    # the bound type is declared before the FB types that take it (matiec reads declarations in order)
    assert text.index("FUNCTION_BLOCK SILO\n") < min(text.index(f"FUNCTION_BLOCK {t}\n") for t in SERVICES.values())
    # the calls the scan writer makes while a service runs (NSERVICES > 0) are these calls
    assert re.search(r"IF REQ_FIL1 OR PN_REQ_LAST\[1\] OR \(FIL1\.NSERVICES > 0\) THEN\n(.*\n)*?\s*"
                     r"FIL1\(REQ_FILL := PN_REQ_LAST\[1\], SILO_IO := S1\);", text)


def test_the_reader_finds_a_call_that_omits_the_in_out_argument(in_out_target, tmp_path):
    """The check above can fail: one call site without its VAR_IN_OUT argument is found."""
    project = generate(one_silo_type(tmp_path), target=in_out_target, style="flat")
    (_name, data), = project.files.items()
    text = data.decode()
    call = re.search(r"EMP4\(REQ_EMPTY := PN_REQ_LAST\[\d+\], SILO_IO := S4\);", text).group(0)
    mutant = text.replace(call, call.replace(", SILO_IO := S4", ""), 1)
    assert mutant != text
    assert missing_in_outs(mutant) == [(project.plan.program, "EMP4", "SILO_IO")]


def test_a_pin_bound_to_instances_of_two_types_gets_an_fb_type_per_bound_type_without_extends(in_out_target):
    """The silo net binds FILLING's silo to S1 (SILO) and to S2 (SILO_WITH_MIXER_AND_HEATER): one
    VAR_IN_OUT cannot take both in ed. 2, so FIL2..FIL4 are FILLING_SILO_WITH_MIXER_AND_HEATERs, whose
    ed. 2 stand-in in the file takes that type (see test_codegen_bound_type_variants.py)."""
    net = supervised(load_net(str(SILOS)))
    project = generate(net, target=in_out_target, style="flat")
    (_name, data), = project.files.items()
    pous = read_back(data.decode())
    assert pous["FILLING"]["sections"]["VAR_IN_OUT"] == {"SILO_IO": "SILO"}
    assert pous["FILLING_SILO_WITH_MIXER_AND_HEATER"]["sections"]["VAR_IN_OUT"] == {
        "SILO_IO": "SILO_WITH_MIXER_AND_HEATER"}
    declared = pous[project.plan.program]["sections"]["VAR"]
    assert declared["FIL1"] == "FILLING" and declared["FIL2"] == "FILLING_SILO_WITH_MIXER_AND_HEATER"
    assert missing_in_outs(data.decode()) == []


def test_the_pointer_targets_keep_their_pointer_pins():
    net = supervised(load_net(str(SILOS)))
    plcopen = generate(net, target="plcopen", style="flat")
    assert all(not inst.in_outs for inst in plcopen.plan.instances)
    assert b"FIL1.PTSILO := REF(S1);" in next(iter(plcopen.files.values()))


def test_the_iec_target_refuses_a_binding_naming_the_instance():
    net = supervised(load_net(str(SILOS)))
    with pytest.raises(ModelError, match=r"cannot bind pointer pin PTSILO of instance FIL1 to S1: .*VAR_IN_OUT") as caught:
        generate(net, target="iec", style="flat")
    assert caught.value.element == "instance 'FIL1'"


# --- the embedded runtime runs the in_out form as the reference engine -------------------------------

def test_the_in_out_form_runs_in_the_embedded_runtime_as_the_reference(in_out_target, tmp_path):
    net = continuing(one_silo_type(tmp_path, "TANK"))  # pin SILO: no type has that name here
    options = Options(target=in_out_target, style="flat")
    result = verify_random(net, options, runs=4, seed=3)
    assert result.passed, result.divergence.describe(net)
    assert result.fired == set(range(len(net.transitions)))
    result = verify_exhaustive(net, options, max_cases=4096)
    assert result.passed, result.divergence.describe(net)


def test_generate_locates_the_refusal_on_the_instance_and_writes_nothing(in_out_target, tmp_path, capsys):
    """An instance the program calls without the binding its FB type has (the VALVE net below)."""
    from pn2plc.cli import main

    path = tmp_path / "valves.yaml"
    path.write_text("name: valves\nplaces:\n  - {name: idle, marking: 1}\n  - {name: open}\ntransitions:\n"
                    "  - {name: OPEN, pre: {idle: 1}, post: {open: 1}, request: V1.REQ}\n"
                    "  - {name: DONE, kind: uncontrollable, event: V1.OK, pre: {open: 1}, post: {idle: 1}}\n"
                    "instances:\n  T1: {type: TANK}\n  V1: {type: VALVE, tank: T1}\n  V2: {type: VALVE, call: always}\n")
    out = tmp_path / "out"
    assert main(["generate", str(path), "--target", in_out_target, "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"pn2plc: {path}:") and "instance 'V2': VALVE has the VAR_IN_OUT TANK_IO" in err
    assert len(err.splitlines()) == 1 and not out.exists()


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces(instances=True))
def test_random_nets_with_in_out_bindings_run_as_the_reference(case):
    """Random nets wired to external FBs (a VALVE or PUMP bound to TANK1, parameters, requests,
    events from FB outputs): in the in_out form every call passes the tank, and the program runs
    against the ed. 2 stand-ins exactly like the net."""
    net, rows = case
    with registered(IecInOut):
        try:
            project = generate(net, target=IN_OUT, style="flat")
        except ModelError as error:
            assert "which every call must pass" in error.message and called_without_its_binding(net), error
            return
        assert not called_without_its_binding(net)
        (_name, data), = project.files.items()
        assert "REF(" not in data.decode() and missing_in_outs(data.decode()) == []
        assert compare(net, project, rows) is None


def test_an_instance_called_without_the_binding_its_type_has_is_refused(in_out_target, tmp_path):
    """FB type VALVE has the VAR_IN_OUT TANK_IO (V1 binds it): V2, also a VALVE and called every scan,
    would have to pass one."""
    path = tmp_path / "valves.yaml"
    path.write_text("""name: valves
places:
  - {name: idle, marking: 1}
  - {name: open}
transitions:
  - {name: OPEN, pre: {idle: 1}, post: {open: 1}, request: V1.REQ}
  - {name: DONE, kind: uncontrollable, event: V1.OK, pre: {open: 1}, post: {idle: 1}}
instances:
  T1: {type: TANK}
  V1: {type: VALVE, tank: T1}
  V2: {type: VALVE, call: always}
""")
    net = load_net(str(path))
    with pytest.raises(ModelError, match=r"VALVE has the VAR_IN_OUT TANK_IO \('tank: T1' of V1\), which every call "
                                         r"must pass, and the program calls V2 \(call: always\)") as caught:
        generate(net, target=in_out_target, style="flat")
    assert caught.value.element == "instance 'V2'"
    assert called_without_its_binding(net)
    path.write_text(path.read_text().replace("call: always", "call: never"))
    net = load_net(str(path))
    assert not called_without_its_binding(net)
    (_name, data), = generate(net, target=in_out_target, style="flat").files.items()
    assert "V1(REQ := PN_REQ_LAST[1], TANK_IO := T1);" in data.decode() and "V2(" not in data.decode()



class ExtendsInOut(Plcopen):
    """A dialect with EXTENDS and in_out bindings: a derived instance passes for its base."""

    name = "extends-in-out"
    oop = True
    bindings = "in_out"


def test_with_extends_a_pin_takes_instances_of_a_base_and_a_derived_type():
    """The silo net as it is: FILLING's VAR_IN_OUT SILO_IO is a SILO; the stand-in
    SILO_WITH_MIXER_AND_HEATER EXTENDS SILO, and the embedded runtime runs it as the reference."""
    net = continuing(supervised(load_net(str(SILOS))))
    with registered(ExtendsInOut) as name:
        project = generate(net, target=name, style="flat")
        text = " ".join(next(iter(project.files.values())).decode().split())  # the header, lines joined
        assert "VAR_IN_OUT SILO_IO : SILO or SILO_WITH_MIXER_AND_HEATER" in text
        assert "declare it with a base type they all EXTEND" in text
        stubs = {n: t.decode() for n, t in external_stubs(project.plan).items()}
        assert "FUNCTION_BLOCK SILO_WITH_MIXER_AND_HEATER EXTENDS SILO" in stubs["external_SILO_WITH_MIXER_AND_HEATER.st"]
        assert "VAR_IN_OUT\n    SILO_IO : SILO;" in stubs["external_FILLING.st"]
        result = verify_random(net, Options(target=name, style="flat"), runs=3, seed=1)
        assert result.passed, result.divergence.describe(net)
        assert result.fired == set(range(len(net.transitions)))


def test_a_shipped_fb_with_a_pointer_pin_is_refused_on_an_in_out_target():
    """The st target ships the service library, whose FILLING takes its silo through POINTER TO:
    with in_out bindings it could not be called with the silo, so it is refused, not miswritten."""
    from pn2plc.codegen.targets.st import St

    class StInOut(St):
        name = "st-in-out"
        bindings = "in_out"

    net = supervised(load_net(str(SILOS)))
    with registered(StInOut) as name, pytest.raises(ModelError, match=r"'silo: S1': the shipped FB type FILLING "
                                                                      r"takes the bound instance through a pointer"):
        generate(net, target=name, style="flat")
