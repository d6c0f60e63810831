"""The emitted code keeps the scan contract's rules for a real machine (docs/SEMANTICS.md): the
first-scan rule, ENABLE, RESET (refused while a service runs), ACK and latched faults, the
on_fault policy, one event for several listeners, warm and cold starts per --retain.

Every form (target and style) runs in the embedded runtime from its own files and is checked
scan by scan against the reference engine; the scripted runs also check the figures the
contract's examples give, so a rule both engines got wrong the same way fails too."""

from __future__ import annotations

import random
import re

import pytest

from pn2plc.codegen import generate
from pn2plc.errors import Pn2plcError
from pn2plc.model import PetriNet, Place, Transition
from pn2plc.st import load_project
from tests.codegen.contract_program import FORMS, RESTART, Program, run_both


def spindle_net(on_fault: str = "hold") -> PetriNet:
    """One spindle reports DONE for drilling and for tapping (two rising listeners of SP.DONE);
    the spindle FB reports its running services (NSERVICES); a timed return closes the loop."""
    places = [Place("idle", 1), Place("drilling"), Place("drilled"), Place("tapping"), Place("done")]
    transitions = [
        Transition("drill", pre={"idle": 1}, post={"drilling": 1}, request="SP.DRILL"),
        Transition("drilled_ok", kind="uncontrollable", pre={"drilling": 1}, post={"drilled": 1}, event="SP.DONE"),
        Transition("tapped_ok", kind="uncontrollable", pre={"tapping": 1}, post={"done": 1}, event="SP.DONE"),
        Transition("tap", pre={"drilled": 1}, post={"tapping": 1}, request="SP.TAP", guard="G"),
        Transition("back", kind="timed", delay_ms=30, pre={"done": 1}, post={"idle": 1}),
        Transition("refill", kind="uncontrollable", edge="level", signal="L", pre={"done": 1}, post={"idle": 1}),
    ]
    return PetriNet("spindle", places, transitions, instances={"SP": {"type": "SPINDLE"}}, on_fault=on_fault)


def chain_net() -> PetriNet:
    """SEMANTICS.md's restart example: p0 -> t0 -> p1 -> t1 -> p2, t0 rising on A, t1 on B."""
    return PetriNet("chain", [Place("p0", 1), Place("p1"), Place("p2")],
                    [Transition("t0", kind="uncontrollable", pre={"p0": 1}, post={"p1": 1}, signal="A"),
                     Transition("t1", kind="uncontrollable", pre={"p1": 1}, post={"p2": 1}, signal="B")])


# --- the contract's examples, in every form ---------------------------------------------------------

@pytest.mark.parametrize("target, style", FORMS)
def test_the_first_scan_sees_no_edge_and_a_warm_start_resumes_the_retained_marking(target, style):
    rows = [{"A": 0, "B": 0}, {"A": 1, "B": 0}, {RESTART: "warm", "A": 1, "B": 1}, {"A": 1, "B": 0},
            {"A": 1, "B": 1}]
    states = run_both(chain_net(), rows, target, style)
    assert [s["marking"] for s in states] == [(1, 0, 0), (0, 1, 0), (0, 1, 0), (0, 1, 0), (0, 0, 1)]
    assert all(s["fault_count"] == 0 for s in states)  # A and B, TRUE across the restart, are no events
    # a signal already TRUE when the program starts is no event (no FAULT of t1 either)
    states = run_both(chain_net(), [{"A": 1, "B": 1}, {"A": 0, "B": 0}, {"A": 1, "B": 0}], target, style)
    assert [s["marking"] for s in states] == [(1, 0, 0), (1, 0, 0), (0, 1, 0)]
    assert states[0]["faults"] == (False, False) and states[-1]["fault_count"] == 0


@pytest.mark.parametrize("retain", ["none", "markings", "all"])
@pytest.mark.parametrize("target, style", [("st", "flat"), ("st", "oop"), ("s7", "flat")])
def test_what_a_warm_start_keeps_is_what_retain_says(target, style, retain):
    rows = [{"A": 0}, {"A": 1}, {"A": 0}, {"A": 1},  # t0 fires; the second edge of A finds p0 empty: FAULT
            {RESTART: "warm", "A": 1}, {"A": 0}, {RESTART: "cold"}]
    states = run_both(chain_net(), rows, target, style, retain=retain)
    assert states[3]["latched"] == (True, False) and states[3]["fault_count"] == 1
    after = states[4]
    assert after["marking"] == ((1, 0, 0) if retain == "none" else (0, 1, 0))
    assert (after["latched"], after["fault_count"]) == (((True, False), 1) if retain == "all" else ((False, False), 0))
    assert after["fault_active"] is (retain == "all")
    assert states[6]["marking"] == (1, 0, 0) and states[6]["fault_count"] == 0  # a cold start keeps nothing


