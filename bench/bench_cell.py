"""Build and unfold a random cell of 50 tasks x 20 resource types x 4 instances; search its deadlocks
within a memory budget. Prints build time, net size and the occurrence colours per merged transition.

    python bench/bench_cell.py [--tasks 50] [--types 20] [--instances 4] [--seed 1] [--max-memory 256MiB]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from pn2plc.analysis.budget import MemoryBudget, memory_size_bytes
from pn2plc.cell import parse_cell_yaml
from pn2plc.cell.build import build_cell
from pn2plc.cell.deadlocks import find_deadlocks
from pn2plc.cell.generator import random_cell_yaml


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=int, default=50)
    parser.add_argument("--types", type=int, default=20)
    parser.add_argument("--instances", type=int, default=4)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--max-memory", default="256MiB")
    args = parser.parse_args(argv)
    text = random_cell_yaml(args.tasks, args.types, args.instances, seed=args.seed)
    start = time.perf_counter()
    cell = parse_cell_yaml(text, "bench.yaml")
    read = time.perf_counter()
    built = build_cell(cell)
    done = time.perf_counter()
    net = built.net
    colours = [m.colour_count for m in built.model.transitions]
    print(f"cell: {args.tasks} tasks x {args.types} resource types x {args.instances} instances (seed {args.seed})")
    print(f"read: {read - start:.2f} s, merge and unfold: {done - read:.2f} s")
    print(f"net: {len(net.places)} places, {len(net.transitions)} transitions, {net.arc_count} arcs")
    print(f"merged transitions: {len(colours)}; occurrence colours per merged transition: min {min(colours)}, "
          f"median {statistics.median(colours):g}, mean {statistics.mean(colours):.1f}, max {max(colours)}")
    start = time.perf_counter()
    report = find_deadlocks(built, max_states=10**9, budget=MemoryBudget(memory_size_bytes(args.max_memory)))
    print(f"deadlock search: {report.states} states in {time.perf_counter() - start:.1f} s, complete: "
          f"{str(report.complete).lower()}" + (f" ({report.reason})" if report.reason else "")
          + f", deadlocks found: {len(report.deadlocks)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
