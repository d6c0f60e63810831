"""Equivalence: the emitted artefact, executed, against the reference scan engine.

The code generator writes its files; the IEC runtime loads *those files* as a
PLC would and runs them scan by scan; this module drives both engines with the
same inputs and compares markings, request pulses, FAULT flags and the fault
count. It only meets the generated program through ``mapping.json`` (which
variable holds what), so a wrong emitter cannot hide behind shared code.

FB types that the net uses but pn2plc does not ship (the user's own FBs in
CODESYS) are replaced by interface-only stubs for the run: they declare the
pins the program uses and do nothing. Completion events bound to FB outputs
are written into those outputs before each scan, exactly where the program
reads them.
"""

from __future__ import annotations

import itertools
import random
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

from pn2plc.errors import Pn2plcError
from pn2plc.semantics import ReferenceEngine, ScanRecord



@dataclass(frozen=True)
class Options:
    target: str = "st"
    style: str = "flat"
    alloc: str = "static"
    dt_ms: int = 10

    def describe(self) -> str:
        return f"target {self.target}, style {self.style}, alloc {self.alloc}"


class EmittedEngine:
    """The generated program of ``net`` in the embedded runtime, scan by scan."""

    def __init__(self, net, options: Options = Options(), *, project=None, artefact: Path | None = None,
                 extra_files: Mapping[str, bytes] | None = None):
        """``project``: an already generated project (default: generate with ``options``);
        ``artefact``: a folder written by ``pn2plc generate``, run as it is now (e.g. after
        hand edits); ``extra_files``: ST sources of FB types that replace the interface-only
        stubs of external types."""
        from pn2plc.codegen import generate
        from pn2plc.st import Runtime, load_project

        self.net = net
        self.options = options
        self.project = project or generate(net, target=options.target, style=options.style, alloc=options.alloc)
        if artefact is None:
            mapping, emitted = self.project.mapping, dict(self.project.files)
        else:
            mapping, emitted = read_artefact(artefact)
        provided = {name.rsplit(".", 1)[0].upper() for name in (extra_files or {})}
        stubs = external_stubs(self.project.plan)
        provided |= {name.upper() for name in mapping.get("stand_ins", ())}  # the iec file declares its own
        emitted.update({name: text for name, text in stubs.items()
                        if name[len("external_"):].rsplit(".", 1)[0].upper() not in provided})
        emitted.update(extra_files or {})
        self._folder = Path(tempfile.mkdtemp(prefix="pn2plc-run-"))
        try:
            paths = []
            for name, data in sorted(emitted.items()):
                path = self._folder / name
                path.write_bytes(data)
                paths.append(path)
            # "entry" (targets whose program is an FB, s7): the block the PLC runs, and the instance
            # through which it calls the FB, where the paths of mapping.json are
            entry = mapping.get("entry")
            program = entry["program"] if entry else mapping["program"]
            self.runtime = Runtime(load_project(paths), program=program, dt_ms=options.dt_ms)
        finally:
            shutil.rmtree(self._folder, ignore_errors=True)
        _check_mapping_fits(net, mapping, artefact)
        paths = program_paths(net, mapping)
        if entry:
            paths = paths.within(entry["instance"])
        self._inputs, self._fb_signals, self._computed = paths.inputs, paths.fb_signals, paths.computed
        self._read = self.runtime.reader(paths.outputs)
        self._split = paths.split
        self.scan_index = 0

    def scan(self, inputs: Mapping[str, bool]) -> ScanRecord:
        rt = self.runtime
        for original, path in self._fb_signals.items():
            rt.write(path, bool(inputs.get(original, False)))
        rt.scan({name: bool(inputs.get(original, False)) for original, name in self._inputs.items()})
        values = self._read()
        a, b, c = self._split
        record = ScanRecord(
            scan=self.scan_index,
            time_ms=self.scan_index * self.options.dt_ms,
            marking=tuple(int(v) for v in values[:a]),
            requests=tuple(bool(v) for v in values[a:b]),
            faults=tuple(bool(v) for v in values[b:c]),
            fired=(),
            fault_count=int(values[c]),
        )
        self.scan_index += 1
        return record

    def observe(self, inputs: Mapping[str, bool]) -> dict:
        """``inputs`` with the signals that standard FBs compute (``T1.Q``) as the program will
        read them in the next scan: a run fed through here lets timers and counters work, and
        the reference engine sees what the program sees."""
        if not self._computed:
            return dict(inputs)
        return {**inputs, **{text: bool(self.runtime.read(path)) for text, path in self._computed.items()}}

    def snapshot(self):
        return self.runtime.snapshot(), self.scan_index

    def restore(self, state) -> None:
        snap, self.scan_index = state
        self.runtime.restore(snap)

    @staticmethod
    def snapshot_bytes(state) -> int:
        """Memory a snapshot holds of its own (what a search keeping it charges to its budget)."""
        import sys

        from pn2plc.st.state import size_in_bytes

        (records, _time, _count), _scan = state
        return size_in_bytes(records) + 2 * sys.getsizeof((None, None, None))