@pytest.mark.parametrize("target, style", FORMS)
def test_one_output_heard_by_two_transitions_is_one_event(target, style):
    net = spindle_net()
    rows = [{"SP.DONE": 1},                   # 0: drill fires; DONE already TRUE: no event
            {"SP.DONE": 0},                   # 1
            {"SP.DONE": 1},                   # 2: drilled_ok takes the edge, tapped_ok does not fault
            {"SP.DONE": 0, "G": 1},           # 3: tap
            {"SP.DONE": 1},                   # 4: tapped_ok takes it (drilled_ok is not enabled): no fault
            {}, {}, {}, {},                   # 5..8: the timed return, drill again
            {"SP.DONE": 0}, {"SP.DONE": 1}]   # 10: drilled_ok
    states = run_both(net, rows, target, style)
    assert [s["marking"] for s in states[:5]] == [(0, 1, 0, 0, 0), (0, 1, 0, 0, 0), (0, 0, 1, 0, 0),
                                                  (0, 0, 0, 1, 0), (0, 0, 0, 0, 1)]
    assert all(s["fault_count"] == 0 and not any(s["faults"]) for s in states)
    # neither listener enabled: the FAULT of both, latched, counted once
    states = run_both(net, [{"SP.DONE": 0}, {"SP.DONE": 1}, {}, {"SP.DONE": 0}, {"SP.DONE": 1}], target, style)
    # scan 1 drilled_ok; scan 4 the edge finds drilling and tapping empty (drilled holds the token)
    assert states[4]["faults"] == (True, True, False) and states[4]["fault_count"] == 1
    assert states[4]["latched"] == (True, True, False) and states[4]["fault_active"] is True


@pytest.mark.parametrize("target, style", FORMS)
def test_hold_stops_the_requests_until_ack_and_continue_does_not(target, style):
    rows = [{"SP.DONE": 0},                   # 0: drill fires
            {"SP.DONE": 1},                   # 1: drilled_ok
            {"SP.DONE": 0}, {"SP.DONE": 1},   # 3: a spurious DONE: FAULT, latched
            {"G": 1}, {"G": 1},               # 4, 5: tap is enabled and its guard TRUE
            {"G": 1, "ACK": 1},               # 6: ACK clears the latch; under hold tap fires now
            {"G": 1, "ACK": 1}, {"G": 0, "ACK": 0}]
    held = run_both(spindle_net("hold"), rows, target, style)
    assert held[3]["fault_active"] and held[3]["latched"] == (True, True, False)
    assert [s["requests"] for s in held[3:7]] == [(False, False)] * 3 + [(False, True)]
    assert held[6]["fault_active"] is False and held[6]["latched"] == (False, False, False)
    assert held[6]["fault_count"] == 1  # ACK clears the latches, not the count
    going = run_both(spindle_net("continue"), rows, target, style)
    assert going[4]["requests"] == (False, True) and going[4]["fault_active"] is True


@pytest.mark.parametrize("target, style", FORMS)
def test_enable_blocks_the_requests_and_the_marking_follows_the_plant(target, style):
    rows = [{"ENABLE": 0}, {"ENABLE": 0}, {"ENABLE": 1},      # drill waits for ENABLE
            {"ENABLE": 0, "SP.DONE": 1},                       # the completion is still counted
            {"ENABLE": 0, "G": 1}, {"ENABLE": 1, "G": 1}]      # tap fires as ENABLE comes back
    states = run_both(spindle_net(), rows, target, style)
    assert [s["requests"] for s in states] == [(False, False), (False, False), (True, False), (False, False),
                                               (False, False), (False, True)]
    assert states[3]["marking"] == (0, 0, 1, 0, 0)


@pytest.mark.parametrize("target, style", FORMS)
def test_reset_is_refused_while_a_service_runs_and_cold_starts_the_coordination(target, style):
    rows = [{}, {"SP.DONE": 1}, {"SP.DONE": 0}, {"SP.DONE": 1},          # drill, drilled_ok, a FAULT
            {"RESET": 1, "SP.NSERVICES": 1}, {"RESET": 1, "SP.NSERVICES": 1},  # refused, pulse one scan
            {"RESET": 0}, {"RESET": 1, "SP.DONE": 0}, {}]                # taken: m0, count 0; drill again
    states = run_both(spindle_net(), rows, target, style)
    assert states[3]["fault_count"] == 1
    assert [s["reset_refused"] for s in states[3:7]] == [False, True, False, False]
    assert states[4]["marking"] == states[3]["marking"] == (0, 0, 1, 0, 0)
    assert states[7]["fault_count"] == 0 and states[7]["latched"] == (False,) * 3
    assert states[7]["marking"] == (0, 1, 0, 0, 0) and states[7]["requests"] == (True, False)  # m0, then drill
    taken = run_both(spindle_net(), rows, target, style, reset_while_running=True)
    assert taken[4]["reset_refused"] is False and taken[4]["marking"] == (0, 1, 0, 0, 0)


