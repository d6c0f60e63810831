"""Scans per second of the embedded runtime, this checkout against an earlier one, in one run.

    git worktree add /tmp/before <rev>
    python bench/bench_st_runtime_compare.py --before /tmp/before [--repeats 5] [--seconds 2]

The program is the 999-transition service cell (bench_codegen.service_cell(333)) as this
checkout's generator writes it (`pn2plc generate`, once per target/style): both runtimes run the
same code, so the figures compare runtimes, not generators. Each measurement is a child process
that imports pn2plc from one checkout, loads that folder into its runtime (as `verify --artefact`
does) and scans for --seconds of CPU time, inputs as in bench_st_runtime (input density 0.01, 64
distinct rows, the FB outputs the net reads written by write(), the program inputs handed to
scan()). The checkouts alternate within every repetition, so a machine shared with other work
slows both alike; the table gives the median of the repetitions and their ratio.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = ("st/flat", "codesys/flat", "st/oop", "codesys/oop")

CHILD = r"""
import json, random, sys, time
root, target, style, seconds, folder = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), sys.argv[5]
sys.path[:0] = [root, root + "/bench"]
from bench_codegen import service_cell
from pn2plc.equivalence import EmittedEngine, Options

net = service_cell(333)
engine = EmittedEngine(net, Options(target=target, style=style), artefact=folder)
rt = engine.runtime
rnd = random.Random(1)
rows = [{n: rnd.random() < 0.01 for n in net.input_names} for _ in range(64)]
steps = [([(path, row[original]) for original, path in engine._fb_signals.items()],
          {name: row[original] for original, name in engine._inputs.items()}) for row in rows]
scans, start = 0, time.process_time()
while time.process_time() - start < seconds:
    for writes, inputs in steps:
        for path, value in writes:
            rt.write(path, value)
        rt.scan(inputs)
    scans += len(steps)
print(json.dumps({"rate": scans / (time.process_time() - start), "module": __import__("pn2plc").__file__}))
"""


WRITE_NET = (
    "import sys\n"
    "sys.path[:0] = [sys.argv[1], sys.argv[1] + '/bench']\n"
    "from bench_codegen import service_cell\n"
    "from pn2plc.io import save_net\n"
    "save_net(service_cell(333), sys.argv[2])\n")


def generate(folder: Path, variant: str) -> Path:
    """The program of ``variant`` as this checkout writes it, in folder/<target>-<style>."""
    target, style = variant.split("/")
    net, out = folder / "cell999.yaml", folder / f"{target}-{style}"
    if not net.exists():
        subprocess.run([sys.executable, "-c", WRITE_NET, str(ROOT), str(net)], check=True, cwd=ROOT)
    subprocess.run([sys.executable, "-m", "pn2plc", "generate", str(net), "-o", str(out), "--target", target,
                    "--style", style], check=True, cwd=ROOT, capture_output=True)
    return out


def measure(root: Path, variant: str, seconds: float, folder: Path) -> float:
    target, style = variant.split("/")
    done = subprocess.run([sys.executable, "-c", CHILD, str(root), target, style, str(seconds), str(folder)],
                          capture_output=True, text=True, cwd=root)
    if done.returncode != 0:
        raise SystemExit(f"{root} {variant}: {done.stderr.strip().splitlines()[-1]}")
    result = json.loads(done.stdout.strip().splitlines()[-1])
    if not result["module"].startswith(str(root)):
        raise SystemExit(f"the child imported pn2plc from {result['module']}, not from {root}")
    return result["rate"]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", type=Path, required=True, help="a checkout of the earlier revision")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--seconds", type=float, default=2.0, help="CPU seconds of scanning per measurement")
    ap.add_argument("--variants", default=",".join(VARIANTS), help="target/style pairs, comma-separated")
    args = ap.parse_args(argv)
    variants = args.variants.split(",")
    trees = {"before": args.before.resolve(), "after": ROOT}
    rates = {(tree, v): [] for tree in trees for v in variants}
    with tempfile.TemporaryDirectory() as tmp:
        programs = {v: generate(Path(tmp), v) for v in variants}
        for rep in range(args.repeats):
            for v in variants:
                for tree, root in trees.items():
                    rates[tree, v].append(measure(root, v, args.seconds, programs[v]))
                print(f"repetition {rep + 1} {v:<14} before {rates['before', v][-1]:>8,.0f}  "
                      f"after {rates['after', v][-1]:>8,.0f} scans/s", flush=True)
    print(f"\n999-transition service cell, scans/s (CPU time), median of {args.repeats}")
    print(f"{'target/style':<14}{'before':>10}{'after':>10}{'ratio':>8}   ratios per repetition")
    for v in variants:
        before, after = statistics.median(rates["before", v]), statistics.median(rates["after", v])
        pairs = " ".join(f"{a / b:.2f}" for a, b in zip(rates["after", v], rates["before", v]))
        print(f"{v:<14}{before:>10,.0f}{after:>10,.0f}{after / before:>8.2f}   {pairs}")


if __name__ == "__main__":
    main()
