"""Equivalence: the emitted artefact, executed, against the reference scan engine.

The code generator writes its files; the IEC runtime loads *those files* as a
PLC would and runs them scan by scan; this module drives both engines with the
same inputs, restarts and cycle times and compares markings, request pulses,
FAULT flags, latched faults, FAULT_ACTIVE, RESET_REFUSED and the fault count.
It only meets the generated program through ``mapping.json`` (which variable
holds what), so a wrong emitter cannot hide behind shared code.

FB types that the net uses but pn2plc does not ship (the user's own FBs in
CODESYS) are replaced by interface-only stubs for the run: they declare the
pins the program uses and do nothing. Completion events bound to FB outputs,
and whether an FB runs a service (its NSERVICES, 1 or 0), are written into
those outputs before each scan, exactly where the program reads them.
"""

from __future__ import annotations

import itertools
import math
import random
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

from pn2plc.errors import Pn2plcError
from pn2plc.model.handshakes import running_input
from pn2plc.semantics import DEFAULT_RETAIN, ReferenceEngine, ScanRecord, nservices_input, running_inputs
from pn2plc.trace import DT, RESTART, TraceColumns, default_value



@dataclass(frozen=True)
class Options:
    target: str = "st"
    style: str = "flat"
    alloc: str = "static"
    dt_ms: int = 10
    retain: str = DEFAULT_RETAIN
    reset_while_running: bool = False

    def describe(self) -> str:
        text = f"target {self.target}, style {self.style}, alloc {self.alloc}"
        if self.retain != DEFAULT_RETAIN:
            text += f", retain {self.retain}"
        return text + (", reset while running" if self.reset_while_running else "")

    def reference(self, net) -> ReferenceEngine:
        """The reference engine of the contract these options generate code for."""
        return ReferenceEngine(net, dt_ms=self.dt_ms, retain=self.retain,
                               reset_while_running=self.reset_while_running)


def running_instances(net) -> list[str]:
    """The FB instances whose NSERVICES or busy output the program reads (RESET waits for them), as
    named in the net."""
    from pn2plc.codegen.plan import plan_net

    return [i.original for i in plan_net(net).instances if i.running]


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
        self.project = project or generate(net, target=options.target, style=options.style, alloc=options.alloc,
                                           retain=options.retain, reset_while_running=options.reset_while_running)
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
        paths = program_paths(net, mapping, artefact)
        if entry:
            paths = paths.within(entry["instance"])
        self.paths = paths
        # the program's VAR_INPUTs: the net's and the control inputs (ENABLE is TRUE when not given)
        self._inputs = [(original, name, default_value(original))
                        for original, name in (*paths.inputs.items(), *paths.controls.items())]
        self._fb_signals, self._computed = paths.fb_signals, paths.computed
        self._running = paths.running
        self._unread_running = [name for name in running_inputs(net) if name not in paths.running]
        self._read = self.runtime.reader(paths.outputs)
        self.scan_index = 0
        self.time_ms = 0

    def scan(self, inputs: Mapping[str, bool], dt_ms: int | None = None) -> ScanRecord:
        rt = self.runtime
        for original, path in self._fb_signals.items():
            rt.write(path, bool(inputs.get(original, False)))
        for original, path in self._running.items():  # the stand-in's (or the FB's) NSERVICES as 1 or 0, or busy
            value = bool(inputs.get(original, False))
            rt.write(path, value if original in self.paths.busy else int(value))
        for name in self._unread_running:
            if inputs.get(name):
                raise Pn2plcError(f"input {name}: the program does not read that instance's NSERVICES "
                                  f"(it reports no services), so it cannot say a service runs")
        rt.scan({name: bool(inputs.get(original, default)) for original, name, default in self._inputs},
                dt_ms=dt_ms)
        if self.scan_index:
            self.time_ms += self.options.dt_ms if dt_ms is None else dt_ms
        record = self.paths.record(self._read(), self.scan_index, self.time_ms)
        self.scan_index += 1
        return record

    def restart(self, kind: str) -> None:
        """The PLC restarts the program (``warm`` or ``cold``) before the next scan."""
        self.runtime.restart(kind)

    def observe(self, inputs: Mapping[str, bool]) -> dict:
        """``inputs`` with the signals that standard FBs compute (``T1.Q``) as the program will
        read them in the next scan: a run fed through here lets timers and counters work, and
        the reference engine sees what the program sees."""
        if not self._computed:
            return dict(inputs)
        return {**inputs, **{text: bool(self.runtime.read(path)) for text, path in self._computed.items()}}

    def snapshot(self):
        return self.runtime.snapshot(), self.scan_index, self.time_ms

    def restore(self, state) -> None:
        snap, self.scan_index, self.time_ms = state
        self.runtime.restore(snap)

    @staticmethod
    def snapshot_bytes(state) -> int:
        """Memory a snapshot holds of its own (what a search keeping it charges to its budget)."""
        import sys

        from pn2plc.st.state import size_in_bytes

        (records, *_clock), _scan, _time = state
        return size_in_bytes(records) + 2 * sys.getsizeof((None, None, None))