# --- random runs, every form, every option ------------------------------------------------------------

def random_rows(net, rng: random.Random, scans: int) -> list:
    signals = list(net.input_names) + [f"{name}.NSERVICES" for name in net.instances]
    rows = []
    for k in range(scans):
        row = {s: rng.random() < 0.35 for s in signals}
        row.update(ENABLE=rng.random() < 0.85, RESET=rng.random() < 0.08, ACK=rng.random() < 0.25)
        if k and rng.random() < 0.05:
            row[RESTART] = rng.choice(("warm", "cold"))
        rows.append(row)
    return rows


@pytest.mark.parametrize("target, style", FORMS)
def test_random_runs_with_controls_and_restarts_are_trace_identical(target, style):
    rng = random.Random(f"{target}-{style}")
    for net, retain, reset_while_running in ((spindle_net("hold"), "markings", False),
                                             (spindle_net("continue"), "none", True), (chain_net(), "all", False)):
        rows = random_rows(net, rng, 100)
        run_both(net, rows, target, style, retain=retain, reset_while_running=reset_while_running)


# --- the declarations each target writes ----------------------------------------------------------------

def kept_names(project) -> set:
    """The coordination program's variables that its own front end reads as retained."""
    import tempfile
    from pathlib import Path

    from tests.codegen.contract_program import stand_in_texts

    files = dict(project.files)
    files.update({f"external_{n}.st": t.encode() for n, t in stand_in_texts(project.plan, "embedded runtime",
                                                                              extends=True).items()
                  if n.upper() not in {s.upper() for s in project.mapping.get("stand_ins", ())}})
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for name, data in files.items():
            (Path(folder) / name).write_bytes(data)
            paths.append(Path(folder) / name)
        loaded = load_project(paths)
    pou = next(pou for name, pou in loaded.pous.items() if name.upper() == project.program.upper())
    return {d.name.upper() for d in pou.vars if d.retain}


@pytest.mark.parametrize("target, style", FORMS)
def test_the_kept_variables_are_declared_retain_in_every_target(target, style):
    net = spindle_net()
    # the request pins' last values are kept with the FB that remembers them
    expected = {"none": set(), "markings": {"MARKING", "SP", "PN_REQ_LAST"},
                "all": {"MARKING", "SP", "PN_REQ_LAST", "FAULTSLATCHED", "FAULT_ACTIVE", "FAULT_COUNT"}}
    for retain, names in expected.items():
        project = generate(net, target=target, style=style, retain=retain)
        assert kept_names(project) == names, (target, style, retain)
        assert project.mapping["retain"] == retain


def test_standard_fbs_and_the_machinery_are_never_retained():
    net = PetriNet("t", [Place("a", 1), Place("b")],
                   [Transition("go", pre={"a": 1}, post={"b": 1}, request="T1.IN"),
                    Transition("up", kind="uncontrollable", pre={"b": 1}, post={"a": 1}, event="T1.Q")],
                   instances={"T1": {"type": "TON", "PT": "T#20ms"}})
    project = generate(net, target="st", style="flat", retain="all")
    assert kept_names(project) == {"MARKING", "FAULTSLATCHED", "FAULT_ACTIVE", "FAULT_COUNT"}
    text = project.files[f"{project.program}.st"].decode()
    kept_block = "".join(re.findall(r"VAR(?:_OUTPUT)? RETAIN\n(.*?)END_VAR", text, re.S))
    assert "T1" not in kept_block and "PN_" not in kept_block


def test_the_header_the_report_and_the_mapping_say_the_policies():
    project = generate(spindle_net("continue"), target="st", style="flat", retain="none", reset_while_running=True)
    text = project.files[f"{project.program}.st"].decode().split("*)", 1)[0]
    for words in ("on_fault continue", "Retain none", "RESET: taken while a service runs"):
        assert words in text and words in project.report
    m = project.mapping
    assert (m["on_fault"], m["retain"], m["reset_while_running"]) == ("continue", "none", True)
    assert m["controls"] == {"ENABLE": "ENABLE", "RESET": "RESET", "ACK": "ACK"}
    assert m["latched"] == {"drilled_ok": "FaultsLatched.drilled_ok", "tapped_ok": "FaultsLatched.tapped_ok",
                            "refill": "FaultsLatched.refill"}
    assert (m["fault_active"], m["reset_refused"]) == ("FAULT_ACTIVE", "RESET_REFUSED")
    assert m["instances"]["SP"]["nservices"] == "SP.NSERVICES"
    held = generate(spindle_net(), target="st", style="flat")
    assert "on_fault hold" in held.report and "RESET: refused while a service runs" in held.report
    assert "Retain markings" in held.report


