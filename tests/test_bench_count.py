"""The exhaustive search's size as the bench counts it (``bench/bench_verify_exhaustive.py
--count-only``, where the README's silo figure comes from: the reference engine alone, level by
level, in several processes) equals what verify_exhaustive itself tries, with the emitted program
in the embedded runtime on the other side: the same states and the same cases, on the contract's
handshake nets and on drawn nets with FB instances, execute handshakes and both fault policies."""

from __future__ import annotations

import importlib.util
import sys
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from pn2plc.analysis.budget import MemoryBudget
from pn2plc.equivalence import Options, verify_exhaustive
from pn2plc.io.yaml_net import parse_net_yaml
from strategies import nets
from tests.codegen.test_request_handshakes import AXIS, SEPARATED

BENCH = Path(__file__).resolve().parents[1] / "bench" / "bench_verify_exhaustive.py"
_spec = importlib.util.spec_from_file_location("bench_verify_exhaustive", BENCH)
bench = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = bench  # its worker processes find their function by the module's name
_spec.loader.exec_module(bench)


def searched(net, max_cases: int = 400_000):
    result = verify_exhaustive(net, Options(), max_states=10_000, max_cases=max_cases)
    assert result.passed, result.divergence
    return result


@pytest.mark.parametrize("text", [SEPARATED, AXIS], ids=["separated", "axis"])
@pytest.mark.parametrize("jobs", [1, 2])
def test_the_count_is_the_searchs_own(text, jobs):
    net = parse_net_yaml(text)
    result = searched(net)
    assert result.complete
    states, cases, incomplete = bench.count_states(net, Options(), jobs=jobs)
    assert incomplete is None
    assert (states, cases) == (result.states, result.cases)


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow,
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
