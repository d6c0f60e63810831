"""The exhaustive check of the supervised silo cell: states, cases and time.

    python bench/bench_verify_exhaustive.py [--max-states N] [--count-only [--jobs N]]

It runs ``verify_exhaustive`` (every reachable state x every combination of
the net's inputs and the control inputs ENABLE, RESET, ACK and "a service
runs", and a warm and a cold restart from each) on the flat style in the
embedded runtime and prints the states, the cases and the time, beside the
figure without the control inputs and restarts (13 inputs: 94 states x 8,192
combinations x 3 scans + 1 = 2,310,145 cases). ``--count-only`` runs the same
search with the reference engine alone (the emitted side answers each scan with
the reference engine's own record): it counts the states and cases of the whole
search in a fraction of the time, and proves nothing. With ``--jobs N`` (N > 1)
the count expands each level of the search in N processes (the reached states
do not depend on the order they are reached in: the state key leaves out only
what no successor's key depends on).
"""

from __future__ import annotations

import argparse
import multiprocessing
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pn2plc.equivalence import ExhaustiveInputs, Options, exhaustive_key, verify_exhaustive  # noqa: E402
from pn2plc.io import load_net  # noqa: E402
from pn2plc.supervisor import synthesize  # noqa: E402


class CountingOptions(Options):
    """Options whose reference engine is one shared instance, so the mirror can read its records."""

    def reference(self, net):
        return self.shared  # set by mirror_factory


def mirror_factory(net, options: CountingOptions):
    """An emitted side that answers every scan with the reference engine's record of it (the search
    scans the reference engine first), so nothing runs twice; its own state is empty."""
    reference = Options.reference(options, net)
    scan = reference.scan
    last = []

    def recording_scan(inputs, dt_ms=None):
        last[:] = [scan(inputs, dt_ms)]
        return last[0]

    reference.scan = recording_scan
    object.__setattr__(options, "shared", reference)

    class Mirror:
        def scan(self, inputs, dt_ms=None):
            return last[0]

        def snapshot(self):
            return None

        def restore(self, state):
            pass

        def restart(self, kind):
            pass

    return Mirror


_worker = {}  # per process: the net's reference engine and its exhaustive inputs


def _start_worker(net, options):
    _worker["engine"] = options.reference(net)
    _worker["inputs"] = ExhaustiveInputs.of(net)


def _successors(pending):
    """Every state one step (a combination's three scans, or a restart's two) leads to from
    ``pending`` (the engine's state, the levels it holds), by key."""
    state, levels = pending
    engine, inputs = _worker["engine"], _worker["inputs"]
    found = {}

    def reached(after):
        found.setdefault(exhaustive_key(engine, inputs, after), (engine.state(), after))

    for values in inputs.combinations():
        row = inputs.row(values)
        after = inputs.settle(row)
        engine.set_state(state)
        for scan in (row, row, after):  # the events, held (no new edge), released
            engine.scan(scan)
        reached(after)
    for kind in ("warm", "cold"):
        engine.set_state(state)
        engine.restart(kind)
        first = inputs.first_scan_row(levels, kind)
        after = inputs.settle(first)
        engine.scan(first)
        engine.scan(after)
        reached(after)
    return found


def count_in_parallel(net, options, jobs: int, max_states: int) -> tuple[int, int, bool]:
    """(states, cases, complete) of verify_exhaustive's search, level by level in ``jobs`` processes."""
    _start_worker(net, options)
    engine, inputs = _worker["engine"], _worker["inputs"]
    quiet = inputs.quiet()
    engine.scan(quiet)  # scan 0
    seen = {exhaustive_key(engine, inputs, quiet)}
    frontier = [(engine.state(), quiet)]
    states = 0
    per_state = sum(1 for _ in inputs.combinations()) * 3 + 4
    with multiprocessing.get_context("fork").Pool(jobs, _start_worker, (net, options)) as pool:
        while frontier:
            following = []
            for found in pool.imap_unordered(_successors, frontier):
                for key, pending in found.items():
                    if key not in seen and len(seen) < max_states:
                        seen.add(key)
                        following.append(pending)
            states += len(frontier)
            print(f"  {states:,} states tried, {len(seen):,} reached", file=sys.stderr, flush=True)
            frontier = following
    return states, 1 + states * per_state, len(seen) < max_states


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-states", type=int, default=100_000)
    parser.add_argument("--count-only", action="store_true")
    parser.add_argument("--jobs", type=int, default=1, help="with --count-only: processes")
    args = parser.parse_args()
    net = synthesize(load_net(str(ROOT / "examples" / "silos" / "net.yaml")))
    if args.count_only and args.jobs > 1:
        start = time.perf_counter()
        states, cases, complete = count_in_parallel(net, Options(target="st", style="flat"), args.jobs,
                                                    args.max_states)
        print(f"silos (reference engine alone, counting, {args.jobs} processes): {states:,} states, "
              f"{cases:,} cases{'' if complete else ' (incomplete: the state limit was reached)'}, "
              f"{time.perf_counter() - start:,.0f} s")
        return
    options = (CountingOptions if args.count_only else Options)(target="st", style="flat")
    factory = mirror_factory(net, options) if args.count_only else None
    start = time.perf_counter()
    result = verify_exhaustive(net, options, max_states=args.max_states, max_cases=10 ** 12,
                               engine_factory=factory)
    seconds = time.perf_counter() - start
    side = "reference engine alone, counting" if args.count_only else "flat style, embedded runtime"
    print(f"silos ({side}): {result.states:,} states x {result.combinations} input combinations, "
          f"{result.restart_coverage()}: {result.cases:,} cases, "
          f"{'no divergence' if result.passed else 'DIVERGES'}, {seconds:,.0f} s "
          f"({result.cases / seconds:,.0f} cases/s)")
    if result.incomplete:
        print(f"  incomplete: {result.incomplete}")


if __name__ == "__main__":
    main()
