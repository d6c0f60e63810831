"""Standard FBs (TON, CTU, SR, ...) as instance types: their IEC pins, how the program drives
them, and the emitted code running them in the embedded runtime against the reference engine."""

import pytest

from pn2plc.cli import main
from pn2plc.equivalence import EmittedEngine, Options, verify_random
from pn2plc.io import parse_net_yaml
from pn2plc.semantics import ReferenceEngine

VARIANTS = [("codesys", "oop"), ("codesys", "flat"), ("st", "oop"), ("st", "flat"), ("plcopen", "flat")]

TIMER = """name: cell
places:
  - {name: idle, marking: 1}
  - {name: busy}
transitions:
  - name: GO
    pre: {idle: 1}
    post: {busy: 1}
    request: T1.IN
  - name: DONE
    kind: uncontrollable
    pre: {busy: 1}
    post: {idle: 1}
    event: T1.Q
instances:
  T1: {type: TON, PT: T#50ms}
"""

# COUNT fires every scan (a self-loop on ready); FULL waits for the counter's Q: with PV 3 the
# counter sees a rising edge per request only if each request is an edge of its own.
COUNTER = """name: counting
places:
  - {name: ready, marking: 1}
  - {name: counted}
  - {name: full}
transitions:
  - {name: COUNT, pre: {ready: 1}, post: {ready: 1, counted: 1}, request: C1.CU}
  - {name: FULL, kind: uncontrollable, pre: {counted: 3}, post: {full: 1}, event: C1.Q}
instances:
  C1: {type: CTU, PV: 3}
"""

LATCH = """name: latch
places:
  - {name: is_off, marking: 1}
  - {name: setting}
  - {name: is_on}
transitions:
  - {name: SET_IT, pre: {is_off: 1}, post: {setting: 1}, request: L1.S1}
  - {name: IS_ON, kind: uncontrollable, pre: {setting: 1}, post: {is_on: 1}, event: L1.Q1}
  - {name: RESET_IT, pre: {is_on: 1}, post: {is_off: 1}, request: L1.R}
instances:
  L1: {type: SR}
"""


def _run_with_the_real_fbs(net, target, style, scans):
    """Both engines, the standard FBs' outputs read from the runtime (nobody else drives them);
    returns the scans in which each transition's request was TRUE, after checking every scan agrees."""
    emitted = EmittedEngine(net, Options(target=target, style=style))
    reference = ReferenceEngine(net, dt_ms=10)
    requested = {t.name: [] for t in net.transitions if t.kind == "controllable"}
    fired = {t.name: [] for t in net.transitions}
    for k in range(scans):
        row = emitted.observe({})
        want, got = reference.scan(row), emitted.scan(row)
        assert (got.marking, got.requests, got.faults) == (want.marking, want.requests, want.faults), k
        for name, on in zip(requested, got.requests):
            if on:
                requested[name].append(k)
        for t in want.fired:
            fired[net.transitions[t].name].append(k)
    return requested, fired


@pytest.mark.parametrize("target,style", VARIANTS)
def test_a_request_starts_a_ton_and_its_q_completes_it(target, style):
    net = parse_net_yaml(TIMER)
    requested, fired = _run_with_the_real_fbs(net, target, style, 40)
    # The TON is called at the end of the scan of the request (time 10 k ms) and its Q is TRUE at
    # the first call 50 ms later; the program reads it the scan after: DONE, and GO again at once.
    period = 50 // 10 + 1
    assert requested["GO"] == list(range(0, 40, period))
    assert fired["DONE"] == list(range(period, 40, period))


@pytest.mark.parametrize("target,style", VARIANTS)
def test_every_request_of_a_counter_is_counted(target, style):
    net = parse_net_yaml(COUNTER)
    requested, fired = _run_with_the_real_fbs(net, target, style, 8)
    assert requested["COUNT"] == list(range(8))  # one request per scan, consecutive
    assert fired["FULL"] == [3]  # three rising edges at the calls of scans 0, 1, 2


@pytest.mark.parametrize("target,style", VARIANTS)
def test_a_set_reset_bistable_with_its_iec_pins(target, style):
    net = parse_net_yaml(LATCH)
    project = EmittedEngine(net, Options(target=target, style=style)).project
    code = b"".join(project.files.values()).decode("utf-8-sig")
    assert ("L1(SET1 := FALSE" in code) == (target != "plcopen")  # CODESYS spells S1 SET1
    assert ("L1(S1 := FALSE" in code) == (target == "plcopen")
    _requested, fired = _run_with_the_real_fbs(net, target, style, 6)
    # Q1 rises again only if the reset pulse of RESET_IT cleared it in between
    assert fired["SET_IT"] == [0, 2, 4] and fired["IS_ON"] == [1, 3, 5] and fired["RESET_IT"] == [1, 3, 5]