def test_bad_options_are_refused():
    with pytest.raises(Pn2plcError, match="unknown retain 'some'"):
        generate(chain_net(), target="st", style="flat", retain="some")
    with pytest.raises(Pn2plcError, match="reset_while_running"):
        generate(chain_net(), target="st", style="flat", reset_while_running="yes")


def quiescent_cost(program, row: dict) -> int:
    before = program.runtime.statements_executed
    program.step(row)
    return program.runtime.statements_executed - before


def test_work_per_scan_still_follows_change():
    """A quiescent scan executes the same handful of statements whatever the size of the net, also
    while ENABLE is held FALSE or a latched fault holds the requests (counted by the runtime)."""
    costs = {}
    for loops in (4, 16):  # 8 and 32 watched inputs: one change test either way
        places, transitions = [], []
        for k in range(loops):
            places += [Place(f"i{k}", 1), Place(f"b{k}")]
            transitions += [Transition(f"r{k}", pre={f"i{k}": 1}, post={f"b{k}": 1}, guard=f"g{k}"),
                            Transition(f"d{k}", kind="uncontrollable", pre={f"b{k}": 1}, post={f"i{k}": 1})]
        net = PetriNet(f"c{loops}", places, transitions)
        for style in ("flat", "oop"):
            program = Program(net, "st", style)
            for _ in range(3):
                program.step({})
            quiet = quiescent_cost(program, {})
            program.step({"ENABLE": 0})
            held = quiescent_cost(program, {"ENABLE": 0})
            rising = quiescent_cost(program, {"ENABLE": 1})  # every request a candidate again
            again = quiescent_cost(program, {"ENABLE": 1})
            program.step({"d0": 1})  # a completion nobody expects: latched, hold
            program.step({"d0": 1})  # its FAULT pulse ends
            latched = quiescent_cost(program, {"d0": 1})
            costs[loops, style] = (quiet, held, again, latched)
            assert quiet == held == again == latched <= 12, (loops, style, costs[loops, style])
            assert rising > quiet + loops, (loops, style, rising)
    for style in ("flat", "oop"):
        assert costs[4, style] == costs[16, style]


# --- the RETAIN declarations through the real parsers --------------------------------------------------

def test_retain_none_writes_no_retain_section():
    net = spindle_net()
    for target, style in (("plcopen", "flat"), ("codesys", "oop"), ("twincat", "flat"), ("twincat", "oop"),
                          ("iec", "flat"), ("st", "flat"), ("st", "oop")):
        for name, data in generate(net, target=target, style=style, retain="none").files.items():
            assert b"RETAIN" not in data and b'retain="true"' not in data, (target, style, name)


@pytest.mark.parametrize("retain", ["all"])  # the parsers' time; "none" writes no RETAIN (above)
def test_every_target_writes_retain_its_own_tools_read(retain, tmp_path):
    """TC6 XML against the official schema (plcopen, codesys), TwinCAT objects through blark,
    the iec file through matiec's iec2c, SCL through its front end (above, kept_names)."""
    from tests.codegen.codegen_xmlcheck import check_file
    from tests.codegen.test_codegen_iec_target import compile_with_matiec
    from tests.codegen.test_twincat_target import blark_problems

    net = spindle_net()
    for target, style in (("plcopen", "flat"), ("codesys", "oop")):
        data = generate(net, target=target, style=style, retain=retain).files[f"{net.name}.xml"]
        assert check_file(data) == [], (target, retain)
        assert (b'retain="true"' in data) is (retain == "all")
    for style in ("flat", "oop"):
        files = generate(net, target="twincat", style=style, retain=retain).files
        assert blark_problems(files) == [], (style, retain)
        assert any(b"VAR_OUTPUT RETAIN" in data for data in files.values()) is (retain == "all")
    project = generate(net, target="iec", style="flat", retain=retain)
    variables = compile_with_matiec(project, tmp_path)
    assert "FAULT_COUNT" in variables.upper()
    assert ("VAR RETAIN" in project.files[project.mapping["file"]].decode()) is (retain == "all")
