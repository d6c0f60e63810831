"""The generated code, executed by the embedded IEC runtime, behaves exactly
like the reference semantics (SEMANTICS.md), scan by scan: markings, request
pulses, FAULT flags and the fault count."""

import random

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from tests.codegen.codegen_harness import compare
from tests.codegen.codegen_nets import hostile_names_net, reference_net
from tests.strategies import nets_with_traces
from pn2plc.codegen import generate

def random_rows(net, scans, seed, p=0.3):
    rnd = random.Random(seed)
    return [{n: rnd.random() < p for n in net.input_names} for _ in range(scans)]


def reference_rows(net, scans=400, seed=7):
    """Random inputs, with the FB completion outputs driven by the harness too."""
    return random_rows(net, scans, seed)


@pytest.mark.parametrize("style,alloc", [("flat", "static"), ("oop", "static"), ("oop", "dynamic")])
def test_hostile_names_net(style, alloc):
    net = hostile_names_net()
    project = generate(net, target="st", style=style, alloc=alloc)
    assert compare(net, project, reference_rows(net)) is None


def test_reference_net_with_inputs_only():
    # the reference net with its FB event replaced by a plain input, so every signal is drivable
    from dataclasses import replace

    from pn2plc.model import PetriNet

    net = reference_net()
    transitions = [replace(t, event=None, signal="RUNOK") if t.event else replace(t, request=None)
                   for t in net.transitions]
    net = PetriNet(net.name, net.places, transitions)
    for style, alloc in (("flat", "static"), ("oop", "static"), ("oop", "dynamic")):
        project = generate(net, target="st", style=style, alloc=alloc)
        assert compare(net, project, reference_rows(net)) is None, style


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces())
def test_random_nets_flat(case):
    net, rows = case
    # bounds from the analysis: bounded nets get INT markings, the others DINT with the guard
    assert compare(net, generate(net, target="st", style="flat", bounds="auto"), rows) is None


@settings(max_examples=45, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces())
def test_random_nets_oop(case):
    net, rows = case
    assert compare(net, generate(net, target="st", style="oop"), rows) is None


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces())
def test_random_nets_oop_dynamic(case):
    net, rows = case
    assert compare(net, generate(net, target="st", style="oop", alloc="dynamic"), rows) is None


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces(instances=True), st.sampled_from([("st", "flat"), ("st", "oop"), ("plcopen", "flat")]))
def test_random_nets_wired_to_external_fbs(case, target_style):
    """Events, guards and switches read from FB outputs, requests driving one or two
    FB inputs, pointer and parameter bindings: the program runs against stand-ins
    built from the interface its header promises, exactly like the net."""
    net, rows = case
    target, style = target_style
    assert compare(net, generate(net, target=target, style=style), rows) is None


@pytest.mark.parametrize("target,style", [("codesys", "oop"), ("codesys", "flat"), ("plcopen", "flat")])
def test_xml_targets_run_the_same(target, style):
    from dataclasses import replace

    from pn2plc.model import PetriNet

    net = reference_net()
    transitions = [replace(t, event=None, signal="RUNOK") if t.event else replace(t, request=None)
                   for t in net.transitions]
    net = PetriNet(net.name, net.places, transitions)
    assert compare(net, generate(net, target=target, style=style), reference_rows(net, 200)) is None


STUBS = {
    # Stand-ins for the plant FBs of the reference net: they count calls and requests and
    # leave their completion output to the test harness.
    "DRIVE.st": b"""FUNCTION_BLOCK DRIVE
VAR_INPUT
    REQ_RUN : BOOL;
    PTAXIS : POINTER TO AXIS;
    SPEED : INT;
END_VAR
VAR_OUTPUT
    RUNOK : BOOL;
    NSERVICES : INT;
    CALLS : DINT;
    REQUESTS : DINT;
END_VAR
CALLS := CALLS + 1;
IF REQ_RUN THEN
    REQUESTS := REQUESTS + 1;
END_IF;
END_FUNCTION_BLOCK
""",
    "AXIS.st": b"""FUNCTION_BLOCK AXIS
VAR_OUTPUT
    POS : INT;
END_VAR
END_FUNCTION_BLOCK
""",
}


@pytest.mark.parametrize("style,alloc", [("flat", "static"), ("oop", "static"), ("oop", "dynamic")])
def test_reference_net_with_fb_bindings(style, alloc):
    from tests.codegen.codegen_harness import load_generated

    net = reference_net()
    project = generate(net, target="st", style=style, alloc=alloc)
    rows = reference_rows(net, 300, seed=3)
    assert compare(net, project, rows, STUBS) is None
    # event-based calls: the drive is called exactly on the scans where start fires and on the scan after
    # each, with the request FALSE (separated requests; NSERVICES stays 0)
    from pn2plc.semantics import simulate

    rt = load_generated(project, STUBS)
    names = {i["original"]: i["name"] for i in project.mapping["inputs"]}
    fired = 0
    for row, rec in zip(rows, simulate(net, rows)):
        rt.write("DRV1.RUNOK", bool(row["DRV1.RUNOK"]))
        rt.scan({names[o]: v for o, v in row.items() if o in names})
        fired += rec.requests[0]
    assert fired > 0
    assert rt.read("DRV1.REQUESTS") == fired
    assert rt.read("DRV1.CALLS") == 2 * fired


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets_with_traces())
def test_random_nets_through_plcopen_xml(case):
    # the XML targets carry the same code: load them as a PLC would and compare
    net, rows = case
    assert compare(net, generate(net, target="codesys", style="oop"), rows) is None
    assert compare(net, generate(net, target="plcopen", style="flat"), rows) is None


