"""The exhaustive search's size as the bench counts it (``bench/bench_verify_exhaustive.py
--count-only``, where the README's silo figure comes from: the reference engine alone, level by
level, in several processes, trying one combination per class of events no listener can take)
equals what verify_exhaustive itself tries, every combination, with the emitted program in the
embedded runtime on the other side: the same states and the same cases, on the contract's
handshake nets, on nets made to be reduced (and to tempt a wrong reduction), and on drawn nets
with FB instances, execute handshakes and both fault policies."""

from __future__ import annotations

import importlib.util
import sys
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from pn2plc.analysis.budget import MemoryBudget
from pn2plc.equivalence import ExhaustiveInputs, Options, combination_count, verify_exhaustive
from pn2plc.io.yaml_net import parse_net_yaml
from strategies import nets
from tests.codegen.test_request_handshakes import AXIS, SEPARATED

BENCH = Path(__file__).resolve().parents[1] / "bench" / "bench_verify_exhaustive.py"
_spec = importlib.util.spec_from_file_location("bench_verify_exhaustive", BENCH)
bench = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = bench  # its worker processes find their function by the module's name
_spec.loader.exec_module(bench)


def searched(net, max_cases: int = 400_000, options: Options = Options()):
    result = verify_exhaustive(net, options, max_states=10_000, max_cases=max_cases)
    assert result.passed, result.divergence
    return result


# Three services; a completion of an idle one can only be a FAULT, so the count tries one of them.
SERVICES = """
name: services
places: [{name: idle1, marking: 1}, {name: busy1}, {name: idle2, marking: 1}, {name: busy2},
         {name: idle3, marking: 1}, {name: busy3}]
transitions:
  - {name: GO1, pre: {idle1: 1}, post: {busy1: 1}, guard: START}
  - {name: DONE1, kind: uncontrollable, pre: {busy1: 1}, post: {idle1: 1}, signal: END1}
  - {name: GO2, pre: {idle2: 1}, post: {busy2: 1}, guard: START}
  - {name: DONE2, kind: uncontrollable, pre: {busy2: 1}, post: {idle2: 1}, signal: END2}
  - {name: GO3, pre: {idle3: 1}, post: {busy3: 1}}
  - {name: DONE3, kind: uncontrollable, pre: {busy3: 1}, post: {idle3: 1}, signal: END3}
"""

# Traps for a wrong reduction. STUCK's listener can never fire (a sensor the net never takes), so
# its event is idle in every state and comes first: a trap's event that a wrong reduction took for
# idle too would be tried only FALSE, and the trap's last state would not be reached. LATER listens
# on a place an earlier completion of the same pass fills (CLEAN empties it at the next scan,
# ENABLE or not); AX.Done ends an execute command, whose pin its edge releases whether a listener
# takes it or not (KILL takes the token away while the command waits, and only a released pin
# lets AGAIN start; with nothing retained, a restart does not end the command instead);
# GATED's preset has a switchable monitor, which does not restrict while its switch is OFF; in
# "faulted" every event is idle, and only one of them TRUE latches a fault (which holds LOOP).
TRAP = """
name: {name}
on_fault: continue
places: [{{name: never}}, {places}]
transitions:
  - {{name: STUCK, kind: uncontrollable, pre: {{never: 1}}, post: {{never: 1}}, signal: SENSOR}}
{transitions}
"""
TRAPS = {
    "fed": TRAP.format(name="fed", places="{name: p0, marking: 1}, {name: p1}, {name: p2}", transitions="""
  - {name: FIRST, kind: uncontrollable, pre: {p0: 1}, post: {p1: 1}, signal: E1}
  - {name: LATER, kind: uncontrollable, pre: {p1: 1}, post: {p2: 1}, signal: E2}
  - {name: CLEAN, kind: timed, delay: T#10ms, pre: {p1: 1}, post: {p0: 1}}
  - {name: BACK, pre: {p2: 1}, post: {p0: 1}, guard: START}"""),
    "released": TRAP.format(name="released", places="{name: q0, marking: 1}, {name: q1}, {name: q2}",
                            transitions="""
  - {name: MOVE, pre: {q0: 1}, post: {q1: 1}, request: AX.Execute}
  - {name: MOVED, kind: uncontrollable, pre: {q1: 1}, post: {q0: 1}, event: AX.Done}
  - {name: KILLED, kind: uncontrollable, pre: {q1: 1}, post: {q2: 1}, signal: KILL}
  - {name: AGAIN, pre: {q2: 1}, post: {q1: 1}, request: AX.Execute, guard: START}
instances:
  AX: {type: MC_MOVE, Position: 1.0, handshake: execute, error: none, aborted: none}"""),
    "switched": TRAP.format(name="switched", places="{name: g0, marking: 1}, {name: g1}, "
                            "{name: limit, kind: monitor, switch: SW}", transitions="""
  - {name: GATED, kind: uncontrollable, pre: {g0: 1, limit: 1}, post: {g1: 1}, signal: GATE}
  - {name: UNGATE, pre: {g1: 1}, post: {g0: 1, limit: 1}, guard: START}"""),
    "faulted": TRAP.format(name="faulted", places="{name: a0, marking: 1}, {name: a1}", transitions="""
  - {name: STUCK2, kind: uncontrollable, pre: {never: 1}, post: {never: 1}, signal: SENSOR2}
  - {name: LOOP, pre: {a0: 1}, post: {a1: 1}}
  - {name: POOL, pre: {a1: 1}, post: {a0: 1}}""").replace("on_fault: continue", "on_fault: hold"),
}


