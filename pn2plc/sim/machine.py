"""The PLC as a machine in the closed loop: power cuts, restarts and the operator's control inputs.

A scenario's events (``Scenario.events``, read from a scenario file by
:mod:`pn2plc.sim.scenario_file`) happen in the order they are listed. Each
happens before the first scan at or after its time (``at_s``: seconds of
plant time; ``after_s``: seconds after the previous event happened) in which
its condition (``when``) holds; an event that waits holds back the later ones.

What an event does:

- :class:`PowerCut`: the PLC stops for ``seconds``. The plant keeps running
  and sees every output of the PLC at its type's zero value (valves close,
  heaters stop); what it writes to the PLC is lost. Then the PLC starts
  ``restart`` (``Runtime.restart``) and the scans go on, the first of them
  ``seconds`` later than it would have been.
- :class:`Restart`: a warm or cold start between two scans (a reset of the PLC
  from its programming tool, no outage).
- :class:`SetInputs`: control inputs (``ENABLE``, ``RESET``, ``ACK``) take a
  value and keep it, written before every scan as a wired input would be
  (a restart does not forget them).
- :class:`Press`: a push button: the input is TRUE for one scan, then FALSE.
  Like any rising edge of RESET or ACK it is none in the first scan after a
  start (SEMANTICS.md, step 0); the log says so, and says which RESETs the
  program refused (RESET_REFUSED: a service ran).
- :class:`Operate`: an operation of the plant model (``plant.operations[name]()``),
  what an operator does on the plant by hand.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from pn2plc.errors import Pn2plcError

EPSILON_S = 1e-9


@dataclass(frozen=True)
class PowerCut:
    seconds: float
    restart: str = "warm"

    def describe(self) -> str:
        return f"power cut of {self.seconds:g} s, then a {self.restart} start"


@dataclass(frozen=True)
class Restart:
    kind: str

    def describe(self) -> str:
        return f"{self.kind} start"


@dataclass(frozen=True)
class SetInputs:
    values: tuple  # ((control input, bool), ...)

    def describe(self) -> str:
        return ", ".join(f"{name} := {'TRUE' if value else 'FALSE'}" for name, value in self.values)


@dataclass(frozen=True)
class Press:
    name: str

    def describe(self) -> str:
        return f"{self.name} pressed"


@dataclass(frozen=True)
class Operate:
    name: str

    def describe(self) -> str:
        return f"plant: {self.name}"


@dataclass(frozen=True)
class Idle:
    """No service FB runs (every NSERVICES of the program's FB instances is 0)."""

    def describe(self) -> str:
        return "no service runs"


@dataclass(frozen=True)
class Running:
    """A service of FB ``instance`` runs."""

    instance: str

    def describe(self) -> str:
        return f"{self.instance} runs"


def _unlocated(message: str) -> Pn2plcError:
    return Pn2plcError(message)


@dataclass
class Event:
    what: object  # PowerCut | Restart | SetInputs | Press | Operate
    at_s: float | None = None
    after_s: float | None = None
    when: object = None  # Idle | Running | None
    note: str = ""
    error: Callable[[str], Pn2plcError] = field(default=_unlocated, repr=False)  # located at the entry


class PoweredOff:
    """The PLC as the plant sees it while it has no power: every output reads as its type's zero value
    (FALSE, 0, 0.0, ''), whatever the plant writes is lost, the clock runs on."""

    def __init__(self, rt):
        self._rt = rt
        self.time_ms = rt.time_ms

    def read(self, path: str):
        return type(self._rt.read(path))()

    def write(self, path: str, value) -> None:
        """Lost: the inputs of a PLC without power are read by nothing."""


class Machine:
    """The events of one closed-loop run, applied to its runtime and plant, and what they led to."""

    def __init__(self, rt, plant, mapping: dict, events):
        self.rt = rt
        self.plant = plant
        self.controls = dict(mapping["controls"])  # control input -> its path in the program
        self.reset_refused_path = mapping["reset_refused"]
        self.running_paths = running_paths(mapping)
        self.pending = list(events)
        self.held: dict[str, bool] = {}
        self._pressed: list[str] = []  # buttons pressed for the coming scan
        self._reset_entry: dict | None = None  # the log entry of the event that last drove RESET
        self._reset_before = False  # RESET as the last scan read it
        self._first_scan = True  # the coming scan is the first after a start (the program starts cold)
        self.last_done_s = 0.0
        self.log: list[dict] = []
        self.resets = {"accepted": [], "refused": []}
        self.off_seconds = 0.0
        for event in self.pending:
            self._check(event)

    def _check(self, event: Event) -> None:
        what = event.what
        if isinstance(what, Operate):
            operations = getattr(self.plant, "operations", {})
            if what.name not in operations:
                known = ", ".join(sorted(operations)) or "none"
                raise event.error(f"the plant model has no operation '{what.name}' (its operations: {known})")
        if isinstance(event.when, Running) and event.when.instance not in self.running_paths:
            known = ", ".join(sorted(self.running_paths)) or "none"
            raise event.error(f"no FB instance '{event.when.instance}' reports running services "
                              f"(instances: {known})")
        if isinstance(event.when, Idle) and not self.running_paths:
            raise event.error("'when: idle' needs FB instances that report running services; the program has none")

    # ------------------------------------------------------------------ before a scan
    def running(self) -> bool:
        return any(self.rt.read(path) > 0 for path in self.running_paths.values())

    def _ready(self, event: Event, now_s: float) -> bool:
        start = event.at_s if event.at_s is not None else self.last_done_s + (event.after_s or 0.0)
        if now_s + EPSILON_S < start:
            return False
        if isinstance(event.when, Idle):
            return not self.running()
        if isinstance(event.when, Running):
            return self.rt.read(self.running_paths[event.when.instance]) > 0
        return True

    def next_due(self, now_s: float) -> Event | None:
        """The next event if it happens now (before this scan), taken off the list."""
        if self.pending and self._ready(self.pending[0], now_s):
            event = self.pending.pop(0)
            self.last_done_s = now_s
            return event
        return None

    def apply(self, event: Event, now_s: float) -> None:
        """Do an event other than a power cut (the loop runs the outage itself, then calls restart)."""
        what = event.what
        entry = {"at": round(now_s, 3), "event": what.describe()}
        if event.note:
            entry["note"] = event.note
        self.log.append(entry)
        if isinstance(what, SetInputs):
            self.held.update(what.values)
        elif isinstance(what, Press):
            self.held[what.name] = True
            self._pressed.append(what.name)
        if _drives_reset(what):
            self._reset_entry = entry
        elif isinstance(what, Restart):
            self.restart(what.kind)
        elif isinstance(what, Operate):
            self.plant.operations[what.name]()

    def log_power_cut(self, event: Event, now_s: float, off_s: float) -> None:
        entry = {"at": round(now_s, 3), "event": event.what.describe(), "off_until": round(now_s + off_s, 3)}
        if event.note:
            entry["note"] = event.note
        self.log.append(entry)
        self.off_seconds += off_s

    def restart(self, kind: str) -> None:
        self.rt.restart(kind)
        self._first_scan = True

    def write_controls(self) -> None:
        for name, value in self.held.items():
            self.rt.write(self.controls[name], value)

    # ------------------------------------------------------------------ after a scan
    def after_scan(self, now_s: float) -> bool:
        """Release the buttons pressed for this scan; True when this scan took a RESET.

        A RESET is a rising edge of the input, except in the first scan after a start, which takes
        an input that is already TRUE as no edge (SEMANTICS.md, step 0); the program says whether
        it refused the edge (RESET_REFUSED)."""
        reset = bool(self.rt.read(self.controls["RESET"]))
        taken = False
        if reset and not self._reset_before and not self._first_scan:
            refused = bool(self.rt.read(self.reset_refused_path))
            self.resets["refused" if refused else "accepted"].append(round(now_s, 3))
            if self._reset_entry is not None:
                self._reset_entry["refused"] = refused
            taken = not refused
        elif reset and not self._reset_before and self._reset_entry is not None:
            self._reset_entry["no_edge"] = "the first scan after a start"
        self._reset_before = reset
        self._first_scan = False
        for name in self._pressed:
            self.held[name] = False
        self._pressed = []
        return taken

    def enabled(self) -> bool:
        """ENABLE as the program read it in the last scan."""
        return bool(self.rt.read(self.controls["ENABLE"]))


def _drives_reset(what) -> bool:
    if isinstance(what, SetInputs):
        return any(name == "RESET" for name, _value in what.values)
    return isinstance(what, Press) and what.name == "RESET"


def running_paths(mapping: dict) -> dict:
    """FB instance -> the path of its NSERVICES output or busy output, for the instances that report
    running services or commands (mapping.json's ``instances``), the same ones the program's RESET asks."""
    return {name: entry.get("nservices") or entry["busy"] for name, entry in mapping["instances"].items()
            if "nservices" in entry or "busy" in entry}


def describe(machine_summary: dict) -> list[str]:
    """The ``machine`` part of a closed-loop summary as lines of text, for ``simulate`` without ``--json``."""
    lines = []
    for entry in machine_summary["events"]:
        text = f"{entry['at']:g} s: {entry['event']}"
        if "off_until" in entry:
            text += f" (off until {entry['off_until']:g} s)"
        if "refused" in entry:
            text += ", refused (a service runs)" if entry["refused"] else ", taken"
        if "no_edge" in entry:
            text += f", no edge ({entry['no_edge']})"
        if entry.get("note"):
            text += f" - {entry['note']}"
        lines.append(text)
    taken = ", ".join(f"{t:g} s" for t in machine_summary["resets_accepted"]) or "none"
    refused = ", ".join(f"{t:g} s" for t in machine_summary["resets_refused"]) or "none"
    lines.append(f"PLC off {machine_summary['plc_off_seconds']:g} s (retain {machine_summary['retain']}); "
                 f"requests while ENABLE was FALSE: {machine_summary['requests_while_disabled']}; "
                 f"RESETs taken: {taken}, refused: {refused}; "
                 f"a fault latched at the end: {'yes' if machine_summary['fault_active'] else 'no'}")
    return lines