@dataclass(frozen=True)
class ProgramPaths:
    """Where the program keeps what the equivalence reads and writes (IEC paths from mapping.json)."""

    inputs: dict  # net input -> the program's VAR_INPUT
    fb_signals: dict  # net input read from an FB output (events, guards, switches) -> that output
    computed: dict  # those of them that standard FBs compute (a TON's Q) -> their output
    outputs: list  # markings, requests, FAULT flags, latched faults, the fault count, FAULT_ACTIVE, RESET_REFUSED
    split: tuple  # where the markings, requests, faults and latched faults of ``outputs`` end
    controls: dict = field(default_factory=dict)  # ENABLE, RESET, ACK -> the program's VAR_INPUT
    running: dict = field(default_factory=dict)  # "<instance>.NSERVICES" or its busy output -> its path
    busy: frozenset = frozenset()  # those of ``running`` that are BOOL busy outputs (NSERVICES: an INT)

    def within(self, instance: str) -> "ProgramPaths":
        """The same paths reached through ``instance`` (a global instance of the program's FB)."""
        def inside(path):
            return f"{instance}.{path}"

        return ProgramPaths({k: inside(v) for k, v in self.inputs.items()},
                            {k: inside(v) for k, v in self.fb_signals.items()},
                            {k: inside(v) for k, v in self.computed.items()},
                            [inside(v) for v in self.outputs], self.split,
                            {k: inside(v) for k, v in self.controls.items()},
                            {k: inside(v) for k, v in self.running.items()}, self.busy)

    @property
    def width(self) -> int:
        return len(self.outputs)

    def record(self, values: Sequence, scan: int, time_ms: int) -> ScanRecord:
        """A scan's record from the values of ``outputs`` (in their order)."""
        a, b, c, d = self.split
        return ScanRecord(scan=scan, time_ms=time_ms, marking=tuple(int(v) for v in values[:a]),
                          requests=tuple(bool(v) for v in values[a:b]), faults=tuple(bool(v) for v in values[b:c]),
                          fired=(), fault_count=int(values[d]), latched=tuple(bool(v) for v in values[c:d]),
                          fault_active=bool(values[d + 1]), reset_refused=bool(values[d + 2]),
                          pins=tuple(bool(v) for v in values[d + 3:]))


# mapping.json of a program with the control inputs, latched faults and separated request pins
CONTRACT_KEYS = ("controls", "latched", "fault_active", "reset_refused", "pins")