@dataclass(frozen=True)
class ProgramPaths:
    """Where the program keeps what the equivalence reads and writes (IEC paths from mapping.json)."""

    inputs: dict  # net input -> the program's VAR_INPUT
    fb_signals: dict  # net input read from an FB output (events, guards, switches) -> that output
    computed: dict  # those of them that standard FBs compute (a TON's Q) -> their output
    outputs: list  # markings, requests, FAULT flags, the fault count: a scan's record
    split: tuple  # where the markings, requests and faults of ``outputs`` end

    def within(self, instance: str) -> "ProgramPaths":
        """The same paths reached through ``instance`` (a global instance of the program's FB)."""
        def inside(path):
            return f"{instance}.{path}"

        return ProgramPaths({k: inside(v) for k, v in self.inputs.items()},
                            {k: inside(v) for k, v in self.fb_signals.items()},
                            {k: inside(v) for k, v in self.computed.items()},
                            [inside(v) for v in self.outputs], self.split)


def program_paths(net, mapping: dict) -> ProgramPaths:
    from pn2plc.codegen.standard_fbs import standard_fb

    transitions = mapping["transitions"]
    inputs = {i["original"]: i["name"] for i in mapping["inputs"]}
    fb_signals = {}
    for t in net.transitions:
        for text, key in ((t.input_signal if t.kind == "uncontrollable" else None, "signal"), (t.guard, "guard")):
            source = transitions[t.name].get(key)
            if text and source and source["origin"] == "fb_output":
                fb_signals[text] = source["path"]
    for p in net.places:
        if p.switch and p.switch not in inputs:
            fb_signals[p.switch] = mapping["places"][p.name]["switch"]
    # Outputs of standard FBs (a TON's Q) are computed by the program's own blocks, not by a plant.
    standard = {i["name"].upper() for i in mapping["instances"].values() if standard_fb(i["type"])}
    computed = {text: path for text, path in fb_signals.items() if path.split(".")[0].upper() in standard}
    places = [mapping["places"][p.name]["marking"] for p in net.places]
    requests = [transitions[t.name]["request"] for t in net.transitions if t.kind == "controllable"]
    faults = [transitions[t.name]["fault"] for t in net.transitions if t.kind == "uncontrollable"]
    split = (len(places), len(places) + len(requests), len(places) + len(requests) + len(faults))
    return ProgramPaths(inputs, fb_signals, computed, places + requests + faults + [mapping["fault_count"]], split)


def _check_mapping_fits(net, mapping: dict, artefact) -> None:
    """The artefact must have been generated from this very net (monitor places included)."""
    places = set(mapping.get("places", {}))
    transitions = set(mapping.get("transitions", {}))
    if places != set(net.place_names) or transitions != set(net.transition_names):
        missing = sorted((set(net.place_names) - places) | (set(net.transition_names) - transitions))
        extra = sorted((places - set(net.place_names)) | (transitions - set(net.transition_names)))
        detail = "; ".join(part for part in (
            f"not in the artefact: {', '.join(missing)}" if missing else "",
            f"not in the net: {', '.join(extra)}" if extra else "") if part)
        raise Pn2plcError(f"the artefact was generated from a different net ({detail})",
                          file=str(artefact) if artefact else None)


