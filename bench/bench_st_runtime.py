"""Scans per second of the embedded IEC runtime on hand-written programs and on emitted code.

    python bench/bench_st_runtime.py [--seconds 2] [--scans 20000] [--repeats 3]

Hand-written programs (generated here as ST text, in the shape coordination code takes):
  coordination  ~30 places, 20 transitions (8 uncontrollable with R_TRIG, 2 timed with TON,
                10 controllable), 15 FB instances called only while active, IF-guarded firing
  large-1000    1,000 transitions over 1,000 places, quiescent (nothing enabled): one guard
                test per transition and scan
  oop           the coordination net written with FB methods and an interface array

Emitted programs: what `pn2plc generate` writes for the supervised silo cell and for service
cells of 21 and 999 transitions, both code styles, targets st and codesys, driven by random
inputs; load time and scans/s in CPU time, the median of --repeats runs (the machine may be
shared). Figures of one machine: README, "Speed of the embedded runtime".
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from pn2plc.st import Runtime, load_project_text  # noqa: E402

SERVICE_FB = """
FUNCTION_BLOCK FB_SERVICE
VAR_INPUT REQ : BOOL; DURATION : TIME := T#50ms; END_VAR
VAR_OUTPUT DONE, BUSY : BOOL; END_VAR
VAR t : TON; END_VAR
IF REQ AND NOT BUSY THEN BUSY := TRUE; DONE := FALSE; END_IF
t(IN := BUSY, PT := DURATION);
IF t.Q THEN BUSY := FALSE; DONE := TRUE; ELSE DONE := FALSE; END_IF
END_FUNCTION_BLOCK
"""


def coordination_program(places=30, unc=8, timed=2, ctrl=10, fbs=15, seed=1):
    rnd = random.Random(seed)
    lines = []
    decl = [f"VAR_INPUT SIG : ARRAY[0..{unc - 1}] OF BOOL; POWER : BOOL := TRUE; END_VAR",
            "VAR",
            f"  M : ARRAY[0..{places - 1}] OF INT := [{', '.join(str(rnd.choice([0, 1, 1, 2])) for _ in range(places))}];",
            f"  REQ : ARRAY[0..{ctrl - 1}] OF BOOL; FAULT : ARRAY[0..{unc - 1}] OF BOOL; NFAULT : DINT;",
            f"  TRIG : ARRAY[0..{unc - 1}] OF R_TRIG; TMR : ARRAY[0..{timed - 1}] OF TON;",
            f"  SRV : ARRAY[0..{fbs - 1}] OF FB_SERVICE;",
            "END_VAR"]

    def arc():
        a, b = rnd.sample(range(places), 2)
        return a, b
    for i in range(unc):
        a, b = arc()
        lines.append(f"TRIG[{i}](CLK := SIG[{i}]);")
        lines.append(f"FAULT[{i}] := FALSE;")
        lines.append(f"IF TRIG[{i}].Q THEN\n  IF M[{a}] >= 1 THEN M[{a}] := M[{a}] - 1; M[{b}] := M[{b}] + 1;\n"
                     f"  ELSE FAULT[{i}] := TRUE; NFAULT := NFAULT + 1; END_IF\nEND_IF")
    for i in range(timed):
        a, b = arc()
        lines.append(f"TMR[{i}](IN := M[{a}] >= 1, PT := T#100ms);")
        lines.append(f"IF TMR[{i}].Q THEN M[{a}] := M[{a}] - 1; M[{b}] := M[{b}] + 1; TMR[{i}](IN := FALSE); END_IF")
    for i in range(ctrl):
        a, b = arc()
        guard = " AND POWER" if i % 3 == 0 else ""
        lines.append(f"REQ[{i}] := FALSE;")
        lines.append(f"IF M[{a}] >= 1{guard} THEN M[{a}] := M[{a}] - 1; M[{b}] := M[{b}] + 1; REQ[{i}] := TRUE; END_IF")
    for i in range(fbs):
        r = i % ctrl
        lines.append(f"IF REQ[{r}] OR SRV[{i}].BUSY THEN SRV[{i}](REQ := REQ[{r}]); END_IF")
    body = "\n".join(lines)
    return SERVICE_FB + "PROGRAM COORD\n" + "\n".join(decl) + "\n" + body + "\nEND_PROGRAM\n"


def large_program(n=1000, seed=2):
    rnd = random.Random(seed)
    lines = []
    for i in range(n):
        a, b = rnd.randrange(n), rnd.randrange(n)
        lines.append(f"IF M[{a}] >= 1 AND M[{b}] >= 1 THEN M[{a}] := M[{a}] - 1; M[{b}] := M[{b}] - 1; "
                     f"M[{(a + 1) % n}] := M[{(a + 1) % n}] + 1; REQ[{i}] := TRUE; END_IF")
    return (f"PROGRAM BIG\nVAR M : ARRAY[0..{n - 1}] OF INT; REQ : ARRAY[0..{n - 1}] OF BOOL; END_VAR\n"
            + "\n".join(lines) + "\nEND_PROGRAM\n")


OOP_PROGRAM = """
INTERFACE I_TRANSITION
  METHOD FIRE : BOOL END_METHOD
END_INTERFACE
FUNCTION_BLOCK FB_NET
VAR_OUTPUT M : ARRAY[0..29] OF INT := [10(1), 20(0)]; END_VAR
END_FUNCTION_BLOCK
FUNCTION_BLOCK FB_TRANSITION IMPLEMENTS I_TRANSITION
VAR_INPUT NET : POINTER TO FB_NET; PRE, POST : INT; END_VAR
VAR_OUTPUT FIRED : BOOL; END_VAR
METHOD FIRE : BOOL
  FIRED := FALSE;
  IF NET^.M[PRE] >= 1 THEN
    NET^.M[PRE] := NET^.M[PRE] - 1; NET^.M[POST] := NET^.M[POST] + 1; FIRED := TRUE;
  END_IF
  FIRE := FIRED;
