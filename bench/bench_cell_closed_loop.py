"""The figure-4.18 cell in closed loop: the generated program against its resources for S simulated seconds.
Prints wall time, scans per second, the events located and presented, and the summary's counts.

    python bench/bench_cell_closed_loop.py [--seconds 600] [--arms 1]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from pn2plc.cell.build import build_cell
from pn2plc.cell.reader import parse_cell_yaml
from pn2plc.sim.cell_plant import read_scenario, run_cell

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "robotic_cell"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=600.0)
    parser.add_argument("--arms", type=int, default=1, help="Worker instances, each with its Transfer task")
    args = parser.parse_args(argv)
    arms = ", ".join(f"wrk{i + 1}" for i in range(args.arms))
    tasks = ", ".join(f"trf{i + 1}" for i in range(args.arms))
    text = (EXAMPLE / "human_cell.yaml").read_text().replace("Worker: [wrk1]", f"Worker: [{arms}]").replace(
        "Transfer: [trf1]", f"Transfer: [{tasks}]")
    cell = parse_cell_yaml(text, "human_cell.yaml")
    built = build_cell(cell)
    scenario = read_scenario(EXAMPLE / "human_scenario.yaml", cell)
    start = time.perf_counter()
    result = run_cell(built, built.net, scenario, seconds=args.seconds)
    wall = time.perf_counter() - start
    summary = result.summary
    events = sum(len(i.log) for i in result.plant.instances.values())
    print(f"cell: {args.arms} arm(s), {len(built.net.places)} places, {len(built.net.transitions)} transitions")
    print(f"{summary['seconds']:g} s simulated, {summary['scans']} scans in {wall:.2f} s wall "
          f"({summary['scans'] / wall:,.0f} scans/s, program generation included)")
    print(f"resource events: {events}; presented to the program: {summary['events_presented']}; "
          f"largest delay {summary['event_delay_max_s'] * 1000:g} ms")
    print(f"cycles: {summary['cycles']}; faults: {summary['faults']}; deadlock: {summary['deadlock']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