def artefact_options(folder, dt_ms: int = 10) -> Options:
    """The target, style and allocation a ``pn2plc generate`` output folder was generated with."""
    mapping, _files = read_artefact(folder)
    return Options(target=mapping.get("target", "codesys"), style=mapping.get("style", "flat"),
                   alloc=mapping.get("alloc", "static"), dt_ms=dt_ms)


def read_artefact(folder) -> tuple[dict, dict[str, bytes]]:
    """mapping.json and the emitted files (.xml or .st) of a ``pn2plc generate`` output folder."""
    import json

    folder = Path(folder)
    mapping_file = folder / "mapping.json"
    if not mapping_file.is_file():
        raise Pn2plcError("no mapping.json here: give the folder that 'pn2plc generate' wrote", file=str(folder))
    try:
        mapping = json.loads(mapping_file.read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise Pn2plcError(f"mapping.json is not valid JSON: {exc}", file=str(mapping_file)) from None
    names = mapping.get("files")
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise Pn2plcError("mapping.json lists no code files (written by an older pn2plc? generate again)",
                          file=str(mapping_file))
    files = {}
    for name in names:
        path = folder / name
        if "/" in name or not path.is_file():
            raise Pn2plcError(f"mapping.json lists '{name}', which is not here", file=str(folder))
        files[name] = path.read_bytes()
    return mapping, files


# --- external FB types ------------------------------------------------------------

def external_stubs(plan) -> dict[str, bytes]:
    """One interface-only file per external FB type (and enumerated type) of the plan, for the
    embedded runtime: the stand-ins of :mod:`pn2plc.codegen.stand_ins`, with EXTENDS."""
    from pn2plc.codegen.stand_ins import stand_in_texts

    return {f"external_{name}.st": f"{text}\n".encode()
            for name, text in stand_in_texts(plan, "embedded runtime", extends=True).items()}


# --- verification ------------------------------------------------------------------

RANDOM_SCANS_AT_LEAST = 200
# The default never runs longer: a trace is held in memory whole, and 20 of them at a few thousand
# scans per second of the emitted code already take minutes (a T#1h delay would ask for 1.4 million
# scans per trace). Beyond it, verify says the longest delay does not fit (see delay_note).
RANDOM_SCANS_AT_MOST = 50_000
DELAY_FACTOR = 4  # a random trace lasts several times the longest delay: room to wait for it more than once


def _state(record: ScanRecord) -> dict:
    return {"marking": list(record.marking), "requests": list(record.requests), "faults": list(record.faults),
            "fault_count": record.fault_count}


@dataclass
class Divergence:
    scan: int
    inputs: dict
    reference: dict
    emitted: dict
    history: list = field(default_factory=list)  # the input rows that led to this scan

    def rows(self) -> list[dict]:
        """The inputs of scans 0..scan: replayed from the initial state they reach this divergence."""
        return [*self.history, self.inputs]

    def describe(self, net) -> str:
        lines = [f"scan {self.scan}: the emitted code differs from the reference"]
        on = [k for k, v in self.inputs.items() if v]
        lines.append(f"  inputs TRUE: {', '.join(on) or '(none)'}")
        for what, names in (("marking", [p.name for p in net.places]),
                            ("requests", [t.name for t in net.transitions if t.kind == "controllable"]),
                            ("faults", [t.name for t in net.transitions if t.kind == "uncontrollable"])):
            ref, got = self.reference[what], self.emitted[what]
            diff = [f"{n}: reference {int(a)}, emitted {int(b)}" for n, a, b in zip(names, ref, got) if a != b]
            if diff:
                lines.append(f"  {what}: " + "; ".join(diff))
        if self.reference["fault_count"] != self.emitted["fault_count"]:
            lines.append(f"  fault count: reference {self.reference['fault_count']}, "
                         f"emitted {self.emitted['fault_count']}")
        return "\n".join(lines)


@dataclass
class VerifyResult:
    mode: str  # "random" | "exhaustive"
    options: Options
    cases: int = 0  # scans compared (random) or (state, input combination) pairs (exhaustive)
    runs: int = 0
    scans: int = 0  # scans per random trace
    states: int = 0
    divergence: Divergence | None = None
    seconds: float = 0.0
    fired: set = field(default_factory=set)  # transitions (indices) the reference engine fired
    incomplete: str | None = None  # why the check stopped before it covered everything

    @property
    def passed(self) -> bool:
        return self.divergence is None

    @property
    def complete(self) -> bool:
        return self.incomplete is None

    def never_fired(self, net) -> list[str]:
        return [t.name for i, t in enumerate(net.transitions) if i not in self.fired]

    def coverage(self, net) -> str:
        """``coverage: 5/6 transitions fired (never fired: DRAIN)``, from the reference engine's trace."""
        never = self.never_fired(net)
        total = len(net.transitions)
        text = f"coverage: {total - len(never)}/{total} transitions fired"
        return text + (f" (never fired: {', '.join(never)})" if never else "")


def _same(a: ScanRecord, b: ScanRecord) -> bool:
    return (a.marking == b.marking and a.requests == b.requests and a.faults == b.faults
            and a.fault_count == b.fault_count)


def _delays(net) -> list[tuple[str, int]]:
    """(what, milliseconds) of every delay the coordination waits for: timed transitions, and the
    PT of standard timer instances (a completion on a TON's Q comes PT after its request)."""
    from pn2plc.codegen.literals import parameter_literal
    from pn2plc.codegen.standard_fbs import standard_fb

    delays = [(t.name, t.delay_ms) for t in net.transitions if t.kind == "timed"]
    for name, spec in net.instances.items():
        standard = standard_fb(spec.get("type"))
        if standard is None or "PT" not in {pin.name for pin in standard.pins}:
            continue
        for key, value in spec.items():
            if key.upper() != "PT":
                continue
            literal = parameter_literal(value)  # the validation has refused any other value
            if literal.type in ("TIME", "LTIME") and isinstance(literal.value, int):
                delays.append((f"{name}.PT", literal.value))
    return delays


def longest_delay_scans(net, dt_ms: int) -> int:
    """The longest delay of the net (see _delays), in scans (0 without any)."""
    return max((-(-ms // dt_ms) for _what, ms in _delays(net)), default=0)


def random_trace_scans(net, dt_ms: int) -> int:
    """Scans per random trace, sized from the net: long enough to wait out its longest delay
    several times, plus a scan per transition for the depth of the sequences that lead there;
    at most RANDOM_SCANS_AT_MOST."""
    wanted = DELAY_FACTOR * longest_delay_scans(net, dt_ms) + len(net.transitions)
    return min(RANDOM_SCANS_AT_MOST, max(RANDOM_SCANS_AT_LEAST, wanted))


def delay_note(net, dt_ms: int, scans: int) -> str | None:
    """What to do when a trace of ``scans`` scans cannot wait out the net's longest delay once."""
    longest = longest_delay_scans(net, dt_ms)
    if longest < scans:
        return None
    slowest, _ms = max(_delays(net), key=lambda delay: delay[1])
    return (f"the longest delay ({slowest}, {longest:,} scans of {dt_ms} ms) does not fit a trace of "
            f"{scans:,} scans: it cannot fire in this check; give --scans or a longer --dt")


def _densities(net, dt_ms: int) -> tuple[float, ...]:
    """Chances of an input being TRUE in a scan, one drawn per trace. A timed net also gets slow
    traces, whose events come about once per two longest delays: at the usual densities an event
    every few scans would move the token before a long timer elapses."""
    longest = longest_delay_scans(net, dt_ms)
    usual = (0.05, 0.2, 0.5)
    return usual + (min(0.05, 1 / (2 * longest)),) if longest else usual


def random_rows(net, scans: int, rng: random.Random, density: float = 0.3) -> list[dict]:
    names = list(net.input_names)
    return [{n: rng.random() < density for n in names} for _ in range(scans)]


def verify_random(net, options: Options = Options(), runs: int = 20, scans: int | None = None, seed: int = 0,
                  engine_factory=None, budget=None) -> VerifyResult:
    """Both engines on ``runs`` random input traces (of ``random_trace_scans`` scans by default);
    stops at the first divergent scan. A trace is held whole (its rows are a counterexample's),
    so one that does not fit ``budget`` (a MemoryBudget, default 2 GiB) is refused before it runs."""
    import sys
    import time

    from pn2plc.analysis.budget import BudgetExceeded, MemoryBudget, format_size

    start = time.perf_counter()
    scans = random_trace_scans(net, options.dt_ms) if scans is None else scans
    # a row: a dict of the inputs (its values are the shared True and False), its list slot and the
    # slot of the copy a divergence takes
    row_bytes = sys.getsizeof(dict.fromkeys(net.input_names, False)) + 2 * LIST_SLOT_BYTES
    try:
        (MemoryBudget() if budget is None else budget).charge(scans * row_bytes, "a random trace")
    except BudgetExceeded as stop:
        raise Pn2plcError(f"a random trace of {scans:,} scans holds about {format_size(scans * row_bytes)} "
                          f"of inputs, more than the memory budget of {format_size(stop.limit)}: give fewer "
                          f"--scans or raise --max-memory") from None
    densities = _densities(net, options.dt_ms)
    result = VerifyResult("random", options, scans=scans)
    make = engine_factory or (lambda: EmittedEngine(net, options))
    prototype = make()
    initial = prototype.snapshot()
    for run in range(runs):
        rng = random.Random(seed * 1_000_003 + run)
        rows = random_rows(net, scans, rng, density=rng.choice(densities))
        reference = ReferenceEngine(net, dt_ms=options.dt_ms)
        prototype.restore(initial)
        for k, row in enumerate(rows):
            if hasattr(prototype, "observe"):  # standard FBs run: their outputs are not random
                row = rows[k] = prototype.observe(row)
            want, got = reference.scan(row), prototype.scan(row)
            result.cases += 1
            result.fired.update(want.fired)
            if not _same(want, got):
                result.divergence = Divergence(k, row, _state(want), _state(got), rows[:k])
                result.runs = run + 1
                result.seconds = time.perf_counter() - start
                return result
        result.runs = run + 1
    result.seconds = time.perf_counter() - start
    return result


def _reference_key(engine: ReferenceEngine) -> tuple:
    """The state without the clock and the fault counter: timers as time elapsed (capped)."""
    marking, memory, starts, scan, _faults = engine.state()
    now = scan * engine.dt_ms
    delays = [engine.net.transitions[t].delay_ms for t in engine._timers]
    timers = tuple(None if s is None else min(now - s, d) for s, d in zip(starts, delays))
    return marking, memory, timers


def held_inputs(net) -> list[str]:
    """Inputs that are levels (guards, switches, level conditions): they stay as set between events."""
    pulses = {t.input_signal for t in net.transitions if t.kind == "uncontrollable" and t.edge == "rising"}
    levels = {t.input_signal for t in net.transitions if t.kind == "uncontrollable" and t.edge == "level"}
    return [n for n in net.input_names if n not in pulses or n in levels]


def _deep_size(value, seen=None) -> int:
    """Bytes of a value made of tuples, lists, dicts, sets and scalars (shared parts counted once;
    True, False and None cost nothing; every int is counted: markings and timers grow)."""
    import sys

    seen = set() if seen is None else seen
    if id(value) in seen or value is None or type(value) is bool:
        return 0
    seen.add(id(value))
    size = sys.getsizeof(value)
    if isinstance(value, dict):
        size += sum(_deep_size(k, seen) + _deep_size(v, seen) for k, v in value.items())
    elif isinstance(value, (tuple, list, set, frozenset)):
        size += sum(_deep_size(v, seen) for v in value)
    return size


SET_SLOT_BYTES = 48  # a set entry (hash, key) is 16 bytes, in a table kept at most 3/5 full that grows 2x-4x
LIST_SLOT_BYTES = 8


class _SearchLimit(Exception):
    """verify_exhaustive reached its state or case limit: it stops and says so (``advice``: what to do)."""

    def __init__(self, message: str, advice: str):
        super().__init__(message)
        self.advice = advice


def input_combinations(count: int) -> str:
    """How many combinations ``count`` inputs have, as a person reads it: ``8,192``, or ``2^870``."""
    return f"{2 ** count:,}" if count <= 24 else f"2^{count}"


def verify_exhaustive(net, options: Options = Options(), max_states: int = 10_000, max_cases: int = 5_000_000,
                      engine_factory=None, budget=None) -> VerifyResult:
    """Every reachable state against every combination of inputs.

    A state is what both engines hold between events: the marking, the timers,
    the levels held on guards and switches, and the edge memories after a quiet
    scan (event signals back to FALSE). From each state every combination of
    the net's inputs is applied for one scan, held for a second scan (no new
    edge: this is what catches edge-detection faults) and released by a quiet
    scan (events FALSE, levels kept); all three scans are compared, and the
    state after the release is a successor. So every marking reached this way
    meets every combination of input events. (With level-triggered or timed
    transitions, states reached only by releasing an event after one scan are
    not explored; the random check covers those sequences.)

    ``budget`` (a MemoryBudget; default 2 GiB) is charged, in bytes, for every
    reached state (its key and the way to it) and for every pending one (both
    engines' saved states). When it, ``max_states`` or ``max_cases`` is
    reached the search stops: the result is incomplete (``incomplete`` says
    what was not covered), not a divergence.
    """
    import sys
    import time

    from pn2plc.analysis.budget import BudgetExceeded, MemoryBudget

    budget = MemoryBudget() if budget is None else budget
    start = time.perf_counter()
    names = list(net.input_names)
    held = set(held_inputs(net))
    combos = 2 ** len(names)
    result = VerifyResult("exhaustive", options)
    emitted = (engine_factory or (lambda: EmittedEngine(net, options)))()
    ref = ReferenceEngine(net, dt_ms=options.dt_ms)
    emitted_bytes = getattr(emitted, "snapshot_bytes", _deep_size)

    def settle(row):
        return {n: (row[n] if n in held else False) for n in names}

    def key(engine, levels):
        return _reference_key(engine), tuple(levels[n] for n in names if n in held)

    # The way to a state is a chain of nodes (parent, input values): each node stands for the three
    # scans of one step (the events, held, released), so a state costs one node, not its whole history.
    def path(node) -> list[dict]:
        steps = []
        while node[0] is not None:
            steps.append(node[1])
            node = node[0]
        rows = [quiet]
        for values in reversed(steps):
            row = dict(zip(names, values))
            rows += [row, row, settle(row)]
        return rows

    def check(inputs, node, extra, got=None):
        want, got = ref.scan(inputs), emitted.scan(inputs) if got is None else got
        result.cases += 1
        result.fired.update(want.fired)
        if _same(want, got):
            return None
        history = [] if node is None else path(node) + extra
        return Divergence(want.scan, inputs, _state(want), _state(got), history)

    def finish():
        result.seconds = time.perf_counter() - start
        return result

    quiet = settle({n: False for n in names})
    result.divergence = check(quiet, None, [])  # scan 0 fires what the initial marking enables
    if result.divergence is not None:
        return finish()
    root = (None, None)
    first = (ref.state(), emitted.snapshot(), root)
    # Bytes per reached state: its key and its slot in the set, its node (and the input values it
    # holds); per pending state besides: both engines' saved states and the frontier entry. Measured
    # on the first state: the saved states have the same shape in every state.
    per_state = (_deep_size(key(ref, quiet)) + SET_SLOT_BYTES + sys.getsizeof(root)
                 + sys.getsizeof(tuple(names)))  # a node's input values: a tuple as long as the names
    per_pending = _deep_size(first[0]) + emitted_bytes(first[1]) + sys.getsizeof(first) + LIST_SLOT_BYTES
    frontier = [first]
    seen = {key(ref, quiet)}
    expanding = False  # stopped in the middle of a state's input combinations
    # An engine with ``expand`` (the native one) runs a slice of a state's combinations in one exchange
    # and keeps their successors in scratch space of its own, which the budget is charged for.
    expand = getattr(emitted, "expand", None)
    chunk = getattr(emitted, "expand_chunk", 1)
    try:
        budget.charge(per_state + per_pending + getattr(emitted, "scratch_bytes", 0), "reached states")
        while frontier:
            ref_state, emitted_state, node = frontier.pop()
            if (result.states + 1) * combos > max_cases:
                raise _SearchLimit(f"the case limit of {max_cases:,} was reached", "use the random check")
            result.states += 1
            expanding = True
            combinations = itertools.product((False, True), repeat=len(names))
            while slice_ := list(itertools.islice(combinations, chunk)):
                rows = [dict(zip(names, values)) for values in slice_]
                # the events, held (no new edge), released
                ran = expand(emitted_state, [(row, row, settle(row)) for row in rows]) if expand else None
                for k, (values, row) in enumerate(zip(slice_, rows)):
                    after = settle(row)
                    ref.set_state(ref_state)
                    if ran is None:
                        emitted.restore(emitted_state)
                    for j, (inputs, extra) in enumerate(((row, []), (row, [row]), (after, [row, row]))):
                        divergence = check(inputs, node, extra, None if ran is None else ran[k][j])
                        if divergence is not None:
                            result.divergence = divergence
                            return finish()
                    state_key = key(ref, after)
                    if state_key not in seen:
                        if len(seen) >= max_states:
                            raise _SearchLimit(f"the state limit of {max_states:,} was reached", "raise --max-states")
                        budget.charge(per_state + per_pending, "reached states")
                        seen.add(state_key)
                        frontier.append((ref.state(), emitted.keep(k) if ran else emitted.snapshot(), (node, values)))
            expanding = False
            budget.release(per_pending)  # its saved states are let go now
    except (BudgetExceeded, _SearchLimit) as stop:
        advice = stop.advice if isinstance(stop, _SearchLimit) else "raise --max-memory"
        tried = f"{result.states - expanding} of {len(seen)} reached states were tried under all " \
                f"{input_combinations(len(names))} input combinations" \
                + (" and one under some of them" if expanding else "")
        result.incomplete = (f"{stop}: {tried}; the other states and everything beyond them were not "
                             f"checked ({advice})")
    return finish()


def junit_xml(net_name: str, results: Sequence[VerifyResult], net) -> bytes:
    """A JUnit report: one test case per verification. A divergence is a failure; a check that
    stopped at a limit is skipped (nothing wrong found, not everything checked). Each case carries
    its coverage and completeness as properties and in its system-out."""
    from lxml import etree

    failures = sum(not r.passed for r in results)
    skipped = sum(r.passed and not r.complete for r in results)
    suite = etree.Element("testsuite", name=f"pn2plc verify {net_name}", tests=str(len(results)),
                          failures=str(failures), errors="0", skipped=str(skipped),
                          time=f"{sum(r.seconds for r in results):.3f}")
    for r in results:
        case = etree.SubElement(suite, "testcase", classname=f"pn2plc.verify.{net_name}",
                                name=f"{r.mode} ({r.options.describe()}): {r.cases} cases",
                                time=f"{r.seconds:.3f}")
        never = r.never_fired(net)
        properties = etree.SubElement(case, "properties")
        for name, value in (("transitions", len(net.transitions)),
                            ("transitions_fired", len(net.transitions) - len(never)),
                            ("never_fired", " ".join(never)),
                            ("complete", "true" if r.complete else "false")):
            etree.SubElement(properties, "property", name=name, value=str(value))
        if not r.passed:
            failure = etree.SubElement(case, "failure", message=f"divergence at scan {r.divergence.scan}")
            failure.text = r.divergence.describe(net)
        elif not r.complete:
            etree.SubElement(case, "skipped", message=f"incomplete: {r.incomplete}")
        etree.SubElement(case, "system-out").text = r.coverage(net) + (
            "" if r.complete else f"\nincomplete: {r.incomplete}")
    return etree.tostring(suite, xml_declaration=True, encoding="UTF-8", pretty_print=True)