def program_paths(net, mapping: dict, artefact=None) -> ProgramPaths:
    """The paths of ``mapping``; one without the control inputs and the latched faults (an artefact
    generated before they existed) is refused: its program cannot keep today's contract."""
    from pn2plc.codegen.standard_fbs import standard_fb

    missing = [key for key in CONTRACT_KEYS if key not in mapping]
    if missing:
        raise Pn2plcError(f"mapping.json has no {', '.join(missing)}: the artefact was generated by an older "
                          f"pn2plc, whose program keeps an older contract (no latched faults, RESET or ACK, or "
                          f"request pins that are not separated): generate it again",
                          file=str(Path(artefact) / "mapping.json") if artefact else None)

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
    latched = [mapping["latched"][t.name] for t in net.transitions if t.kind == "uncontrollable"]
    split = tuple(itertools.accumulate(len(part) for part in (places, requests, faults, latched)))
    pins = [mapping["pins"][name]["last"] for name in TraceColumns.for_net(net).pins]
    outputs = places + requests + faults + latched + [mapping["fault_count"], mapping["fault_active"],
                                                      mapping["reset_refused"]] + pins
    running = {nservices_input(name): entry["nservices"] for name, entry in mapping["instances"].items()
               if entry.get("nservices")}
    busy = {running_input(name, net.instances.get(name)): entry["busy"]
            for name, entry in mapping["instances"].items() if entry.get("busy")}
    return ProgramPaths(inputs, fb_signals, computed, outputs, split, dict(mapping["controls"]),
                        {**running, **busy}, frozenset(busy))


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
                   alloc=mapping.get("alloc", "static"), dt_ms=dt_ms,
                   retain=mapping.get("retain", DEFAULT_RETAIN),
                   reset_while_running=bool(mapping.get("reset_while_running", False)))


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
            "latched": list(record.latched), "fault_count": record.fault_count,
            "fault_active": record.fault_active, "reset_refused": record.reset_refused, "pins": list(record.pins)}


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
        if self.inputs.get(RESTART):
            lines.append(f"  a {self.inputs[RESTART]} restart before this scan")
        if self.inputs.get(DT):
            lines.append(f"  cycle time {self.inputs[DT]} ms")
        on = [k for k, v in self.inputs.items() if v is True]
        lines.append(f"  inputs TRUE: {', '.join(on) or '(none)'}")
        uncontrollable = [t.name for t in net.transitions if t.kind == "uncontrollable"]
        for what, names in (("marking", [p.name for p in net.places]),
                            ("requests", [t.name for t in net.transitions if t.kind == "controllable"]),
                            ("faults", uncontrollable), ("latched", uncontrollable)):
            ref, got = self.reference[what], self.emitted[what]
            diff = [f"{n}: reference {int(a)}, emitted {int(b)}" for n, a, b in zip(names, ref, got) if a != b]
            if diff:
                lines.append(f"  {what}: " + "; ".join(diff))
        for key, what in (("fault_count", "fault count"), ("fault_active", "FAULT_ACTIVE"),
                          ("reset_refused", "RESET_REFUSED")):
            if self.reference[key] != self.emitted[key]:
                lines.append(f"  {what}: reference {int(self.reference[key])}, emitted {int(self.emitted[key])}")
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
    restarts: dict = field(default_factory=lambda: {"warm": 0, "cold": 0})  # restarts applied, by kind
    cycle_times: tuple = ()  # (shortest, longest) cycle time of the scans compared, ms
    combinations: str = ""  # input combinations tried from each state (exhaustive), as a person reads it
    note: str | None = None  # what the check did not cover by design (e.g. restarts on an executor)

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

    def restart_coverage(self) -> str:
        """``restarts: 12 warm, 9 cold; cycle times 7..13 ms``."""
        text = f"restarts: {self.restarts['warm']} warm, {self.restarts['cold']} cold"
        if self.cycle_times:
            low, high = self.cycle_times
            text += f"; cycle time {low} ms" if low == high else f"; cycle times {low}..{high} ms"
        return text


def _same(a: ScanRecord, b: ScanRecord) -> bool:
    return (a.marking == b.marking and a.requests == b.requests and a.faults == b.faults
            and a.fault_count == b.fault_count and a.latched == b.latched and a.fault_active == b.fault_active
            and a.reset_refused == b.reset_refused and a.pins == b.pins)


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


ENABLE_DROP, ENABLE_BACK = 0.02, 0.2  # per scan: ENABLE falls, comes back (FALSE about a tenth of the time)
RESET_CHANCE, ACK_CHANCE = 0.01, 0.05  # per scan: an operator presses RESET, ACK
RUNNING_TOGGLE = 0.1  # per scan: an FB starts or ends running a service
RESTARTS_PER_TRACE = (1, 3)


def cycle_range(dt_ms: int, jitter: float) -> tuple[int, int]:
    """The cycle times within ``jitter`` (a fraction) of ``dt_ms``, whole ms, at least 1."""
    low = max(1, math.ceil(dt_ms * (1 - jitter)))
    return low, max(low, math.floor(dt_ms * (1 + jitter)))