def _service_stub(name: str, request: str, done: str, extra: str = "") -> bytes:
    return f"""FUNCTION_BLOCK {name}
VAR_INPUT
    {request} : BOOL;
    PTSILO : POINTER TO SILO;
{extra}END_VAR
VAR_OUTPUT
    {done} : BOOL;
    NSERVICES : INT;
END_VAR
END_FUNCTION_BLOCK
""".encode()


SILO_STUBS = {
    # The silo FBs are not shipped yet: these stand-ins have their interface and leave the
    # completion outputs to the harness (which plays the plant).
    "SILO.st": b"FUNCTION_BLOCK SILO\nVAR_OUTPUT\n    LEVEL : INT;\nEND_VAR\nEND_FUNCTION_BLOCK\n",
    "SILO_WITH_MIXER_AND_HEATER.st": b"FUNCTION_BLOCK SILO_WITH_MIXER_AND_HEATER EXTENDS SILO\n"
                                     b"VAR_OUTPUT\n    TEMP : INT;\nEND_VAR\nEND_FUNCTION_BLOCK\n",
    "FILLING.st": _service_stub("FILLING", "REQ_FILL", "FILLOK"),
    "EMPTYING.st": _service_stub("EMPTYING", "REQ_EMPTY", "EMPTYOK"),
    "HEATING.st": _service_stub("HEATING", "REQ_HEAT", "HEATOK", "    T_HEAT : REAL;\n"),
    "MIXING.st": _service_stub("MIXING", "REQ_MIX", "MIXOK", "    T_MIX : TIME;\n"),
}


@pytest.mark.parametrize("style,alloc", [("flat", "static"), ("oop", "static"), ("oop", "dynamic")])
def test_silo_example_runs_like_the_net(style, alloc):
    from pathlib import Path

    from pn2plc.codegen.bounds import place_bounds
    from pn2plc.io import load_net
    from pn2plc.supervisor import synthesize

    path = Path(__file__).resolve().parents[2] / "examples" / "silos" / "net.yaml"
    net = load_net(str(path))
    if net.constraints and not net.monitor_places:
        net = synthesize(net)
    project = generate(net, target="st", style=style, alloc=alloc, bounds=place_bounds(net))
    assert project.mapping["marking_type"] == "INT"
    for seed in (1, 2, 3):
        assert compare(net, project, random_rows(net, 400, seed, p=0.4), SILO_STUBS) is None


@pytest.mark.parametrize("net_name", ["silos", "cell"])
def test_oop_relinks_after_an_online_change_and_keeps_the_marking(net_name):
    """An online change may move the program's data and leave its pointers stale.
    The static oop program notices (PN_LINKED_AT no longer is where PN_TRANSITIONS
    is) and rebuilds every list; here the lists are wiped and the sentinel cleared
    mid-run, and the program must go on exactly like the net."""
    from pathlib import Path

    from pn2plc.cli.common import supervised
    from pn2plc.equivalence import EmittedEngine
    from pn2plc.io import load_net
    from pn2plc.semantics import ReferenceEngine

    if net_name == "silos":
        net = supervised(load_net(str(Path(__file__).resolve().parents[2] / "examples" / "silos" / "net.yaml")))
    else:
        net = reference_net()
    project = generate(net, target="st", style="oop")
    emitted, reference = EmittedEngine(net, project=project), ReferenceEngine(net, dt_ms=10)
    rows = random_rows(net, 300, seed=3)
    moved = 0
    for k, row in enumerate(rows):
        if k % 50 == 25:  # "online change": stale lists, sentinel says the data moved
            rt = emitted.runtime
            for p in range(1, len(net.places) + 1):
                rt.write(f"PN_PLACES[{p}].CONSUMERS", None)
            for t in range(1, len(net.transitions) + 1):
                rt.write(f"PN_TRANSITIONS[{t}].INPUTS", None)
                rt.write(f"PN_TRANSITIONS[{t}].CHANGES", None)
            rt.write("PN_LINKED_AT", None)
            if net_name == "cell":  # an FB's pointer binding, stale too
                bound = rt.read("DRV1.PTAXIS")
                rt.write("DRV1.PTAXIS", None)
            moved += 1
        want, got = reference.scan(row), emitted.scan(row)
        if net_name == "cell" and k % 50 == 25:
            assert rt.read("DRV1.PTAXIS") == bound is not None
        assert (got.marking, got.requests, got.faults, got.fault_count) == \
            (want.marking, want.requests, want.faults, want.fault_count), f"scan {k}"
    assert moved == 6 and any(m for m in want.marking)
