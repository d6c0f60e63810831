"""The reference scan engine: SEMANTICS.md, exactly, in plain Python.

This module defines what a net *does* on a PLC. Every emitted code style is
compared with it trace by trace, so it stays small and literal: one method per
phase of the scan, in the order of the contract. It never imports the code
generator or the IEC runtime (the equivalence check compares two things built
apart).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

from pn2plc.errors import Pn2plcError
from pn2plc.model import CONTROLLABLE, LEVEL, MONITOR, TIMED, UNCONTROLLABLE, PetriNet
from pn2plc.model.handshakes import EXECUTE, request_pins, running_input

DEFAULT_DT_MS = 10
CONTROL_INPUTS = ("ENABLE", "RESET", "ACK")  # the program's own inputs (SEMANTICS.md, "Control inputs")
RETAIN_CHOICES = ("none", "markings", "all")
DEFAULT_RETAIN = "markings"
RESTARTS = ("warm", "cold")


def nservices_input(instance: str) -> str:
    """The input that says a service of FB ``instance`` is running (its NSERVICES > 0)."""
    return f"{instance}.NSERVICES"


def running_inputs(net: PetriNet) -> list[str]:
    """The input of each FB instance that says a command runs: its busy output or its NSERVICES."""
    return [running_input(name, spec) for name, spec in (net.instances or {}).items()]


@dataclass(frozen=True)
class ScanRecord:
    """The state after one scan, in the trace's column order."""

    scan: int
    time_ms: int
    marking: tuple[int, ...]
    requests: tuple[bool, ...]  # one per controllable transition, declaration order
    faults: tuple[bool, ...]  # one per uncontrollable transition, declaration order
    fired: tuple[int, ...]  # transition indices, in firing order
    fault_count: int
    latched: tuple[bool, ...] = ()  # FAULT_LATCHED, like ``faults``
    fault_active: bool = False
    reset_refused: bool = False
    pins: tuple[bool, ...] = ()  # the value of each execute request pin at this scan's FB call


class _OnDelayTimer:
    """IEC 61131-3 TON on the scan clock: Q once IN has been TRUE for PT."""

    __slots__ = ("start",)

    def __init__(self):
        self.start: int | None = None

    def __call__(self, enabled: bool, now: int, preset: int) -> bool:
        if not enabled:
            self.start = None
            return False
        if self.start is None:
            self.start = now
        return now - self.start >= preset

    def reset(self) -> None:
        self.start = None