def random_rows(net, scans: int, rng: random.Random, density: float = 0.3, *, running: Sequence[str] = (),
                controls: bool = False, restarts: bool = False, jitter: float = 0.0,
                dt_ms: int = 10) -> list[dict]:
    """Random input rows: the net's inputs TRUE with ``density``; with ``controls`` also ENABLE
    (mostly TRUE, dropping for stretches), RESET and ACK presses and the ``running`` inputs
    (``<instance>.NSERVICES``, held for stretches); with ``restarts`` a few warm and cold restarts
    at random scans; with ``jitter`` each scan's cycle time uniformly within it of ``dt_ms``."""
    names = list(net.input_names)
    rows = [{n: rng.random() < density for n in names} for _ in range(scans)]
    if controls:
        enable, busy = True, dict.fromkeys(running, False)
        for row in rows:
            enable = rng.random() >= ENABLE_DROP if enable else rng.random() < ENABLE_BACK
            row.update(ENABLE=enable, RESET=rng.random() < RESET_CHANCE, ACK=rng.random() < ACK_CHANCE)
            for name in busy:
                busy[name] ^= rng.random() < RUNNING_TOGGLE
            row.update(busy)
    if restarts and scans > 1:
        for k in rng.sample(range(1, scans), min(scans - 1, rng.randint(*RESTARTS_PER_TRACE))):
            rows[k][RESTART] = rng.choice(("warm", "cold"))
    if jitter:
        low, high = cycle_range(dt_ms, jitter)
        for row in rows[1:]:
            row[DT] = rng.randint(low, high)
    return rows


SPURIOUS_PER_SCAN = 0.02  # in a plausible trace: the chance of a scan with a signal no transition can take


def _listeners(net) -> dict[str, list[int]]:
    """Each event or condition signal and the uncontrollable transitions that read it."""
    listeners: dict[str, list[int]] = {}
    for t, transition in enumerate(net.transitions):
        if transition.kind == "uncontrollable":
            listeners.setdefault(transition.input_signal, []).append(t)
    return listeners


def _plausible(row: dict, reference: ReferenceEngine, listeners: dict, rng: random.Random) -> dict:
    """``row`` with the signals that no listener could take in the reference's marking mostly
    FALSE: the plant completes what runs. Every fourth trace is left free, so that spurious events
    (FAULTs, and under ``on_fault: hold`` the cell held until ACK) are checked too; a trace of
    free events on a large net faults nearly every scan and, held, starts no work."""
    keep = SPURIOUS_PER_SCAN / max(1, len(listeners))
    return {**row, **{signal: False for signal, ts in listeners.items()
                      if row.get(signal) and not any(reference.enabled(t) for t in ts) and rng.random() >= keep}}


def _running_inputs(engine, net) -> list[str]:
    """The ``<instance>.NSERVICES`` (or busy) inputs the engine's program reads."""
    paths = getattr(engine, "paths", None)
    if paths is not None:
        return list(paths.running)
    return [running_input(name, net.instances[name]) for name in running_instances(net)]


