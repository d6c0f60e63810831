"""The emitted code natively (matiec's iec2c + gcc) against the embedded runtime, on the same
programs and inputs: scans per second of both and their ratio; then exhaustive cases per second of
both executors on the supervised silo net.

    PN2PLC_MATIEC=DIR PN2PLC_BEREMIZ=DIR python bench/bench_native.py [--scans 20000] [--skip-large]

Programs (the plcopen target, flat style; natively through Beremiz's generator, then matiec):

- silo: the silo cell's coordination, its FB types as external stand-ins (renamed, without the
  pointer bindings: matiec 6bb2c33 crashes on REF() of an FB instance, see README);
- cell20: a 20-transition random sparse net (bench_codegen.random_sparse_net);
- cell1000: 1,000 transitions (333 request/completion/release loops, bench_codegen.service_cell),
  compiled at -O1 (gcc -O2 takes about two minutes on it).

The native figure is the driver's own loop (``R``: the rows in turn, no pipe per scan); the
embedded one the runtime's scan with its inputs written, as bench_emitted.py measures it. Both
runs end in the same marking, or the script says so and exits 1.
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_codegen import random_sparse_net, service_cell  # noqa: E402

from pn2plc.equivalence import EmittedEngine, Options, verify_exhaustive  # noqa: E402
from pn2plc.native import NativeEngine, locate  # noqa: E402
from tests.support.native import silo_without_bindings  # noqa: E402

TARGET = "plcopen"


def rows_for(net, count: int, density: float = 0.2, seed: int = 1):
    rnd = random.Random(seed)
    return [{n: rnd.random() < density for n in net.input_names} for _ in range(count)]


def embedded(net, rows, scans):
    engine = EmittedEngine(net, Options(target=TARGET, style="flat"))
    start = time.perf_counter()
    record = None
    for k in range(scans):
        record = engine.scan(rows[k % len(rows)])
    return scans / (time.perf_counter() - start), record


def native(net, rows, scans, tools, opt):
    start = time.perf_counter()
    engine = NativeEngine(net, Options(target=TARGET, style="flat"), tools, opt=opt)
    build = time.perf_counter() - start
    engine.repeat(rows, 1000)  # warm
    engine.reset()
    start = time.perf_counter()
    record = engine.repeat(rows, scans)
    rate = scans / (time.perf_counter() - start)
    engine.close()
    return rate, record, build


def main(argv=None) -> int:
    import tempfile

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", type=int, default=20_000, help="embedded scans per program (native: x100)")
    ap.add_argument("--skip-large", action="store_true", help="leave out the 1,000-transition net")
    ap.add_argument("--exhaustive-cases", type=int, default=300_000,
                    help="limit of each exhaustive run on the silo net (states x input combinations)")
    args = ap.parse_args(argv)
    tools = locate(None, None, need_beremiz=True)
    status = 0
    with tempfile.TemporaryDirectory() as folder:
        programs = [("silo", silo_without_bindings(ROOT, folder), "-O2"), ("cell20", random_sparse_net(20), "-O2")]
        if not args.skip_large:
            programs.append(("cell1000", service_cell(333), "-O1"))
        print(f"{'program':>10} {'embedded scans/s':>17} {'native scans/s':>15} {'ratio':>7}  native build")
        for name, net, opt in programs:
            rows = rows_for(net, 997)
            slow, slow_last = embedded(net, rows, args.scans)
            # the same number of scans ends in the same state: check it, then time a longer native run
            _rate, check_last, _build = native(net, rows, args.scans, tools, opt)
            fast, _last, build = native(net, rows, args.scans * 100, tools, opt)
            agree = (slow_last.marking, slow_last.requests) == (check_last.marking, check_last.requests)
            if not agree:
                status = 1
            print(f"{name:>10} {slow:>17,.0f} {fast:>15,.0f} {fast / slow:>6.0f}x  {build:.1f} s at {opt}"
                  + ("" if agree else "  FINAL MARKINGS DIFFER"))
        net = programs[0][1]
        options = Options(target=TARGET, style="flat")
        print(f"exhaustive on the supervised silo net (until {args.exhaustive_cases:,} state x input "
              f"combination pairs, 3 scans each):")
        for label, factory in (("embedded", lambda: EmittedEngine(net, options)),
                               ("native", lambda: NativeEngine(net, options, tools))):
            result = verify_exhaustive(net, options, max_cases=args.exhaustive_cases, engine_factory=factory)
            if not result.passed:
                status = 1
            print(f"  {label:>8}: {result.cases:,} cases in {result.seconds:.1f} s, "
                  f"{result.cases / result.seconds:,.0f} cases/s ({result.states} states tried, "
                  f"{'complete' if result.complete else 'case limit reached'})")
    return status


if __name__ == "__main__":
    sys.exit(main())
