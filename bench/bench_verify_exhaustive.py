"""The exhaustive check of the supervised silo cell: states, cases and time.

    python bench/bench_verify_exhaustive.py [--max-states N] [--count-only [--jobs N]]

It runs ``verify_exhaustive`` (every reachable state x every combination of
the net's inputs and the control inputs ENABLE, RESET, ACK and "a service
runs", and a warm and a cold restart from each) on the flat style in the
embedded runtime and prints the states, the cases and the time, beside the
figure without the control inputs and restarts (13 inputs: 94 states x 8,192
combinations x 3 scans + 1 = 2,310,145 cases). ``--count-only`` makes the same
search with the reference engine alone, level by level in ``--jobs`` processes
(default 2), trying one combination per class of events that no listener can
take (see _combinations), and prints its states and the cases verify_exhaustive
runs for them: seconds instead of days, and it proves nothing. The reached
states do not depend on the order the search reaches them in (the state key
leaves out only what no successor's key depends on), so the count is
verify_exhaustive's (tests/test_bench_count.py compares them, on nets made to
catch a wrong reduction too).
"""

from __future__ import annotations

import argparse
import multiprocessing
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pn2plc.analysis.budget import BudgetExceeded, MemoryBudget  # noqa: E402
from pn2plc.equivalence import (ExhaustiveInputs, Options, _deep_size, combination_count,  # noqa: E402
                                exhaustive_combinations, exhaustive_key, verify_exhaustive)
from pn2plc.io import load_net  # noqa: E402
from pn2plc.supervisor import synthesize  # noqa: E402


class StateLimit(Exception):
    """The count reached its ``max_states``."""


RESTARTS = ("warm", "cold")
_worker = {}  # per process: the net's reference engine and its exhaustive inputs


def _start_worker(net, options):
    _worker["engine"] = options.reference(net)
    _worker["inputs"] = ExhaustiveInputs.of(net)
    _worker["signals"] = _rising_only_signals(net)
    _worker["fed"] = _fed_places(net)


def _rising_only_signals(net) -> dict[str, list[int]]:
    """Signal -> its listeners, for the signals that are only rising events: not a level
    condition, guard, switch or running input, and not the done or error of an execute pin (whose
    edge releases the pin whether a listener takes it or not)."""
    from pn2plc.model import LEVEL, UNCONTROLLABLE
    from pn2plc.model.handshakes import request_pins
    from pn2plc.semantics import running_inputs

    listeners: dict[str, list[int]] = {}
    other = {p.switch for p in net.places if p.switch} | {t.guard for t in net.transitions if t.guard}
    other |= set(running_inputs(net)) | {s for pin in request_pins(net) for s in pin.releases}
    for i, t in enumerate(net.transitions):
        if t.kind == UNCONTROLLABLE and t.edge == LEVEL:
            other.add(t.input_signal)
        elif t.kind == UNCONTROLLABLE:
            listeners.setdefault(t.input_signal, []).append(i)
    return {signal: ts for signal, ts in listeners.items() if signal not in other}


def _fed_places(net) -> frozenset:
    """The places an uncontrollable firing puts a token into (one set per net, not per state)."""
    from pn2plc.model import UNCONTROLLABLE

    return frozenset(p for t, transition in enumerate(net.transitions) if transition.kind == UNCONTROLLABLE
                     for p, d in net.change_arcs[t] if d > 0)


def _combinations(net, inputs: ExhaustiveInputs, signals: dict, marking, fed: frozenset):
    """The input combinations from a state with ``marking`` that can reach different state keys.

    An event all of whose listeners are disabled in the marking (an OFF switch counted as not
    restricting) and no uncontrollable firing of the same pass can enable (none puts a token
    into their presets) can only be a FAULT of its listeners (a RESET taken in the same scan
    settles the edge memories: then it is no edge at all). A FAULT adds to the fault count and
    the latched faults, of which the state key keeps only whether one is latched. So the
    combinations that differ only in such events reach the same keys once each has one of them
    TRUE or none: those events are tried all FALSE and with the first of them alone TRUE.
    tests/test_bench_count.py compares the resulting count with verify_exhaustive's, which tries
    every combination."""
    def could_take(t: int) -> bool:
        pre = net.pre_arcs[t]
        if any(p in fed for p, _w in pre):
            return True
        return all(marking[p] >= w or net.places[p].switch for p, w in pre)

    idle = [s for s, ts in signals.items() if not any(could_take(t) for t in ts)]
    if len(idle) < 2:
        return inputs.combinations()
    free = [n for n in inputs.names if n not in idle]
    patterns = [dict.fromkeys(idle, False), {**dict.fromkeys(idle, False), idle[0]: True}]
    chosen = []
    for values in exhaustive_combinations(free):
        row = dict(zip(free, values))
        chosen += [tuple({**row, **pattern}[n] for n in inputs.names) for pattern in patterns]
    return chosen