def verify_random(net, options: Options = Options(), runs: int = 20, scans: int | None = None, seed: int = 0,
                  engine_factory=None, budget=None, jitter: float = 0.0, controls: bool = True) -> VerifyResult:
    """Both engines on ``runs`` random input traces (of ``random_trace_scans`` scans by default);
    stops at the first divergent scan. With ``controls`` the traces also draw ENABLE, RESET, ACK,
    running services and restarts (random_rows); ``jitter`` (a fraction of ``options.dt_ms``)
    varies the cycle time scan by scan. A trace is held whole (its rows are a counterexample's),
    so one that does not fit ``budget`` (a MemoryBudget, default 2 GiB) is refused before it runs."""
    import sys
    import time

    from pn2plc.analysis.budget import BudgetExceeded, MemoryBudget, format_size

    start = time.perf_counter()
    scans = random_trace_scans(net, options.dt_ms) if scans is None else scans
    make = engine_factory or (lambda: EmittedEngine(net, options))
    prototype = make()
    restarts = controls and getattr(prototype, "can_restart", True)
    if jitter and not getattr(prototype, "can_vary_cycle", True):
        raise Pn2plcError("this executor runs every scan at the fixed --dt: --jitter needs the embedded runtime")
    running = _running_inputs(prototype, net) if controls else []
    # a row: a dict of the inputs (its values are the shared True and False), its list slot and the
    # slot of the copy a divergence takes
    sample = {**dict.fromkeys([*net.input_names, "ENABLE", "RESET", "ACK", *running], False), RESTART: "warm", DT: 10}
    row_bytes = sys.getsizeof(sample) + 2 * LIST_SLOT_BYTES
    try:
        (MemoryBudget() if budget is None else budget).charge(scans * row_bytes, "a random trace")
    except BudgetExceeded as stop:
        raise Pn2plcError(f"a random trace of {scans:,} scans holds about {format_size(scans * row_bytes)} "
                          f"of inputs, more than the memory budget of {format_size(stop.limit)}: give fewer "
                          f"--scans or raise --max-memory") from None
    densities = _densities(net, options.dt_ms)
    result = VerifyResult("random", options, scans=scans)
    if controls and not restarts:
        result.note = "restarts were not drawn: this executor cannot restart the program"
    observe = getattr(prototype, "observe", None)  # standard FBs run: their outputs are not random
    initial = prototype.snapshot()
    listeners = _listeners(net)
    low = high = None
    for run in range(runs):
        rng = random.Random(seed * 1_000_003 + run)
        rows = random_rows(net, scans, rng, density=rng.choice(densities), running=running, controls=controls,
                           restarts=restarts, jitter=jitter, dt_ms=options.dt_ms)
        plausible = run % 4 != 3  # every fourth trace is free
        reference = options.reference(net)
        prototype.restore(initial)
        for k, row in enumerate(rows):
            if plausible:
                row = rows[k] = _plausible(row, reference, listeners, rng)
            kind = row.get(RESTART)
            if kind:
                reference.restart(kind)
                prototype.restart(kind)
                result.restarts[kind] += 1
            if observe is not None:
                row = rows[k] = observe(row)
            dt = row.get(DT)
            want = reference.scan(row, dt_ms=dt)
            got = prototype.scan(row) if dt is None else prototype.scan(row, dt_ms=dt)
            if k:
                cycle = dt or options.dt_ms
                low, high = min(cycle, low or cycle), max(cycle, high or cycle)
            result.cases += 1
            result.fired.update(want.fired)
            if not _same(want, got):
                result.divergence = Divergence(k, row, _state(want), _state(got), rows[:k])
                break
        result.runs = run + 1
        if result.divergence is not None:
            break
    result.cycle_times = () if low is None else (low, high)
    result.seconds = time.perf_counter() - start
    return result


def _reference_key(engine: ReferenceEngine) -> tuple:
    """The state without the clock, the fault counter and which faults are latched (only whether
    one is: FAULT_ACTIVE): timers as time elapsed (capped)."""
    marking, memory, starts, _scan, now, _count, latched, first, pins, held = engine.state()
    delays = [engine.net.transitions[t].delay_ms for t in engine._timers]
    timers = tuple(None if s is None else min(now - s, d) for s, d in zip(starts, delays))
    return marking, memory, timers, bool(latched), first, pins, held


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


RUNNING = "<a service runs>"  # the exhaustive check's one dimension for every <instance>.NSERVICES


def exhaustive_dimensions(net, running: Sequence[str]) -> list[str]:
    """The inputs verify_exhaustive combines: the net's, ENABLE, RESET, ACK, and one dimension that
    sets every running input at once (when the program reads any)."""
    return [*net.input_names, "ENABLE", "RESET", "ACK", *([RUNNING] if running else [])]


def exhaustive_combinations(names: Sequence[str]):
    """Every combination of ``names``, but a service running only with RESET TRUE: it only decides
    whether a RESET edge is taken."""
    combinations = itertools.product((False, True), repeat=len(names))
    if RUNNING not in names:
        return combinations
    running, reset = names.index(RUNNING), names.index("RESET")
    return (values for values in combinations if values[reset] or not values[running])


