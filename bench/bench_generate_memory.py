"""Generation time and peak memory on large random nets (printed figures, not a test).

The net: N places and N transitions, each transition takes 1 token from one
place and puts 1 on each of two others, every 7th place holds a token, a third
of the transitions are uncontrollable (pn2plc.analysis.models.random_sparse).
Each run is a whole `pn2plc generate` in a child process, bound analysis
included; its peak memory is the child's own VmHWM, and its CPU time is
printed next to the wall time (the steadier figure on a busy machine). Targets: the 10k net in
under 5 s for every target/style, and 100k/10k time ratio under 12.

Measured on 2 cores (CPU seconds, a quiet machine), --max-memory 2GiB, every run DINT (the net
is unbounded: the LP proves nothing, the explicit search stops at its eighth of the budget):

    transitions  target/style     cpu s  peak RSS
          1,000  st/flat, codesys/oop  1.8   282MiB
         10,000  st/oop          3.39   436MiB
         10,000  st/flat         3.87   436MiB
         10,000  plcopen/flat    3.87   436MiB
         10,000  codesys/oop     4.39   436MiB
         10,000  codesys/flat    4.46   436MiB
        100,000  st/flat        24.4    1.4GiB
        100,000  codesys/oop    33.3    1.8GiB

100k/10k CPU ratio: 6.3 (st/flat), 7.6 (codesys/oop); target < 12. Before December 2026
the 10k net took 4.6-6.1 s: most of the difference is Python's cyclic garbage collector,
which rescanned the growing YAML node tree and model on every full collection (composing
the 1.2 MB net.yaml: 1.56 s with it on, 0.45 s paused); reading a net and generating its
code now pause it (pn2plc.gc_pause). The machine varies by 15-20% between runs.

Run: python bench/bench_generate_memory.py [--sizes 1000,10000,100000] [--max-memory 2GiB]
     [--no-analysis] [--variants st/flat,codesys/oop] [--cap 8GiB]  (--cap: address-space limit of each child)
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pn2plc.analysis.budget import format_size, parse_memory_size  # noqa: E402
from pn2plc.analysis.models import random_sparse  # noqa: E402
from pn2plc.io import save_net  # noqa: E402

VARIANTS = (("codesys", "flat"), ("codesys", "oop"), ("plcopen", "flat"), ("st", "flat"), ("st", "oop"))

CHILD = (
    "import resource, sys\n"
    "cap = int(sys.argv[1])\n"
    "resource.setrlimit(resource.RLIMIT_AS, (cap, cap))\n"
    "from pn2plc.cli import main\n"
    "code = main(sys.argv[2:])\n"
    "peak = next(l.split()[1] for l in open('/proc/self/status') if l.startswith('VmHWM:'))\n"
    "print(f'VmHWM {peak}', file=sys.stderr)\n"
    "sys.exit(code)\n")


def run(net_file: Path, out: Path, target: str, style: str, args) -> tuple[float, float, int | None, str]:
    """(wall seconds, CPU seconds, peak RSS bytes, marking type or error) of one child run."""
    command = [sys.executable, "-c", CHILD, str(args.cap), "generate", str(net_file), "-o", str(out),
               "--target", target, "--style", style, "--max-memory", str(args.max_memory)]
    if args.no_analysis:
        command.append("--no-analysis")
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env)
    elapsed = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime  # less sensitive to a busy machine
    peak = int(done.stderr.split("VmHWM")[-1].split()[0]) * 1024 if "VmHWM" in done.stderr else None
    if done.returncode != 0:
        return elapsed, cpu, peak, f"exit {done.returncode}: {done.stderr.strip().splitlines()[-1][:60]}"
    marking = next((line for line in done.stdout.splitlines() if line.startswith("marking type")), "")
    return elapsed, cpu, peak, marking.split(" (")[0].replace("marking type ", "")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1000,10000,100000")
    parser.add_argument("--max-memory", type=parse_memory_size, default=parse_memory_size("2GiB"))
    parser.add_argument("--cap", type=parse_memory_size, default=parse_memory_size("8GiB"))
    parser.add_argument("--no-analysis", action="store_true")
    parser.add_argument("--variants", default=",".join(f"{t}/{s}" for t, s in VARIANTS),
                        help="target/style pairs, comma-separated (default: all five)")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    variants = [tuple(v.split("/")) for v in args.variants.split(",")]
    print(f"budget --max-memory {format_size(args.max_memory)}, child address space cap {format_size(args.cap)}"
          + (", --no-analysis" if args.no_analysis else ", bound analysis included"))
    print(f"{'transitions':>11} {'target/style':>14} {'seconds':>8} {'cpu s':>8} {'peak RSS':>10}  marking type")
    times: dict[tuple, tuple[float, float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            net_file = Path(tmp) / f"random_{n}.yaml"
            save_net(random_sparse(n), net_file)
            for target, style in variants:
                elapsed, cpu, peak, note = run(net_file, Path(tmp) / f"out_{n}_{target}_{style}", target, style,
                                               args)
                times[n, target, style] = elapsed, cpu
                shown = format_size(peak) if peak is not None else "?"
                print(f"{n:>11} {target + '/' + style:>14} {elapsed:>8.2f} {cpu:>8.2f} {shown:>10}  {note}",
                      flush=True)
    if 10_000 in sizes and 100_000 in sizes:
        for target, style in variants:
            (wall_big, cpu_big), (wall, cpu) = times[100_000, target, style], times[10_000, target, style]
            print(f"100k/10k ratio {target}/{style}: {wall_big / wall:.1f} wall, {cpu_big / cpu:.1f} cpu "
                  f"(target < 12)")


if __name__ == "__main__":
    main()