END_METHOD
END_FUNCTION_BLOCK
PROGRAM OOP
VAR net : FB_NET; tr : ARRAY[0..19] OF FB_TRANSITION; itf : ARRAY[0..19] OF I_TRANSITION; i : INT;
    init : BOOL; n : DINT; END_VAR
IF NOT init THEN
  FOR i := 0 TO 19 DO
    tr[i].NET := ADR(net); tr[i].PRE := i; tr[i].POST := (i * 7 + 3) MOD 30; itf[i] := tr[i];
  END_FOR
  init := TRUE;
END_IF
FOR i := 0 TO 19 DO
  IF itf[i].FIRE() THEN n := n + 1; END_IF
END_FOR
END_PROGRAM
"""


def measure(name, src, program, seconds, inputs_fn=None):
    t0 = time.process_time()
    rt = Runtime(load_project_text(src, f"{name}.st"), program=program)
    compile_s = time.process_time() - t0
    scans = 0
    start = time.process_time()
    deadline = start + seconds
    stmt0 = rt.statements_executed
    while True:
        for _ in range(200):
            rt.scan(inputs_fn(scans) if inputs_fn else None)
            scans += 1
        if time.process_time() >= deadline:
            break
    elapsed = time.process_time() - start
    stmts = (rt.statements_executed - stmt0) / scans
    print(f"{name:<14} {scans / elapsed:>10,.0f} scans/s   {stmts:>7.1f} statements/scan   "
          f"compile {compile_s * 1000:.0f} ms")
    return scans / elapsed


# --------------------------------------------------------------------------- emitted programs
DISTINCT_ROWS = 64


def emitted_nets():
    """The supervised silo cell (shipped FBs, interface-only stand-ins for the rest) and service cells
    of 21 and 999 transitions (bench_codegen.service_cell: request/completion loops)."""
    from bench_codegen import service_cell

    from pn2plc.io import load_net
    from pn2plc.supervisor import synthesize
    return {"silos": (synthesize(load_net(str(ROOT / "examples" / "silos" / "net.yaml"))), 0.05),
            "cell-21": (service_cell(7), 0.05), "cell-999": (service_cell(333), 0.01)}


def measure_emitted(net, density, style, target, scans, seed=1, distinct=DISTINCT_ROWS):
    """(load ms, scans/s), both CPU time: load is building the runtime from the generated files
    (parse, check, compile to Python); a scan is writing that scan's inputs (program inputs as the
    mapping handed to scan(), FB outputs the net reads by write()) and running the program. The
    inputs cycle through ``distinct`` random rows, as a PLC's input image is one buffer: thousands
    of distinct rows of a large net would measure the machine's cache as much as the runtime."""
    from pn2plc.codegen import generate
    from pn2plc.equivalence import EmittedEngine, Options

    options = Options(target=target, style=style)
    project = generate(net, target=target, style=style, alloc=options.alloc)
    start = time.process_time()
    engine = EmittedEngine(net, options, project=project)
    load = time.process_time() - start
    rt = engine.runtime
    rnd = random.Random(seed)
    names = list(net.input_names)
    rows = [{n: rnd.random() < density for n in names} for _ in range(min(scans, distinct))]
    fb_signals = list(engine._fb_signals.items())
    steps = [([(path, row[original]) for original, path in fb_signals],
              {name: row[original] for original, name in engine._inputs.items()}) for row in rows]
    steps = (steps * (scans // len(steps) + 1))[:scans]
    start = time.process_time()
    for writes, inputs in steps:
        for path, value in writes:
            rt.write(path, value)
        rt.scan(inputs)
    return load * 1000, scans / (time.process_time() - start)


def emitted_table(scans, repeats):
    print(f"emitted programs, median of {repeats} runs (CPU time)")
    print(f"{'net':<10}{'style':<6}{'target':<9}{'load ms':>9}{'scans/s':>10}")
    for label, (net, density) in emitted_nets().items():
        n = scans if label != "cell-999" else max(200, scans // 10)
        for style in ("flat", "oop"):
            for target in ("st", "codesys"):
                runs = [measure_emitted(net, density, style, target, n) for _ in range(repeats)]
                load = statistics.median(r[0] for r in runs)
                rate = statistics.median(r[1] for r in runs)
                print(f"{label:<10}{style:<6}{target:<9}{load:>9,.0f}{rate:>10,.0f}", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=2.0, help="per hand-written program")
    ap.add_argument("--scans", type=int, default=20_000, help="per emitted program (a tenth on 999 transitions)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", choices=("hand-written", "emitted"))
    args = ap.parse_args(argv)
    rnd = random.Random(3)
    patterns = [{"SIG": [rnd.random() < 0.3 for _ in range(8)]} for _ in range(64)]
    sig_inputs = {}

    def coord_inputs(k):
        p = patterns[k % 64]
        if not sig_inputs:
            sig_inputs.update({f"SIG[{i}]": None for i in range(8)})
        return {f"SIG[{i}]": p["SIG"][i] for i in range(8)}
    print(f"python {sys.version.split()[0]}")
    if args.only != "emitted":
        print(f"hand-written programs, {args.seconds:.1f} s of CPU time each")
        measure("coordination", coordination_program(), "COORD", args.seconds, coord_inputs)
        measure("coordination0", coordination_program(), "COORD", args.seconds)
        measure("large-1000", large_program(), "BIG", args.seconds)
        measure("oop", OOP_PROGRAM, "OOP", args.seconds)
    if args.only != "hand-written":
        emitted_table(args.scans, args.repeats)


if __name__ == "__main__":
    main()