@dataclass(frozen=True)
class ExhaustiveInputs:
    """The input rows verify_exhaustive applies: ``names`` are its dimensions (exhaustive_dimensions),
    ``running`` the inputs its "a service runs" dimension sets, ``held`` the levels a state keeps
    between events (guards, switches, level conditions, ENABLE)."""

    names: tuple[str, ...]
    running: tuple[str, ...]
    held: frozenset[str]

    @classmethod
    def of(cls, net, engine=None) -> "ExhaustiveInputs":
        running = _running_inputs(engine, net)
        return cls(tuple(exhaustive_dimensions(net, running)), tuple(running),
                   frozenset(held_inputs(net)) | {"ENABLE"})

    def combinations(self):
        return exhaustive_combinations(self.names)

    def row(self, values) -> dict:
        """The scan's inputs for one combination's values."""
        row = dict(zip(self.names, values))
        busy = row.pop(RUNNING, False)
        row.update(dict.fromkeys(self.running, busy))
        return row

    def settle(self, row) -> dict:
        """The quiet scan after ``row``: events FALSE, levels kept."""
        return {**{n: (row[n] if n in self.held else False) for n in self.names if n != RUNNING},
                **dict.fromkeys(self.running, False)}

    def quiet(self) -> dict:
        return self.settle({**dict.fromkeys(self.names, False), "ENABLE": True})

    def first_scan_row(self, levels, kind) -> dict:
        """After a restart: every event, RESET, ACK and service TRUE, the levels as they were."""
        return {**{n: True for n in self.names if n != RUNNING}, **dict.fromkeys(self.running, True),
                **{n: levels[n] for n in self.held}, RESTART: kind}

    def levels(self, row) -> tuple:
        """The held levels of ``row``, in dimension order: part of a state's key."""
        return tuple(row[n] for n in self.names if n in self.held)


def exhaustive_key(engine: ReferenceEngine, inputs: ExhaustiveInputs, levels) -> tuple:
    """A state of the exhaustive search: the reference engine's, and the levels it was reached with."""
    return _reference_key(engine), inputs.levels(levels)


def combination_count(names: Sequence[str]) -> int:
    return 2 ** len(names) * 3 // 4 if RUNNING in names else 2 ** len(names)


def combinations_text(names: Sequence[str]) -> str:
    """combination_count as a person reads it: ``98,304``, or ``3 x 2^868``."""
    if len(names) <= 24:
        return f"{combination_count(names):,}"
    return f"3 x 2^{len(names) - 2}" if RUNNING in names else input_combinations(len(names))


