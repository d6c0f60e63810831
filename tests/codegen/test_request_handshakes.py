"""Request handshakes (docs/SEMANTICS.md): every request pin of a service FB is FALSE at one call
at least between two requests, and under ``handshake: execute`` it is held from the firing until
the FB's done or error rises.

The independent oracle is an FB that detects its request pins' rising edges (an R_TRIG per pin,
as PLCopen FBs and hand-written service FBs do) and counts them: run in the embedded runtime with
the generated program, it must count exactly as many requests as the reference engine fired, on
the contract's examples and on drawn nets. Mutation tests break the emitted separation and the
execute hold the way an emitter bug would, and ``verify`` (random and exhaustive) catches each."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pn2plc.codegen import generate
from pn2plc.codegen.plan import plan_net
from pn2plc.codegen.stand_ins import stand_in_texts
from pn2plc.codegen.standard_fbs import STANDARD_FBS
from pn2plc.equivalence import EmittedEngine, Options, random_rows
from pn2plc.errors import ModelError, Pn2plcError
from pn2plc.io.yaml_net import parse_net_yaml
from pn2plc.model.handshakes import EXECUTE, STANDARD_FB_TYPES, request_pins
from pn2plc.semantics import ReferenceEngine, running_inputs
from strategies import nets
from tests.codegen.test_contract_mutations import artefact, verdicts

SEPARATED = """
name: separated
places: [{name: a, marking: 1}, {name: b, marking: 1}, {name: opened}, {name: back}]
transitions:
  - {name: A, pre: {a: 1}, post: {opened: 1}, request: V.OPEN}
  - {name: B, pre: {b: 1}, post: {opened: 1}, request: V.OPEN}
  - {name: OPENED, kind: uncontrollable, pre: {opened: 1}, post: {back: 1}, event: V.OPENED}
  - {name: AGAIN, kind: uncontrollable, pre: {back: 1}, post: {a: 1}, signal: AGAIN}
instances:
  V: {type: VALVE}
"""

AXIS = """
name: axis
places: [{name: idle, marking: 1}, {name: moving}, {name: axis_fault}]
transitions:
  - {name: START_MOVE, pre: {idle: 1}, post: {moving: 1}, request: AX1.Execute}
  - {name: MOVE_DONE, kind: uncontrollable, pre: {moving: 1}, post: {idle: 1}, event: AX1.Done}
  - {name: MOVE_FAILED, kind: uncontrollable, pre: {moving: 1}, post: {axis_fault: 1}, event: AX1.Error}
  - {name: MOVE_ABORTED, kind: uncontrollable, pre: {moving: 1}, post: {idle: 1}, event: AX1.CommandAborted}
  - {name: CLEARED, kind: uncontrollable, pre: {axis_fault: 1}, post: {idle: 1}, signal: CLEAR}
instances:
  AX1: {type: MC_MOVE, Position: 100.0}
fb_types:
  mc_move: {handshake: execute}