def _successors(pending):
    """Every state one step (a combination's three scans, or a restart's two) leads to from
    ``pending`` (the engine's state, the levels it holds), by key."""
    state, levels = pending
    engine, inputs = _worker["engine"], _worker["inputs"]
    found = {}

    def reached(after):
        found.setdefault(exhaustive_key(engine, inputs, after), (engine.state(), after))

    for values in _combinations(engine.net, inputs, _worker["signals"], state[0], _worker["fed"]):
        row = inputs.row(values)
        after = inputs.settle(row)
        engine.set_state(state)
        for scan in (row, row, after):  # the events, held (no new edge), released
            engine.scan(scan)
        reached(after)
    for kind in RESTARTS:
        engine.set_state(state)
        engine.restart(kind)
        first = inputs.first_scan_row(levels, kind)
        after = inputs.settle(first)
        engine.scan(first)
        engine.scan(after)
        reached(after)
    return found


def count_states(net, options, jobs: int = 1, max_states: int = 100_000, budget=None,
                 progress=None) -> tuple[int, int, str | None]:
    """(states, cases, why incomplete or None) of verify_exhaustive's search, level by level in
    ``jobs`` processes. ``budget`` (a MemoryBudget, default 2 GiB) is charged for every reached state
    (its key and saved state); ``progress`` (a text stream) hears each level's totals."""
    budget = MemoryBudget() if budget is None else budget
    _start_worker(net, options)
    engine, inputs = _worker["engine"], _worker["inputs"]
    quiet = inputs.quiet()
    engine.scan(quiet)  # scan 0
    seen = {exhaustive_key(engine, inputs, quiet)}
    frontier = [(engine.state(), quiet)]
    states = 0
    per_state = combination_count(inputs.names) * 3 + len(RESTARTS) * 2  # as verify_exhaustive counts
    incomplete = None
    pool = multiprocessing.get_context("fork").Pool(jobs, _start_worker, (net, options)) if jobs > 1 else None
    try:
        while frontier:
            following = []
            for found in (pool.imap_unordered(_successors, frontier) if pool else map(_successors, frontier)):
                for key, pending in found.items():
                    if key in seen:
                        continue
                    if len(seen) >= max_states:
                        raise StateLimit(f"the state limit of {max_states:,} was reached")
                    budget.charge(_deep_size((key, pending)), "reached states")
                    seen.add(key)
                    following.append(pending)
            states += len(frontier)
            if progress is not None:
                print(f"  {states:,} states tried, {len(seen):,} reached", file=progress, flush=True)
            frontier = following
    except (BudgetExceeded, StateLimit) as stop:
        incomplete = str(stop)
    finally:
        if pool is not None:
            pool.terminate()
    return states, 1 + states * per_state, incomplete


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-states", type=int, default=100_000)
    parser.add_argument("--count-only", action="store_true")
    parser.add_argument("--jobs", type=int, default=2, help="with --count-only: processes")
    args = parser.parse_args()
    net = synthesize(load_net(str(ROOT / "examples" / "silos" / "net.yaml")))
    options = Options(target="st", style="flat")
    start = time.perf_counter()
    if args.count_only:
        states, cases, incomplete = count_states(net, options, args.jobs, args.max_states, progress=sys.stderr)
        print(f"silos (reference engine alone, counting, {args.jobs} processes): {states:,} states, "
              f"{cases:,} cases, {'complete' if incomplete is None else 'INCOMPLETE: ' + incomplete}, "
              f"{time.perf_counter() - start:,.0f} s")
        return
    result = verify_exhaustive(net, options, max_states=args.max_states, max_cases=10 ** 12)
    seconds = time.perf_counter() - start
    print(f"silos (flat style, embedded runtime): {result.states:,} states x {result.combinations} input combinations, "
          f"{result.restart_coverage()}: {result.cases:,} cases, "
          f"{'no divergence' if result.passed else 'DIVERGES'}, {seconds:,.0f} s "
          f"({result.cases / seconds:,.0f} cases/s)")
    if result.incomplete:
        print(f"  incomplete: {result.incomplete}")


if __name__ == "__main__":
    main()