def test_the_count_tries_one_combination_per_class_of_idle_events():
    net = parse_net_yaml(SERVICES)
    inputs = ExhaustiveInputs.of(net)
    signals = bench._rising_only_signals(net)
    at_m0 = list(bench._combinations(net, inputs, signals, tuple(net.m0), bench._fed_places(net)))
    # END1..END3 idle at m0 (nothing feeds a busy place in the pass): 2 of their 8 patterns
    assert len(at_m0) == combination_count(inputs.names) // 4
    busy = tuple(1 - v for v in net.m0)  # every service busy: nothing is idle
    assert len(list(bench._combinations(net, inputs, signals, busy, bench._fed_places(net)))) == combination_count(inputs.names)


@pytest.mark.parametrize("text, options", [(SEPARATED, Options()), (AXIS, Options()), (SERVICES, Options()),
                                           (TRAPS["fed"], Options()), (TRAPS["released"], Options(retain="none")),
                                           (TRAPS["switched"], Options()), (TRAPS["faulted"], Options())],
                         ids=["separated", "axis", "services", *TRAPS])
def test_the_count_is_the_searchs_own(text, options):
    net = parse_net_yaml(text)
    result = searched(net, options=options)
    assert result.complete
    states, cases, incomplete = bench.count_states(net, options)
    assert incomplete is None
    assert (states, cases) == (result.states, result.cases)


def test_the_count_in_two_processes_is_the_same():
    net = parse_net_yaml(SERVICES)
    assert bench.count_states(net, Options(), jobs=2) == bench.count_states(net, Options(), jobs=1)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                   HealthCheck.filter_too_much])
@given(nets(max_places=4, max_transitions=5, instances=True), st.sampled_from(["hold", "continue"]))
def test_the_count_is_the_searchs_own_on_drawn_nets(net, on_fault):
    assume(len(net.input_names) <= 4)
    net = replace(net, on_fault=on_fault)
    result = searched(net, max_cases=20_000)
    assume(result.complete)
    states, cases, incomplete = bench.count_states(net, Options())
    assert incomplete is None
    assert (states, cases) == (result.states, result.cases)


def test_the_count_stops_at_its_limits_and_says_so():
    net = parse_net_yaml(SEPARATED)
    states, _cases, incomplete = bench.count_states(net, Options(), max_states=5)
    assert incomplete == "the state limit of 5 was reached"
    assert states < searched(net).states
    _states, _cases, incomplete = bench.count_states(net, Options(), budget=MemoryBudget(2_000))
    assert incomplete is not None and "memory budget" in incomplete