"""

FORMS = [("st", "flat"), ("st", "oop"), ("plcopen", "flat"), ("twincat", "flat"), ("s7", "flat")]


# --- the oracle: an FB that counts the rising edges of its request pins ------------------------

def edge_counting_fbs(net) -> dict[str, bytes]:
    """The stand-ins of the net's external FB types, each also counting the rising edges of every
    request pin at its calls (``EDGES_<pin>``); they leave the outputs to the harness."""
    plan = plan_net(net)
    requested = {}
    for inst in plan.instances:
        for pin, _request in inst.requests:
            requested.setdefault(inst.type.upper(), set()).add(pin)
    files = {}
    for name, text in stand_in_texts(plan, "embedded runtime", extends=True).items():
        pins = sorted(requested.get(name.upper(), ()))
        if pins:
            counting = ["VAR"] + [f"    EDGES_{p} : DINT;\n    TRIG_{p} : R_TRIG;" for p in pins] + ["END_VAR"]
            counting += [f"TRIG_{p}(CLK := {p});\nIF TRIG_{p}.Q THEN EDGES_{p} := EDGES_{p} + 1; END_IF;"
                         for p in pins]
            text = text.replace("END_FUNCTION_BLOCK", "\n".join(counting) + "\nEND_FUNCTION_BLOCK")
        files[f"{name}.st"] = (text + "\n").encode()
    return files


def requests_seen_and_fired(net, rows, style="flat"):
    """{pin: (rising edges the FB counted, firings of the pin's drivers in the reference)}."""
    emitted = EmittedEngine(net, Options(target="st", style=style), extra_files=edge_counting_fbs(net))
    reference = ReferenceEngine(net)
    pins = request_pins(net)
    columns = [i for i, t in enumerate(net.transitions) if t.kind == "controllable"]
    fired = {pin.name: 0 for pin in pins}
    for row in rows:
        want, got = reference.scan(row), emitted.scan(row)
        assert (got.marking, got.requests, got.pins) == (want.marking, want.requests, want.pins)
        for pin in pins:
            fired[pin.name] += sum(want.requests[columns.index(t)] for t in pin.drivers)
    plan = emitted.project.plan
    names = {inst.original: inst.name for inst in plan.instances}
    return {pin.name: (emitted.runtime.read(f"{names[pin.instance]}.EDGES_{pin.pin.upper()}"), fired[pin.name])
            for pin in pins}


def test_an_edge_detecting_fb_sees_both_requests_of_one_pin():
    net = parse_net_yaml(SEPARATED)
    rows = [{"V.OPENED": k % 3 == 1, "AGAIN": k % 4 == 2} for k in range(40)]
    counts = requests_seen_and_fired(net, rows)
    seen, fired = counts["V.OPEN"]
    assert fired >= 4 and seen == fired, counts


@pytest.mark.parametrize("style", ["flat", "oop"])
def test_an_execute_command_is_held_until_done_or_error_and_every_command_is_an_edge(style):
    net = parse_net_yaml(AXIS)
    rows = []
    for cycle in range(6):  # done, done the scan after the request, error, then the operator clears
        failed = cycle % 3 == 2
        rows += [{"AX1.Busy": True}] * 3 + [{"AX1.Done": not failed, "AX1.Error": failed}]
        rows += [{"CLEAR": True}, {}] if failed else [{}]
    counts = requests_seen_and_fired(net, rows, style)
    seen, fired = counts["AX1.Execute"]
    assert fired >= 6 and seen == fired, counts
    reference = ReferenceEngine(net)
    pins = [reference.scan(row).pins[0] for row in rows]
    assert pins[:4] == [True, True, True, False]  # held while busy, FALSE in the scan Done rises


@settings(max_examples=25, deadline=None)
@given(net=nets(instances=True, max_places=5, max_transitions=7), seed=st.integers(0, 2**16))
def test_on_drawn_nets_the_fb_counts_every_request(net, seed):
    import random

    pins = request_pins(net)
    if not pins:
        return
    rows = random_rows(net, 60, random.Random(seed), running=running_inputs(net), controls=False)
    for name, (seen, fired) in requests_seen_and_fired(net, rows).items():
        assert seen == fired, f"{name}: the FB saw {seen} requests, the net fired {fired}"


# --- the reference engine ------------------------------------------------------------------------

def test_a_warm_start_keeps_a_waiting_command_and_a_cold_start_forgets_it():
    net = parse_net_yaml(AXIS)
    # kept: the command goes on waiting for Done, no new request; forgotten: m0 and a fresh FB, so the
    # request fires anew in the first scan (its FB saw nothing before)
    for kind, retain, kept in (("warm", "markings", True), ("warm", "none", False), ("cold", "markings", False)):
        engine = ReferenceEngine(net, retain=retain)
        assert engine.scan({}).pins == (True,)
        engine.restart(kind)
        record = engine.scan({})
        assert (record.pins, record.requests) == ((True,), (not kept,)), (kind, retain)


def test_a_reset_clears_a_waiting_command_when_allowed_and_is_refused_while_it_waits():
    net = parse_net_yaml(AXIS)
    refused = ReferenceEngine(net)
    refused.scan({})
    record = refused.scan({"RESET": True})
    assert record.reset_refused and record.pins == (True,)
    taken = ReferenceEngine(net, reset_while_running=True)
    taken.scan({})
    record = taken.scan({"RESET": True})
    # m0 again; the pin was TRUE at the call before the RESET, so the request m0 enables waits a scan
    assert not record.reset_refused and record.marking == (1, 0, 0)
    assert record.requests == (False,) and record.pins == (False,)
    assert taken.scan({"RESET": True}).requests == (True,)


def test_busy_replaces_nservices_as_the_running_flag():
    net = parse_net_yaml(AXIS.replace("{handshake: execute}", "{handshake: execute, busy: InMotion}"))
    assert running_inputs(net) == ["AX1.InMotion"]
    engine = ReferenceEngine(net)
    engine.scan({})
    for _ in range(2):
        engine.scan({"AX1.Done": True})  # the command ends; then no longer waiting
    engine.scan({})
    assert engine.scan({"RESET": True, "AX1.InMotion": True}).reset_refused


def test_the_standard_fb_names_are_one_list():
    assert STANDARD_FB_TYPES == set(STANDARD_FBS)


# --- generated code in every form -----------------------------------------------------------------

@pytest.mark.parametrize("target, style", FORMS)
def test_every_form_keeps_the_handshakes(target, style):
    from pn2plc.equivalence import verify_random

    for text in (SEPARATED, AXIS):
        net = parse_net_yaml(text)
        result = verify_random(net, Options(target=target, style=style), runs=6, scans=150, seed=3)
        assert result.passed, result.divergence.describe(net)


def test_the_header_states_the_handshake_and_mapping_json_names_the_pins():
    project = generate(parse_net_yaml(AXIS), target="st", style="flat")
    text = project.files[project.mapping["file"]].decode()
    assert "VAR_INPUT Execute : BOOL - request, handshake execute: TRUE from its transition's firing until" in text
    assert "VAR_OUTPUT Busy : BOOL - busy: TRUE while a command runs" in text
    assert project.mapping["pins"]["AX1.Execute"] == {
        "instance": "AX1", "pin": "Execute", "last": "PN_REQ_LAST[1]", "waiting": "PN_EXECUTE[1]",
        "drivers": ["START_MOVE"], "releases": ["AX1.Done", "AX1.Error", "AX1.CommandAborted"]}
    assert project.mapping["instances"]["AX1"]["handshake"] == EXECUTE
    assert project.mapping["instances"]["AX1"]["busy"] == "AX1.Busy"
    assert "nservices" not in project.mapping["instances"]["AX1"]


# --- mutations ------------------------------------------------------------------------------------

def merge_back_to_back(text: str) -> str:
    """The pin tests gone from the requests' conditions: a request fires while its pin is still TRUE."""
    return re.sub(r"NOT (\(PN_REQ_LAST\[\d+\][^)]*\)|PN_REQ_LAST\[\d+\]) AND ", "", text)


def drop_the_hold(text: str) -> str:
    """The execute command is never held: the pin is a pulse."""
    return re.sub(r"\n *PN_EXECUTE\[\d+\] := TRUE;", "", text)


@pytest.mark.parametrize("target, style", [("st", "flat"), ("st", "oop"), ("plcopen", "flat")])
def test_verify_catches_merged_back_to_back_requests_and_a_dropped_hold(target, style, tmp_path):
    options = Options(target=target, style=style)
    for text, name, mutate in ((SEPARATED, "merged", merge_back_to_back), (AXIS, "merged", merge_back_to_back),
                               (AXIS, "unheld", drop_the_hold)):
        net = parse_net_yaml(text)
        folder = tmp_path / f"{net.name}-intact"
        if not folder.exists():
            randomly, exhaustively = verdicts(net, options, artefact(net, options, folder))
            assert randomly.passed and exhaustively.passed and exhaustively.complete, (randomly, exhaustively)
        randomly, exhaustively = verdicts(net, options, artefact(net, options, tmp_path / f"{net.name}-{name}", mutate))
        assert not randomly.passed, f"random verify missed the {name} requests of {net.name}"
        assert not exhaustively.passed, f"exhaustive verify missed the {name} requests of {net.name}"


def test_an_edge_detecting_fb_misses_a_request_of_the_merged_program(tmp_path):
    net = parse_net_yaml(SEPARATED)
    folder = artefact(net, Options(target="st", style="flat"), tmp_path / "merged", merge_back_to_back)
    emitted = EmittedEngine(net, Options(target="st", style="flat"), artefact=folder,
                            extra_files=edge_counting_fbs(net))
    fired = 0
    for k in range(12):
        fired += sum(emitted.scan({"V.OPENED": k == 3, "AGAIN": k == 5}).requests)
    assert fired >= 2 and emitted.runtime.read("V.EDGES_OPEN") < fired


# --- what the net file may say -----------------------------------------------------------------------

@pytest.mark.parametrize("change, message", [
    (("{handshake: execute}", "{handshake: exec}"), "unknown value 'exec'"),
    (("mc_move:", "mc_mov:"), "no instance has the FB type 'mc_mov'"),
    (("mc_move: {handshake: execute}", "mc_move: {handshake: execute, done: Finished}"),
     "no rising transition listens to it: add one with event: AX1.Finished"),
    (("  - {name: MOVE_FAILED", "  - {name: MOVE_FAILED, edge: level"), "no rising transition listens to it: "
                                                                        "add one with event: AX1.Error"),
    (("{handshake: execute}", "{handshake: execute, error: Done}"), "done and error name the same output"),
    (("{handshake: execute}", "{handshake: pulse, done: Done}"), "'done' is an output that ends a command"),
    (("{handshake: execute}", "{handshake: execute, busy: 'in motion'}"), "busy must name a BOOL output of the FB or none"),
    (("request: AX1.Execute}", "request: [AX1.Execute, AX1.Abort]}"), "a command FB takes its commands on one input"),
    (("AX1: {type: MC_MOVE, Position: 100.0}", "AX1: {type: MC_MOVE, Position: 100.0}\n  T1: {type: TON, handshake: pulse}"),
     "a standard FB (TON) takes no handshake"),
    (("AX1: {type: MC_MOVE, Position: 100.0}", "AX1: {type: MC_MOVE, Position: 100.0}\n  AX2: {type: MC_MOVE}"),
     "handshake: execute, but no request drives this instance"),
    (("  mc_move: {handshake: execute}", "  mc_move: {handshake: execute}\n  ton: {handshake: pulse}"),
     "fb_types 'ton': a standard FB (ton) takes no handshake"),
    (("{handshake: execute}", "{handshake: execute, done: none}"), "done cannot be none"),
    (("{handshake: execute}", "{handshake: execute, busy: NSERVICES}"), "busy must name a BOOL output"),
    (("{handshake: execute}", "{handshake: execute, busy: Done}"), "done and busy name the same output Done"),
    (("{handshake: execute}", "{handshake: execute, done: Execute}"), "done names Execute, a request input of AX1"),
    (("  - {name: MOVE_ABORTED", "  - {name: MOVE_ABORTED, edge: level"),
     "add one with event: AX1.CommandAborted (a command aborted by another one"),
])
def test_a_bad_handshake_is_a_located_error(change, message, tmp_path):
    old, new = change
    assert old in AXIS
    path = tmp_path / "axis.yaml"
    path.write_text(AXIS.replace(old, new, 1), encoding="utf-8")
    from pn2plc.io import load_net

    with pytest.raises(Pn2plcError) as error:
        generate(load_net(str(path)), target="st")
    text = str(error.value)
    assert message in text and str(path) in text and re.search(r":\d+:\d+:", text), text


def test_the_cli_refuses_a_bad_handshake_with_exit_2_and_writes_nothing(tmp_path):
    import subprocess
    import sys

    path = tmp_path / "axis.yaml"
    path.write_text(AXIS.replace("{handshake: execute}", "{handshake: execute, error: Done}"), encoding="utf-8")
    out = tmp_path / "out"
    done = subprocess.run([sys.executable, "-m", "pn2plc", "generate", str(path), "-o", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr and "done and error" in done.stderr
    assert not out.exists()


def test_check_lists_the_request_pins_with_their_handshakes(tmp_path):
    import subprocess
    import sys

    path = tmp_path / "axis.yaml"
    path.write_text(AXIS, encoding="utf-8")
    done = subprocess.run([sys.executable, "-m", "pn2plc", "check", str(path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "request pin  AX1.Execute: handshake execute, held until AX1.Done, AX1.Error or AX1.CommandAborted " \
           "rises (requested by START_MOVE)" in done.stdout


def test_a_shipped_fb_type_takes_the_handshake_keys_and_its_pins_are_checked(tmp_path):
    from pn2plc.io import load_net

    silos = (Path(__file__).resolve().parents[2] / "examples" / "silos" / "net.yaml").read_text(encoding="utf-8")
    path = tmp_path / "net.yaml"
    path.write_text(silos + "fb_types:\n  FILLING: {handshake: pulse}\n", encoding="utf-8")
    assert {pin.handshake for pin in request_pins(load_net(str(path)))} == {"pulse"}
    path.write_text(silos + "fb_types:\n  FILLING: {busy: Busy}\n", encoding="utf-8")
    with pytest.raises(Pn2plcError, match=r"busy 'Busy': the shipped FB type FILLING has no output 'Busy'"):
        generate(load_net(str(path)), target="st")


def test_an_instance_key_wins_over_its_fb_type():
    net = parse_net_yaml(AXIS.replace("AX1: {type: MC_MOVE, Position: 100.0}",
                                      "AX1: {type: MC_MOVE, Position: 100.0, handshake: pulse}"))
    assert [pin.handshake for pin in request_pins(net)] == ["pulse"]
    assert net.instances["AX1"]["handshake"] == "pulse"
    with pytest.raises(ModelError):
        request_pins(parse_net_yaml(AXIS.replace("  - {name: MOVE_FAILED", "  - {name: MOVE_FAILED, edge: level")))



# --- a PLCopen-like command FB in closed loop ------------------------------------------------------

PLCOPEN_MOVE = b"""FUNCTION_BLOCK MC_MOVE
VAR_INPUT
    Execute : BOOL;
    POSITION : LREAL;
    STOP_NOW : BOOL; (* the test's stop: aborts the running command *)
END_VAR
VAR_OUTPUT
    Done : BOOL;
    Busy : BOOL;
    Error : BOOL;
    CommandAborted : BOOL;
    STARTED : DINT; (* commands taken: rising edges of Execute *)
END_VAR
VAR
    LastExecute : BOOL;
    Left : DINT;
END_VAR
(* PLCopen: a rising Execute starts a command; Done, Error and CommandAborted stay TRUE while
   Execute is TRUE and are cleared when it falls *)
IF Execute AND NOT LastExecute THEN
    STARTED := STARTED + 1;
    Busy := TRUE;
    Done := FALSE;
    Error := FALSE;
    CommandAborted := FALSE;
    Left := 3;
ELSIF NOT Execute THEN
    Done := FALSE;
    Error := FALSE;
    CommandAborted := FALSE;
END_IF;
IF Busy THEN
    IF STOP_NOW THEN
        Busy := FALSE;
        CommandAborted := TRUE;
    ELSE
        Left := Left - 1;
        IF Left <= 0 THEN
            Busy := FALSE;
            Done := TRUE;
        END_IF;
    END_IF;
END_IF;
LastExecute := Execute;
END_FUNCTION_BLOCK
"""


class Axis:
    """The generated axis program with the PLCopen-like FB, in the embedded runtime."""

    def __init__(self, style: str):
        from tests.codegen.codegen_harness import load_generated

        self.project = generate(parse_net_yaml(AXIS), target="st", style=style)
        self.rt = load_generated(self.project, {"MC_MOVE.st": PLCOPEN_MOVE})
        self.mapping = self.project.mapping
        self.requests = 0

    def scan(self, **inputs):
        self.rt.scan(inputs)
        self.requests += bool(self.rt.read(self.mapping["transitions"]["START_MOVE"]["request"]))

    def marking(self) -> tuple:
        return tuple(self.rt.read(self.mapping["places"][p]["marking"]) for p in ("idle", "moving", "axis_fault"))


@pytest.mark.parametrize("style", ["flat", "oop"])
def test_a_plcopen_fb_takes_every_command_and_an_aborted_one_ends_it(style):
    axis = Axis(style)
    for _ in range(30):
        axis.scan()
    assert axis.requests >= 5 and axis.rt.read("AX1.STARTED") == axis.requests
    while not axis.rt.read("AX1.Busy"):
        axis.scan()
    axis.rt.write("AX1.STOP_NOW", True)  # a stop aborts the move: neither Done nor Error
    axis.scan()
    axis.rt.write("AX1.STOP_NOW", False)
    started = axis.rt.read("AX1.STARTED")
    for _ in range(10):
        axis.scan()
    assert axis.rt.read("AX1.STARTED") > started and axis.rt.read("FAULT_COUNT") == 0


@pytest.mark.parametrize("style", ["flat", "oop"])
def test_a_move_that_ended_just_before_a_power_cut_completes_after_the_warm_start(style):
    """The FB finished at the last call before the cut: Done is TRUE (held, since Execute is) and
    the program never read it. After the warm start the command still waits; its Done ends it."""
    axis = Axis(style)
    axis.scan()
    while not axis.rt.read("AX1.Done"):
        axis.scan()
    assert axis.marking() == (0, 1, 0)
    axis.rt.restart("warm")
    started = axis.rt.read("AX1.STARTED")
    for _ in range(10):
        axis.scan()
    assert axis.rt.read("AX1.STARTED") > started, "the axis is stuck: its command never ended"
    assert axis.rt.read("FAULT_COUNT") == 0
