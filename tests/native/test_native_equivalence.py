"""The emitted code compiled by a real IEC 61131-3 compiler (matiec) and gcc, run natively, against
the reference engine: trace bytes, random checks, exhaustive checks. matiec and gcc share no code
with pn2plc, so this is a third, independent executor of the emitted text."""

from __future__ import annotations

import io
import random
import re
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from support.native import CHECKED, count
from pn2plc.codegen import generate
from pn2plc.equivalence import Options, random_rows, verify_exhaustive, verify_random
from pn2plc.io import load_net
from pn2plc.model import MONITOR, PetriNet, Place, Transition
from pn2plc.native import NativeEngine
from pn2plc.semantics import ReferenceEngine
from pn2plc.cli.common import supervised
from pn2plc.trace import TraceColumns, TraceWriter
from strategies import nets

ROUTES = ("iec", "plcopen")  # the iec file as it is; the plcopen XML through Beremiz's generator
OPT = "-O0"  # small programs, compiled many times: gcc's time is the test's time
NETS_PER_EXAMPLE = 10
EXAMPLES = 2  # 20 random nets drawn per route; the few that fire nothing in their traces do not count


def no_zero_delays(net):
    """matiec's TON (lib/timer.txt) sets Q at the earliest on the call after IN rises, even with PT =
    T#0s, so a 0 ms timed transition fires a scan later natively: see
    test_a_zero_delay_fires_a_scan_late_natively. The random nets' 0 ms delays become 10 ms (one scan)."""
    return replace(net, transitions=tuple(replace(t, delay_ms=10) if t.kind == "timed" and t.delay_ms == 0 else t
                                          for t in net.transitions))


def changes_no_marking(net) -> bool:
    """A transition whose firing leaves the marking as it is (its test has no firing statement)."""
    return any(dict(t.pre) == dict(t.post) for t in net.transitions)


def timers_guards_switches():
    """A guard, a switchable monitor, a level event and a timer: the state space has several states."""
    return PetriNet("small", [
        Place("idle", 1), Place("busy"), Place("done"), Place("other", 1), Place("other_busy"),
        Place("mon", 1, kind=MONITOR, constraint="c", switch="SW"),
    ], [
        Transition("REQ", pre={"idle": 1, "mon": 1}, post={"busy": 1}, guard="GO"),
        Transition("REQ2", pre={"other": 1, "mon": 1}, post={"other_busy": 1}),
        Transition("END", "uncontrollable", pre={"busy": 1}, post={"done": 1, "mon": 1}),
        Transition("END2", "uncontrollable", pre={"other_busy": 1}, post={"other": 1, "mon": 1}, edge="level"),
        Transition("RESET", "timed", pre={"done": 1}, post={"idle": 1}, delay_ms=30),
    ])


def engines(nets_, route, toolchain, strict=True):
    """Build the nets' programs two at a time (gcc and iec2c run in processes of their own)."""
    options = Options(target=route, style="flat")
    with ThreadPoolExecutor(2) as pool:
        return list(pool.map(lambda net: NativeEngine(net, options, toolchain, opt=OPT, strict=strict), nets_))


def trace_bytes(engine, net, rows) -> bytes:
    stream = io.StringIO()
    writer = TraceWriter(stream, TraceColumns.for_net(net))
    for row in rows:
        record = engine.scan(row)
        writer.row(record.scan, record.marking, record.requests, record.faults)
    return stream.getvalue().encode()


def check(net, engine, runs=3, seed=0):
    """Byte-identical traces on one random trace, then ``runs`` random checks; returns what fired."""
    rows = random_rows(net, 300, random.Random(seed), density=0.3)
    engine.reset()
    assert trace_bytes(engine, net, rows) == trace_bytes(ReferenceEngine(net, dt_ms=10), net, rows)
    engine.reset()  # verify_random starts from the state its engine is in
    result = verify_random(net, engine.options, runs=runs, seed=seed, engine_factory=lambda: engine)
    assert result.passed, result.divergence.describe(net)
    count("random cases (scans compared)", result.cases + len(rows))
    return result.fired