class ReferenceEngine:
    """Runs a net scan by scan. ``scan(inputs)`` takes {input name: bool}; ``restart`` comes
    between two scans."""

    def __init__(self, net: PetriNet, dt_ms: int = DEFAULT_DT_MS, retain: str = DEFAULT_RETAIN,
                 reset_while_running: bool = False):
        _check_dt(dt_ms)
        if retain not in RETAIN_CHOICES:
            raise Pn2plcError(f"retain must be one of {', '.join(RETAIN_CHOICES)}, not {retain!r}")
        self.net = net
        self.dt_ms = dt_ms
        self.retain = retain
        self.reset_while_running = reset_while_running
        self.hold_on_fault = net.on_fault == "hold"
        self._pre = net.pre_arcs
        self._change = net.change_arcs
        self._switch_of_place = {i: p.switch for i, p in enumerate(net.places)
                                 if p.kind == MONITOR and p.switch}
        self._uncontrollable = net.indices_of_kind(UNCONTROLLABLE)
        self._timed = net.indices_of_kind(TIMED)
        self._controllable = net.indices_of_kind(CONTROLLABLE)
        decl = net.transitions
        self._listeners: dict[str, list[int]] = {}  # rising signal -> its listeners, priority order
        for t in self._uncontrollable:
            if decl[t].edge != LEVEL:
                self._listeners.setdefault(decl[t].input_signal, []).append(t)
        self._last_listener = {signal: ts[-1] for signal, ts in self._listeners.items()}
        self._running_inputs = running_inputs(net)
        # request pins (SEMANTICS.md, "Request handshakes"): a pin TRUE at the FB's last call
        # holds its transitions back; an execute pin stays TRUE until its done or error rises
        self.pins = request_pins(net)
        self._pins_of: dict[int, list[int]] = {}
        self._released_by: dict[str, list[int]] = {}
        for k, pin in enumerate(self.pins):
            for t in pin.drivers:
                self._pins_of.setdefault(t, []).append(k)
            for signal in pin.releases:
                self._released_by.setdefault(signal, []).append(k)
        self._execute = [k for k, pin in enumerate(self.pins) if pin.handshake == EXECUTE]
        self._pin_last = [False] * len(self.pins)  # the pin's value at the FB's last call
        self._held = [False] * len(self.pins)  # execute: a command waits for its done or error
        self._request_columns = [i for i, t in enumerate(decl) if t.kind == CONTROLLABLE]
        self._fault_columns = [i for i, t in enumerate(decl) if t.kind == UNCONTROLLABLE]
        # edge memories: of every rising signal, and of ACK and RESET
        self._memory = dict.fromkeys([*self._listeners, "ACK", "RESET"], False)
        self._timers = {t: _OnDelayTimer() for t in self._timed}
        self.scan_index = 0
        self.time_ms = 0  # the clock of the last scan
        self._cold_init()
        self._first_scan = True  # the program starts cold
        self._inputs: Mapping[str, bool] = {}

    def _cold_init(self) -> None:
        self.marking = [int(v) for v in self.net.m0]
        self.latched: set[int] = set()
        self.fault_count = 0
        self._held = [False] * len(self.pins)
        self._reset_timers()

    def _reset_timers(self) -> None:
        for timer in self._timers.values():
            timer.reset()

    # --- state, for checks that branch from one state -----------------------------
    def state(self) -> tuple:
        """Everything the next scan depends on, as an immutable value."""
        return (tuple(self.marking), tuple(self._memory.values()),
                tuple(t.start for t in self._timers.values()), self.scan_index, self.time_ms,
                self.fault_count, tuple(sorted(self.latched)), self._first_scan, tuple(self._pin_last),
                tuple(self._held))

    def set_state(self, state: tuple) -> None:
        (marking, memory, starts, self.scan_index, self.time_ms, self.fault_count, latched,
         self._first_scan, pin_last, held) = state
        self.marking = list(marking)
        self._pin_last, self._held = list(pin_last), list(held)
        self._memory = dict(zip(self._memory, memory))
        self.latched = set(latched)
        for timer, start in zip(self._timers.values(), starts):
            timer.start = start

    # --- starts ---------------------------------------------------------------------
    def restart(self, kind: str) -> None:
        """The PLC restarts the program before the next scan, which is then a first scan."""
        if kind not in RESTARTS:
            raise Pn2plcError(f"a restart is 'warm' or 'cold', not {kind!r}")
        if kind == "cold" or self.retain == "none":
            self._cold_init()
            self._pin_last = [False] * len(self.pins)  # the FB instances start afresh too
        elif self.retain == "markings":
            self.latched = set()
            self.fault_count = 0
        self._reset_timers()
        self._first_scan = True

    # --- the contract ----------------------------------------------------------
    def enabled(self, t: int) -> bool:
        """Enabled in the current marking; an OFF switchable monitor does not restrict."""
        m = self.marking
        for p, w in self._pre[t]:
            switch = self._switch_of_place.get(p)
            if switch is not None and not self._inputs.get(switch, False):
                continue
            if m[p] < w:
                return False
        return True

    def _fire(self, t: int, fired: list[int]) -> None:
        m = self.marking
        for p, d in self._change[t]:
            m[p] += d
        fired.append(t)

    def scan(self, inputs: Mapping[str, bool], dt_ms: int | None = None) -> ScanRecord:
        """One scan; ``dt_ms``: the time since the previous scan (default the engine's ``dt_ms``)."""
        if dt_ms is not None:
            _check_dt(dt_ms)
        self._inputs = inputs
        now = 0 if self.scan_index == 0 else self.time_ms + (self.dt_ms if dt_ms is None else dt_ms)
        fired: list[int] = []
        faults: set[int] = set()
        reset_refused = self._start_of_scan(inputs)
        edges, levels = self._events(inputs)
        self._uncontrollable_phase(edges, levels, fired, faults)
        self._timed_phase(now, fired)
        requests = self._controllable_phase(inputs, fired)
        self._call_phase(requests)
        record = ScanRecord(
            scan=self.scan_index,
            time_ms=now,
            marking=tuple(self.marking),
            requests=tuple(t in requests for t in self._request_columns),
            faults=tuple(t in faults for t in self._fault_columns),
            fired=tuple(fired),
            fault_count=self.fault_count,
            latched=tuple(t in self.latched for t in self._fault_columns),
            fault_active=bool(self.latched),
            reset_refused=reset_refused,
            pins=tuple(self._pin_last[k] for k in self._execute),
        )
        self.scan_index += 1
        self.time_ms = now
        return record

    def _rising(self, name: str, inputs: Mapping[str, bool]) -> bool:
        """A rising edge of ``name``; its memory takes the current value."""
        now = bool(inputs.get(name, False))
        hit = now and not self._memory[name]
        self._memory[name] = now
        return hit

    def _settle_memories(self, inputs: Mapping[str, bool]) -> None:
        for name in self._memory:
            self._memory[name] = bool(inputs.get(name, False))

    def _start_of_scan(self, inputs: Mapping[str, bool]) -> bool:
        """Phase 0: the first-scan rule, RESET, ACK. Returns RESET_REFUSED."""
        if self._first_scan:
            self._settle_memories(inputs)
            self._reset_timers()
            self._first_scan = False
            # a command still held (a warm start kept it) may have ended before the stop: a PLCopen FB
            # holds its Done TRUE while Execute is, so that TRUE is its end, not a stale value
            for k in self._execute:
                if self._held[k]:
                    for signal in self.pins[k].releases:
                        self._memory[signal] = False
        refused = False
        if self._rising("RESET", inputs):
            running = any(inputs.get(name, False) for name in self._running_inputs) or any(self._held)
            if running and not self.reset_while_running:
                refused = True
            else:
                self._cold_init()
                self._settle_memories(inputs)
        if self._rising("ACK", inputs):
            self.latched = set()
        return refused

    def _events(self, inputs: Mapping[str, bool]) -> tuple[set[str], set[int]]:
        """Phase 1: the rising signals with an edge, and the level transitions whose signal is TRUE."""
        edges = {signal for signal in self._listeners if self._rising(signal, inputs)}
        for signal in edges:  # the command's done or error: its execute pin falls at this scan's call
            for k in self._released_by.get(signal, ()):
                self._held[k] = False
        levels = {t for t in self._uncontrollable if self.net.transitions[t].edge == LEVEL
                  and inputs.get(self.net.transitions[t].input_signal, False)}
        return edges, levels

    def _uncontrollable_phase(self, edges: set[str], levels: Iterable[int], fired: list[int],
                              faults: set[int]) -> None:
        """Phase 2: one pass; an edge goes to its first enabled listener, or is one FAULT of all."""
        pending = set(edges)
        for t in self._uncontrollable:
            transition = self.net.transitions[t]
            if transition.edge == LEVEL:
                if t in levels and self.enabled(t):
                    self._fire(t, fired)
                continue
            signal = transition.input_signal
            if signal not in pending:
                continue
            if self.enabled(t):
                self._fire(t, fired)
                pending.discard(signal)
            elif t == self._last_listener[signal]:
                pending.discard(signal)
                listeners = self._listeners[signal]
                faults.update(listeners)
                self.latched.update(listeners)
                self.fault_count += 1

    def _timed_phase(self, now: int, fired: list[int]) -> None:
        """Phase 3: on-delay timers with IN := enabled; fire and reset on Q."""
        for t in self._timed:
            timer = self._timers[t]
            if timer(self.enabled(t), now, self.net.transitions[t].delay_ms):
                self._fire(t, fired)
                timer.reset()

    def _controllable_phase(self, inputs: Mapping[str, bool], fired: list[int]) -> set[int]:
        """Phase 4: nothing while ENABLE is FALSE or a latched fault holds; else one pass in
        priority order against the current marking."""
        requests: set[int] = set()
        taken: set[int] = set()  # request pins a firing of this scan drives
        if not inputs.get("ENABLE", True) or (self.hold_on_fault and self.latched):
            return requests
        for t in self._controllable:
            guard = self.net.transitions[t].guard
            if guard is not None and not inputs.get(guard, False):
                continue
            pins = self._pins_of.get(t, ())
            if any(self._pin_last[k] or k in taken for k in pins):
                continue  # TRUE at the FB's last call, or requested in this scan: the request waits
            if self.enabled(t):
                self._fire(t, fired)
                requests.add(t)
                taken.update(pins)
                for k in pins:
                    self._held[k] = self.pins[k].handshake == EXECUTE
        return requests

    def _call_phase(self, requests: set[int]) -> None:
        """Phase 5: the value each request pin has at this scan's FB call."""
        for k, pin in enumerate(self.pins):
            self._pin_last[k] = self._held[k] if pin.handshake == EXECUTE else \
                any(t in requests for t in pin.drivers)


def _check_dt(dt_ms) -> None:
    if isinstance(dt_ms, bool) or not isinstance(dt_ms, int) or dt_ms <= 0:
        raise Pn2plcError(f"the scan period must be a positive whole number of ms, not {dt_ms!r}")


def simulate(net: PetriNet, inputs: Sequence[Mapping[str, bool]] | Iterable[Mapping[str, bool]],
             dt_ms: int = DEFAULT_DT_MS) -> list[ScanRecord]:
    """Run one scan per input mapping; returns the records in order."""
    engine = ReferenceEngine(net, dt_ms=dt_ms)
    return [engine.scan(row) for row in inputs]