def verify_exhaustive(net, options: Options = Options(), max_states: int = 10_000, max_cases: int = 5_000_000,
                      engine_factory=None, budget=None) -> VerifyResult:
    """Every reachable state against every combination of inputs, and a warm and a cold restart.

    A state is what both engines hold between events: the marking, the timers,
    the levels held on guards, switches and ENABLE, whether a fault is latched,
    and the edge memories after a quiet scan (event signals, RESET and ACK back
    to FALSE). From each state every combination of the net's inputs and the
    control inputs (exhaustive_combinations) is applied for one scan, held for
    a second scan (no new edge: this is what catches edge-detection faults) and
    released by a quiet scan (events FALSE, levels kept); all three scans are
    compared, and the state after the release is a successor. So every marking
    reached this way meets every combination of input events. Then the PLC
    restarts, warm and cold, from the state: the first scan after it has every
    event, RESET and ACK TRUE (none is an edge), a quiet scan follows, both are
    compared and the state after them is a successor too. (With level-triggered
    or timed transitions, states reached only by releasing an event after one
    scan are not explored; states that differ only in which faults are latched,
    or in the fault count, are explored once; the random check covers those.)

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
    result = VerifyResult("exhaustive", options)
    emitted = (engine_factory or (lambda: EmittedEngine(net, options)))()
    exhaustive = ExhaustiveInputs.of(net, emitted)
    names, held = exhaustive.names, exhaustive.held
    combos = combination_count(names)
    result.combinations = combinations_text(names)
    restarts = ("warm", "cold") if getattr(emitted, "can_restart", True) else ()
    if not restarts:
        result.note = "restarts were not tried: this executor cannot restart the program"
    per_state_cases = 3 * combos + 2 * len(restarts)
    ref = options.reference(net)
    emitted_bytes = getattr(emitted, "snapshot_bytes", _deep_size)

    row_of, settle, first_scan_row = exhaustive.row, exhaustive.settle, exhaustive.first_scan_row

    def key(engine, levels):
        return exhaustive_key(engine, exhaustive, levels)

    # The way to a state is a chain of nodes (parent, step): a step is the input values of a
    # combination (three scans: the events, held, released) or a restart (its kind and the levels
    # it found: two scans), so a state costs one node, not its whole history.
    def path(node) -> list[dict]:
        steps = []
        while node[0] is not None:
            steps.append(node[1])
            node = node[0]
        rows = [quiet]
        for step in reversed(steps):
            if isinstance(step[0], str):
                kind, levels = step
                first = first_scan_row(dict(zip(sorted(held), levels)), kind)
                rows += [first, settle(first)]
            else:
                row = row_of(step)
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

    quiet = exhaustive.quiet()
    result.divergence = check(quiet, None, [])  # scan 0 fires what the initial marking enables
    if result.divergence is not None:
        return finish()
    root = (None, None)
    first = (ref.state(), emitted.snapshot(), root, quiet)
    # Bytes per reached state: its key and its slot in the set, its node (and the input values it
    # holds); per pending state besides: both engines' saved states and the frontier entry. Measured
    # on the first state: the saved states have the same shape in every state.
    per_state = (_deep_size(key(ref, quiet)) + SET_SLOT_BYTES + sys.getsizeof(root)
                 + sys.getsizeof(tuple(names)))  # a node's input values: a tuple as long as the names
    per_pending = (_deep_size(first[0]) + emitted_bytes(first[1]) + sys.getsizeof(first) + LIST_SLOT_BYTES
                   + sys.getsizeof(quiet))
    frontier = [first]
    seen = {key(ref, quiet)}
    expanding = False  # stopped in the middle of a state's input combinations
    # An engine with ``expand`` (the native one) runs a slice of a state's combinations in one exchange
    # and keeps their successors in scratch space of its own, which the budget is charged for.
    expand = getattr(emitted, "expand", None)
    chunk = getattr(emitted, "expand_chunk", 1)

    def reached(after, successor, node):
        """``after``: the levels the reference engine's state was reached with; ``successor``
        saves the emitted engine's."""
        state_key = key(ref, after)
        if state_key not in seen:
            if len(seen) >= max_states:
                raise _SearchLimit(f"the state limit of {max_states:,} was reached", "raise --max-states")
            budget.charge(per_state + per_pending, "reached states")
            seen.add(state_key)
            frontier.append((ref.state(), successor(), node, after))

    try:
        budget.charge(per_state + per_pending + getattr(emitted, "scratch_bytes", 0), "reached states")
        while frontier:
            ref_state, emitted_state, node, levels = frontier.pop()
            if (result.states + 1) * per_state_cases > max_cases:
                raise _SearchLimit(f"the case limit of {max_cases:,} was reached", "use the random check")
            result.states += 1
            expanding = True
            combinations = exhaustive.combinations()
            while slice_ := list(itertools.islice(combinations, chunk)):
                slice_rows = [row_of(values) for values in slice_]
                # the events, held (no new edge), released
                ran = expand(emitted_state, [(row, row, settle(row)) for row in slice_rows]) if expand else None
                for k, (values, row) in enumerate(zip(slice_, slice_rows)):
                    after = settle(row)
                    ref.set_state(ref_state)
                    if ran is None:
                        emitted.restore(emitted_state)
                    for j, (inputs, extra) in enumerate(((row, []), (row, [row]), (after, [row, row]))):
                        divergence = check(inputs, node, extra, None if ran is None else ran[k][j])
                        if divergence is not None:
                            result.divergence = divergence
                            return finish()
                    reached(after, (lambda k=k: emitted.keep(k)) if ran else emitted.snapshot, (node, values))
            for kind in restarts:
                ref.set_state(ref_state)
                emitted.restore(emitted_state)
                ref.restart(kind)
                emitted.restart(kind)
                row = first_scan_row(levels, kind)
                after = settle(row)
                for inputs, extra in ((row, []), (after, [row])):
                    divergence = check(inputs, node, extra)
                    if divergence is not None:
                        result.divergence = divergence
                        return finish()
                result.restarts[kind] += 1
                reached(after, emitted.snapshot, (node, (kind, tuple(levels[n] for n in sorted(held)))))
            expanding = False
            budget.release(per_pending)  # its saved states are let go now
    except (BudgetExceeded, _SearchLimit) as stop:
        advice = stop.advice if isinstance(stop, _SearchLimit) else "raise --max-memory"
        tried = f"{result.states - expanding} of {len(seen)} reached states were tried under all " \
                f"{result.combinations} input combinations" \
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