@pytest.mark.parametrize("target,style", VARIANTS)
def test_verify_is_trace_identical_with_the_timer_running(target, style):
    net = parse_net_yaml(TIMER)
    options = Options(target=target, style=style)
    requests = []

    class Recording(EmittedEngine):
        def scan(self, inputs):
            record = super().scan(inputs)
            requests.append(record.requests[0])
            return record

    result = verify_random(net, options, runs=3, scans=120, engine_factory=lambda: Recording(net, options),
                           controls=False)  # no ENABLE, RESET or restart: the timer alone sets the pace
    assert result.passed, result.divergence and result.divergence.describe(net)
    # the real TON drove DONE: GO is requested every 6 scans in each run, as the timer dictates
    # (a random T1.Q would complete the service at random scans)
    assert requests == [k % 120 % 6 == 0 for k in range(360)]


def test_pn2plc_verify_passes_on_every_target(tmp_path, capsys):
    path = tmp_path / "cell.yaml"
    path.write_text(TIMER)
    for target in ("codesys", "st", "plcopen"):
        assert main(["verify", str(path), "--target", target, "--runs", "3"]) == 0, capsys.readouterr()


def test_the_program_declares_them_and_the_header_does_not_list_them_as_external():
    from pn2plc.codegen import generate

    project = generate(parse_net_yaml(TIMER), target="st", style="flat")
    text = project.files["CELL_COORDINATION.st"].decode()
    assert "T1 : TON := (PT := T#50ms);" in text
    assert "FUNCTION_BLOCK TON" not in text and "External FB types" not in text
    assert list(project.files) == ["CELL_MARKING.st", "CELL_FAULTS.st", "CELL_COORDINATION.st"]  # none for TON
    assert "IN held from its request until T1.Q is TRUE" in text
    assert "external FB types (not in library/, declared and called only): none" in project.report
    assert project.mapping["instances"]["T1"]["external"] is False
    assert project.mapping["transitions"]["GO"]["drives"] == ["T1.IN"]


def test_type_names_ignore_case_and_pins_accept_the_codesys_spelling():
    from pn2plc.codegen import generate

    net = parse_net_yaml(COUNTER.replace("type: CTU", "type: ctu").replace("PV: 3}", "PV: 3, RESET: FALSE}"))
    codesys = generate(net, target="st", style="flat").files["COUNTING_COORDINATION.st"].decode()
    plcopen = generate(net, target="plcopen", style="flat").files["counting.xml"].decode("utf-8-sig")
    assert "C1 : CTU := (PV := 3, RESET := FALSE);" in codesys
    assert '<value member="R">' in plcopen and '<value member="RESET">' not in plcopen


@pytest.mark.parametrize("fb_type", ["TOF", "TP"])
def test_a_tof_or_tp_completion_reads_the_rise_of_q_which_comes_with_the_request(fb_type):
    # README, "Standard FBs": Q rises at the call of the request's scan, so DONE fires the scan
    # after; GO fires again in that scan while Q is still TRUE (TOF timing off, TP pulsing), which
    # gives Q no new rising edge: the second completion never comes.
    net = parse_net_yaml(TIMER.replace("type: TON", f"type: {fb_type}"))
    requested, fired = _run_with_the_real_fbs(net, "st", "oop", 20)
    assert requested["GO"] == [0, 1]
    assert fired["DONE"] == [1]


def test_a_tp_q_read_as_a_guard_is_true_for_pt_after_the_request():
    net = parse_net_yaml("""name: window
places:
  - {name: idle, marking: 1}
  - {name: busy}
transitions:
  - {name: GO, pre: {idle: 1}, post: {busy: 1}, request: T1.IN}
  - {name: TAKE, pre: {busy: 1}, post: {idle: 1}, guard: T1.Q}
instances:
  T1: {type: TP, PT: T#50ms}
""")
    _requested, fired = _run_with_the_real_fbs(net, "st", "oop", 20)
    # Q is TRUE for the 50 ms (5 scans) after a request; the requests while it pulses are ignored
    # (TAKE and GO both fire in each of those scans), and the GO of scan 6, once Q fell, starts the next
    assert fired["TAKE"][:6] == [1, 2, 3, 4, 5, 7]
    assert fired["GO"][:7] == [0, 2, 3, 4, 5, 6, 8]


@pytest.mark.parametrize("target,style", [("st", "flat"), ("st", "oop"), ("plcopen", "flat")])
def test_a_reset_stops_the_timer_a_request_of_the_old_marking_started(target, style):
    """RESET puts the marking back to m0; the TON that GO started must not complete into it later
    (its held IN drops with the RESET), or its Q would be a FAULT of the fresh coordination."""
    net = parse_net_yaml(TIMER.replace("    request: T1.IN", "    request: T1.IN\n    guard: G"))
    emitted = EmittedEngine(net, Options(target=target, style=style))
    reference = ReferenceEngine(net, dt_ms=10)
    rows = [{"G": True}, {"RESET": True}] + [{"RESET": True}] * 10
    for k, row in enumerate(rows):
        row = emitted.observe(row)
        want, got = reference.scan(row), emitted.scan(row)
        assert (got.marking, got.requests, got.faults) == (want.marking, want.requests, want.faults), k
        assert not row.get("T1.Q") and got.fault_count == 0, k
    assert got.marking == (1, 0)