# No shrinking: every step would compile ten programs again; the failing example is reported as drawn.
@settings(max_examples=EXAMPLES, deadline=None, phases=(Phase.explicit, Phase.generate),
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(st.lists(nets(max_places=5, max_transitions=6), min_size=NETS_PER_EXAMPLE, max_size=NETS_PER_EXAMPLE,
                unique_by=repr))
def test_random_nets_run_natively_as_the_reference(toolchain, drawn):
    """Events, level and rising edges, timed transitions, priorities, weights, switchable monitors."""
    drawn = [no_zero_delays(net) for net in drawn]
    for route in ROUTES:
        for net, engine in zip(drawn, engines(drawn, route, toolchain)):
            fired = check(net, engine, runs=2)
            engine.close()
            if fired:
                count(f"random nets checked ({route})")


def test_enough_random_nets_were_checked():
    """The strategy draws nets that do things; at least 15 of the 20 per route fired something."""
    if not any(key.startswith("random nets") for key in CHECKED) and "random cases (scans compared)" not in CHECKED:
        pytest.skip("test_random_nets_run_natively_as_the_reference was not selected in this run")
    for route in ROUTES:
        assert CHECKED.get(f"random nets checked ({route})", 0) >= 15, CHECKED


def textbook_nets():
    from supervisor.test_textbook import breakdown_cell, cat_and_mouse, mutex_net, unreliable_machine

    from support.nets import MUTEX, PRESS

    import tempfile
    from pathlib import Path

    out = [supervised(mutex_net()), supervised(cat_and_mouse()), supervised(unreliable_machine()),
           supervised(breakdown_cell())]
    with tempfile.TemporaryDirectory() as folder:
        for text in (MUTEX, PRESS):
            path = Path(folder) / "net.yaml"
            path.write_text(text)
            out.append(supervised(load_net(str(path))))
    return out


@pytest.mark.parametrize("route", ROUTES)
def test_textbook_supervisors_run_natively_as_the_reference(toolchain, route):
    drawn = textbook_nets()
    for net, engine in zip(drawn, engines(drawn, route, toolchain)):
        assert check(net, engine, runs=5), net.name
        engine.close()
        count(f"textbook supervisors ({route})")


def test_exhaustive_native_with_timers_guards_and_switches(toolchain):
    net = timers_guards_switches()
    for route in ROUTES:
        engine, = engines([net], route, toolchain)
        result = verify_exhaustive(net, engine.options, engine_factory=lambda: engine)
        assert result.passed and result.complete, result.divergence or result.incomplete
        assert result.states > 3
        count("exhaustive cases", result.cases)
        engine.close()


def test_exhaustive_native_reports_the_memory_budget(toolchain):
    from pn2plc.analysis.budget import MemoryBudget

    net = timers_guards_switches()
    engine, = engines([net], "iec", toolchain)
    full = verify_exhaustive(net, engine.options, engine_factory=lambda: engine)
    engine.reset()
    # room for the driver's scratch slots and about two states: the search stops, saying why
    per_state = engine.state_bytes + 1_000
    result = verify_exhaustive(net, engine.options, engine_factory=lambda: engine,
                               budget=MemoryBudget(engine.scratch_bytes + 2 * per_state))
    assert result.passed and not result.complete
    assert "memory budget" in result.incomplete
    assert 0 < result.states < full.states


def test_a_dropped_marking_update_fails_the_native_check(toolchain):
    """A mutant of the emitted text: one marking update of the program replaced by a no-op."""
    from supervisor.test_textbook import mutex_net

    net = supervised(mutex_net())
    project = generate(net, target="iec", style="flat")
    (name, data), = project.files.items()
    text = data.decode()
    update = re.search(r"(Marking\.(\w+)) := \1 \+ 1;", text)
    assert update, "the emitted program has no marking update of the expected form"
    project.files[name] = text.replace(update.group(0), f"{update.group(1)} := {update.group(1)};", 1).encode()
    engine = NativeEngine(net, Options(target="iec", style="flat"), toolchain, project=project, opt=OPT)
    result = verify_random(net, engine.options, runs=3, engine_factory=lambda: engine)
    assert not result.passed
    assert result.divergence.reference["marking"] != result.divergence.emitted["marking"]


def test_a_gcc_warning_in_the_c_of_the_emitted_text_fails_the_build(toolchain):
    """Every build above is strict: gcc -Wall warning about C that iec2c made from the emitted text
    stops it (warnings in matiec's own headers and templates do not count). Here the text gets a
    FUNCTION with a variable it never uses."""
    from pn2plc.errors import Pn2plcError

    net = textbook_nets()[-2]
    project = generate(net, target="iec", style="flat")
    (name, data), = project.files.items()
    unused = b"FUNCTION PN_PROBE : INT\nVAR_INPUT\n    A : INT;\nEND_VAR\nVAR\n    LEFT_OVER : INT;\nEND_VAR\n" \
             b"PN_PROBE := A;\nEND_FUNCTION\n\n"
    project.files[name] = unused + data
    with pytest.raises(Pn2plcError, match=r"-Wall warns about the C of the emitted code: .*LEFT_OVER"):
        NativeEngine(net, Options(target="iec", style="flat"), toolchain, project=project, opt=OPT, strict=True)
    engine = NativeEngine(net, Options(target="iec", style="flat"), toolchain, project=project, opt=OPT)
    assert any("LEFT_OVER" in warning for warning in engine.build.warnings)
    engine.close()


@pytest.mark.xfail(strict=True, reason="matiec's TON needs a second call for PT = T#0s; the emitted code relies "
                                       "on Q in the call where IN rises (reported as an emitter defect)")
def test_a_zero_delay_fires_a_scan_late_natively(toolchain):
    net = PetriNet("instant", [Place("a", 1), Place("b")],
                   [Transition("NOW", "timed", pre={"a": 1}, post={"b": 1}, delay_ms=0),
                    Transition("BACK", "uncontrollable", pre={"b": 1}, post={"a": 1})])
    engine, = engines([net], "iec", toolchain)
    assert check(net, engine, runs=1)


@pytest.mark.parametrize("route", ROUTES)
def test_the_silo_coordination_with_ed2_stand_ins_runs_natively(toolchain, route, tmp_path):
    """The supervised silo net, its FB types as plain ed. 2 stand-ins from the FB contract (without the
    pointer bindings, see below): random checks and an exhaustive slice."""
    from pathlib import Path

    from support.native import silo_without_bindings

    net = silo_without_bindings(Path(__file__).resolve().parents[2], tmp_path)
    engine, = engines([net], route, toolchain)
    assert check(net, engine, runs=5) == set(range(len(net.transitions)))
    engine.reset()
    result = verify_exhaustive(net, engine.options, engine_factory=lambda: engine, max_cases=3 * 8192)
    assert result.passed, result.divergence.describe(net)
    count("silo cases (random and exhaustive)", result.cases)


@pytest.mark.xfail(strict=True, raises=Exception,
                   reason="matiec 6bb2c33's iec2c crashes on REF() of an FB instance (the portable targets' "
                          "pointer bindings) and on an FB instance passed as VAR_IN_OUT (the in_out bindings, see "
                          "below), and a pin bound to SILO and SILO_WITH_MIXER_AND_HEATER needs EXTENDS")
def test_the_silo_net_with_its_bindings_compiles_natively(toolchain):
    from pathlib import Path

    net = supervised(load_net(str(Path(__file__).resolve().parents[2] / "examples" / "silos" / "net.yaml")))
    engines([net], "iec", toolchain)


@pytest.mark.xfail(strict=True, raises=Exception, reason=(
    "matiec 6bb2c33's iec2c crashes (SIGSEGV in stage 4: generate_c_st_c::print_setter -> print_check_function "
    "-> print_getter -> first_nonfb_vardecltype(NULL)) on any call that passes an FB instance to a VAR_IN_OUT of "
    "an FB type, as `FIL1(REQ_FILL := R, SILO := S1);` does; a two-FB program reproduces it"))
def test_the_in_out_bindings_of_the_silo_net_compile_natively(toolchain, tmp_path, monkeypatch):
    """The silo net with one silo type, its bindings as VAR_IN_OUT (a target with bindings in_out),
    compiled by matiec and run as the reference engine."""
    from codegen.test_codegen_in_out_bindings import IN_OUT, IecInOut, one_silo_type
    from pn2plc.codegen.targets import base

    monkeypatch.setitem(base._REGISTRY, IN_OUT, IecInOut)
    net = one_silo_type(tmp_path, "TANK")
    project = generate(net, target=IN_OUT, style="flat")
    project.mapping["target"] = "iec"  # one .st file as the iec target writes it, with in_out bindings
    engine = NativeEngine(net, Options(target="iec", style="flat"), toolchain, project=project, opt=OPT, strict=True)
    assert check(net, engine, runs=3)
    engine.close()


@pytest.mark.xfail(strict=True, raises=Exception, reason=(
    "matiec 6bb2c33's iec2c crashes (SIGSEGV in stage 4: generate_c_st_c's ref_expression_c visit -> "
    "first_nonfb_vardecltype(NULL), the same defect) on REF() of an FB instance, `FIL1.PTSILO := REF(S1);`"))
def test_the_pointer_bindings_of_the_silo_net_compile_natively_through_beremiz(toolchain, tmp_path):
    """The same net through the plcopen XML (ed. 3 references assigned every scan) and Beremiz."""
    from codegen.test_codegen_in_out_bindings import one_silo_type

    net = one_silo_type(tmp_path, "TANK")
    engine, = engines([net], "plcopen", toolchain)
    assert check(net, engine, runs=3)
    engine.close()


@pytest.mark.parametrize("route", ["iec", "plcopen"])
def test_a_firing_that_changes_no_marking_compiles_natively(toolchain, route):
    net = PetriNet("selfloop", [Place("p0", 1)],
                   [Transition("t0", "uncontrollable", pre={"p0": 1}, post={"p0": 1})])
    assert changes_no_marking(net)
    engine, = engines([net], route, toolchain)
    assert check(net, engine, runs=1)
