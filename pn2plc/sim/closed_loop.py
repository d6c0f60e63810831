"""Closed loop: the emitted project in the embedded runtime against a plant model.

``run(net, plant=...)`` emits the net's coordination program together with its
service FBs, loads the emitted files into the IEC runtime (as a PLC would),
scans it for ``seconds`` of plant time with the plant's ``read``/``write``
hooks around every scan, and summarises:

- ``cycles``: completed cycles per sequence. A sequence is a connected
  component of the plant places; a cycle completes whenever a token comes
  back to one of its initially marked places. Tokens are conserved there, so
  the returns of a scan are m - m_before + consumed, where consumed counts the
  request pulses of the controllable transitions that take tokens from those
  places (a token that returns and leaves again in one scan is still
  counted), and m_before is m0 after a RESET or a start that does not keep the
  marking (that token did not come back by a firing);
- ``violations``: the plant's physical-rule counts (scans in breach);
- ``faults``: the faults the program counted (FAULT_COUNT, whose restarts
  after a RESET or a cold start are added up): events the net did not expect;
- ``deadlock``: the marking has not changed for ``stall_seconds`` at the end of
  the run and no FB instance reports a running service (its NSERVICES);
  ``stalled`` drops the second part;
- ``seconds`` (plant time), ``scans`` (fewer than seconds / dt when the PLC
  was off for a while);
- with machine events, ``machine``: what happened when (``events``), how long
  the PLC was off, the requests that fired while ENABLE was FALSE (none, by
  the contract), the RESETs taken and refused, a fault latched at the end,
  the retain choice of the program.

A scenario (``pn2plc.sim.faults``) can change the plant, act on the program
at given times and bring machine events (``pn2plc.sim.machine``).
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from dataclasses import dataclass, field
from pathlib import Path

from pn2plc.errors import Pn2plcError
from pn2plc.model import MONITOR
from pn2plc.model.handshakes import running_input
from pn2plc.sim.machine import Machine, PowerCut, PoweredOff, Restart
from pn2plc.sim.project import emit_project, load_runtime_project

DEFAULT_SECONDS = 600.0
DEFAULT_STALL_SECONDS = 60.0
DEFAULT_SAMPLE_MS = 100


@dataclass
class Timeline:
    """Samples for the picture: time (s), service per FB instance, plant values."""

    times: list = field(default_factory=list)
    services: dict = field(default_factory=dict)  # instance -> [SERVICE number, negative while suspended]
    values: dict = field(default_factory=dict)  # plant signal -> [value]
    names: dict = field(default_factory=dict)  # instance -> {number: service name}
    bands: dict = field(default_factory=dict)  # label -> [bool]: stretches of time drawn as bars (PLC off)


@dataclass(frozen=True)
class TraceRow:
    """One scan of a recorded run: when it ended (s), the start before it ('' | warm | cold), ENABLE
    as the program read it, the request pulses (controllable transitions, declaration order), the
    marking after it, the faults so far, whether a fault is latched (FAULT_ACTIVE)."""

    time_s: float
    start: str
    enable: bool
    requests: tuple
    marking: tuple
    faults: int
    fault_active: bool


@dataclass
class RunResult:
    summary: dict
    timeline: Timeline
    markings: list  # per scan: tuple of markings (only with record_markings=True)
    faults_at: list  # seconds of scans in which the FAULT counter grew
    plant: object = None
    inputs: list = field(default_factory=list)  # per scan: the inputs as the program saw them (record_inputs)
    starts: list = field(default_factory=list)  # per scan: '' or the start before it, warm or cold (record_inputs)
    dts: list = field(default_factory=list)  # per scan: its cycle time in ms (record_inputs)
    trace: list = field(default_factory=list)  # per scan: a TraceRow (record_trace)


def load_plant_module(path):
    """Import a plant file (a Python module with ``create_plant(**options)``)."""
    path = Path(path)
    if not path.is_file():
        raise Pn2plcError("plant file not found", file=str(path))
    name = "pn2plc_plant_" + hashlib.sha256(str(path.resolve()).encode("utf-8")).hexdigest()[:16]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None:  # not a suffix Python imports
        raise Pn2plcError("a plant file is a Python module (a .py file defining create_plant(**options))",
                          file=str(path))
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as exc:  # noqa: BLE001 - a broken plant file is bad input
        raise Pn2plcError(f"cannot load the plant model: {type(exc).__name__}: {exc}", file=str(path)) from None
    if not hasattr(module, "create_plant"):
        raise Pn2plcError("a plant file must define create_plant(**options)", file=str(path))
    return module


def sequences(net) -> dict:
    """Sequence name -> indices of its initially marked plant places.

    Sequences are the connected components of the plant places (monitor places
    excluded), joined through shared transitions; a component is named after
    its first initially marked place that a transition can mark again. A place
    none can (a start-up token) completes no cycle: it is left out, and so is
    a component with only such places."""
    parent = list(range(len(net.places)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    plant = [i for i, p in enumerate(net.places) if p.kind != MONITOR]
    plant_set = set(plant)
    for t in range(len(net.transitions)):
        touched = [p for p, _w in net.pre_arcs[t] + net.post_arcs[t] if p in plant_set]
        for p in touched[1:]:
            parent[find(p)] = find(touched[0])
    groups: dict[int, list] = {}
    for i in plant:
        groups.setdefault(find(i), []).append(i)
    refilled = {p for arcs in net.post_arcs for p, _w in arcs}
    out = {}
    for members in sorted(groups.values()):
        marked = [i for i in members if net.places[i].marking > 0 and i in refilled]
        if marked:
            out[net.places[marked[0]].name] = marked
    return out


def run(net, *, plant=None, plant_file=None, plant_options=None, target: str = "codesys", style: str = "oop",
        seconds: float = DEFAULT_SECONDS, dt_ms: int = 10, sample_ms: int = DEFAULT_SAMPLE_MS,
        stall_seconds: float = DEFAULT_STALL_SECONDS, scenario=None, record_markings: bool = False,
        record_inputs: bool = False, record_trace: bool = False, emitted=None, retain: str | None = None,
        reset_while_running: bool = False) -> RunResult:
    """Run the closed loop; ``net`` is a PetriNet or a path to a net file.

    Constraints that have no monitor place yet are synthesized first
    (``supervise``), as ``pn2plc simulate`` does without ``--plant-only``.
    ``plant`` is a plant object, or give ``plant_file`` (and ``plant_options``).
    ``scenario`` (``pn2plc.sim.faults.Scenario``) adds plant options, timed
    actions on the runtime and machine events (power cuts, restarts, control
    inputs). ``emitted`` reuses an ``emit_project`` result; else ``retain`` and
    ``reset_while_running`` are generate's options. ``seconds`` is plant time:
    a power cut leaves the PLC off for part of it, so it runs fewer scans.
    ``record_inputs`` keeps, per scan, the value of every input as the
    program read it (FB completions, program inputs, control inputs, whether
    each FB instance ran a service), with the start before the scan
    (``starts``) and the scan's cycle time (``dts``), so the run can be
    replayed on the reference semantics. ``record_trace`` keeps a
    :class:`TraceRow` per scan.
    """
    from pn2plc.st import Runtime

    net = _net(net)
    if not seconds > 0 or int(dt_ms) != dt_ms or dt_ms <= 0 or sample_ms <= 0 or stall_seconds <= 0:
        raise Pn2plcError("seconds, dt_ms (whole milliseconds), sample_ms and stall_seconds must be positive")
    options = dict(plant_options or {})
    if scenario is not None:
        options.update(scenario.plant_options)
    if plant is None:
        if plant_file is None:
            raise Pn2plcError("the closed loop needs a plant model (--plant FILE)")
        plant = _create_plant(plant_file, dt_ms, options, scenario)
    emitted = emitted or emit_project(net, target=target, style=style, retain=retain,
                                      reset_while_running=reset_while_running)
    rt = Runtime(load_runtime_project(emitted), program=emitted.program, dt_ms=dt_ms, plant=plant)
    mapping = emitted.mapping
    events = list(scenario.events) if scenario is not None else []
    machine = Machine(rt, plant, mapping, events)
    end_ms = int(round(seconds * 1000.0 / dt_ms)) * dt_ms
    sampler = _Sampler(rt, plant, machine, emitted.services, bands=bool(events),
                       every=max(1, int(round(sample_ms / dt_ms))), last=end_ms // dt_ms - 1, dt_ms=dt_ms)
    books = _Books(net, rt, mapping, machine, record_markings=record_markings, record_inputs=record_inputs,
                   record_trace=record_trace)
    # Scenario actions happen in time order; one waiting for its condition holds back the later ones.
    actions = sorted(scenario.actions, key=lambda a: a.at_s) if scenario is not None else []
    pending = list(actions)
    clock_ms = 0  # plant time of the coming scan
    last_scan_ms = None
    start = ""  # the start before the coming scan, warm or cold ('' for the program's first, cold, start)
    while clock_ms < end_ms:
        now = clock_ms / 1000.0
        event = machine.next_due(now)
        if event is not None:
            if isinstance(event.what, PowerCut):
                off_ms = min(int(round(event.what.seconds * 1000.0 / dt_ms)) * dt_ms, end_ms - clock_ms)
                machine.log_power_cut(event, now, off_ms / 1000.0)
                clock_ms = _power_off(plant, PoweredOff(rt), clock_ms, off_ms, dt_ms, sampler)
                if clock_ms < end_ms:
                    machine.restart(event.what.restart)
                    start = event.what.restart
            else:
                machine.apply(event, now)
                if isinstance(event.what, Restart):
                    start = event.what.kind
            continue  # the next event may be due at once
        while pending and pending[0].ready(rt, now):
            pending.pop(0).apply(rt, now)
        for action in actions:
            action.tick(rt, now)
        machine.write_controls()
        books.before_scan()
        dt_scan = dt_ms if last_scan_ms is None else clock_ms - last_scan_ms
        _scan(rt, now, None if dt_scan == dt_ms else dt_scan)
        last_scan_ms = clock_ms
        reset_taken = machine.after_scan(now)
        books.after_scan(clock_ms + dt_ms, start, dt_scan, reset_taken)
        sampler.sample(rt, clock_ms // dt_ms)
        start = ""
        clock_ms += dt_ms
    stalled = (end_ms - books.last_change_ms) / 1000.0 >= stall_seconds
    summary = {
        "cycles": books.cycles,
        "violations": dict(getattr(plant, "violations", {})),
        "faults": books.faults,
        "deadlock": bool(stalled and not machine.running()),
        "seconds": round(end_ms / 1000.0, 3),
        "scans": books.scans,
        "stalled": bool(stalled),
        "target": target,
        "style": style,
    }
    if events:
        summary["machine"] = {
            "events": machine.log,
            "plc_off_seconds": round(machine.off_seconds, 3),
            "requests_while_disabled": books.disabled_requests,
            "resets_accepted": machine.resets["accepted"],
            "resets_refused": machine.resets["refused"],
            "fault_active": bool(rt.read(mapping["fault_active"])),
            "retain": mapping["retain"],
        }
    return RunResult(summary, sampler.timeline, books.markings, books.faults_at, plant, books.inputs,
                     books.starts, books.dts, books.trace)


class _Books:
    """What the loop counts and records after every scan (see the module docstring)."""

    def __init__(self, net, rt, mapping, machine, *, record_markings, record_inputs, record_trace):
        self.rt, self.machine = rt, machine
        self.running_inputs = {inst: running_input(inst, net.instances.get(inst)) for inst in machine.running_paths}
        self.place_paths = [mapping["places"][p.name]["marking"] for p in net.places]
        self.request_paths = [mapping["transitions"][t.name]["request"] for t in net.transitions
                              if mapping["transitions"][t.name].get("kind") == "controllable"]
        self.m0 = tuple(int(p.marking) for p in net.places)
        self.seqs = sequences(net)
        self.consumers = _consumers(net, mapping, self.seqs)
        self.markings_survive_warm = mapping["retain"] != "none"
        self.signal_paths = _signal_paths(net, mapping) if record_inputs else {}
        self.control_paths = dict(mapping["controls"])
        self.fault_active_path = mapping["fault_active"]
        self.record_markings, self.record_inputs, self.record_trace = record_markings, record_inputs, record_trace
        self.cycles = {name: 0 for name in self.seqs}
        self.previous = self.m0
        self.last_change_ms = 0
        self.fault_count = 0  # FAULT_COUNT as last read
        self.faults = 0  # over the run: FAULT_COUNT starts again after a RESET and most restarts
        self.disabled_requests = 0
        self.scans = 0
        self.markings, self.faults_at, self.inputs, self.starts, self.dts, self.trace = [], [], [], [], [], []
        self._row = None

    def before_scan(self) -> None:
        """FB outputs as the coming scan reads them (the plant writes program inputs in the scan)."""
        if self.record_inputs:
            rt = self.rt
            row = {name: bool(rt.read(path)) for name, (path, origin) in self.signal_paths.items()
                   if origin != "input"}
            row.update({self.running_inputs[inst]: rt.read(path) > 0 for inst, path in self.machine.running_paths.items()})
            self._row = row

    def after_scan(self, end_ms: int, start: str, dt_scan: int, reset_taken: bool) -> None:
        rt = self.rt
        self.scans += 1
        if self.record_inputs:
            row = self._row
            row.update({name: bool(rt.read(path)) for name, (path, origin) in self.signal_paths.items()
                        if origin == "input"})
            row.update({name: bool(rt.read(path)) for name, path in self.control_paths.items()})
            self.inputs.append(row)
            self.starts.append(start)
            self.dts.append(dt_scan)
        marking = tuple(rt.read(path) for path in self.place_paths)
        # the marking this scan started from: m0 after a RESET or a start that does not keep the marking
        initialised = self.scans == 1 or reset_taken or start == "cold" or \
            (start == "warm" and not self.markings_survive_warm)
        base = self.m0 if initialised else self.previous
        for name, marked in self.seqs.items():
            self.cycles[name] += sum(marking[i] - base[i] for i in marked)
        for name, pulses in self.consumers.items():
            for path, weight in pulses:
                if rt.read(path):
                    self.cycles[name] += weight
        pulses = tuple(bool(rt.read(path)) for path in self.request_paths)
        enabled = self.machine.enabled()
        if not enabled:
            self.disabled_requests += sum(pulses)
        if marking != self.previous:
            self.last_change_ms = end_ms
            self.previous = marking
        if self.record_markings:
            self.markings.append(marking)
        count = int(rt.read("FAULT_COUNT"))
        new_faults = count - self.fault_count if count >= self.fault_count else count  # below: it started again
        if new_faults:
            self.faults += new_faults
            self.faults_at.append(round(end_ms / 1000.0, 3))
        self.fault_count = count
        if self.record_trace:
            self.trace.append(TraceRow(round(end_ms / 1000.0, 3), start, enabled, pulses, marking, self.faults,
                                       bool(rt.read(self.fault_active_path))))


class _Sampler:
    """The timeline: every ``every`` plant steps (and the last), services, plant values, the machine's bands."""

    def __init__(self, rt, plant, machine, services, *, bands: bool, every: int, last: int, dt_ms: int):
        self.rt, self.plant, self.machine, self.services = rt, plant, machine, dict(services)
        self.every, self.last, self.dt_ms = every, last, dt_ms
        self.timeline = Timeline(names={k: v["services"] for k, v in self.services.items()},
                                 services={k: [] for k in self.services})
        if bands:
            self.timeline.bands = {"PLC off": [], "ENABLE off": []}

    def sample(self, view, step: int) -> None:
        """After plant step ``step``; ``view`` is the runtime, or what the plant sees of a PLC that is off."""
        if step % self.every and step != self.last:
            return
        timeline = self.timeline
        timeline.times.append(round((step + 1) * self.dt_ms / 1000.0, 3))
        for inst in self.services:
            number = int(view.read(f"{inst}.SERVICE"))
            timeline.services[inst].append(-number if view.read(f"{inst}.SUSPENDED") else number)
        if hasattr(self.plant, "sample"):
            for key, value in self.plant.sample().items():
                timeline.values.setdefault(key, []).append(value)
        if timeline.bands:
            timeline.bands["PLC off"].append(view is not self.rt)
            timeline.bands["ENABLE off"].append(view is self.rt and not self.machine.enabled())


def _create_plant(plant_file, dt_ms: int, options: dict, scenario):
    """The plant model with its options; one it refuses is bad input (located at the scenario file's
    ``plant`` entry when the options came from there)."""
    module = load_plant_module(plant_file)
    try:
        return module.create_plant(dt_ms=dt_ms, **options)
    except Exception as exc:  # noqa: BLE001 - raised by the plant model's own code
        message = f"the plant model refuses its options {options}: {type(exc).__name__}: {exc}"
        locate = scenario.locate_plant_options if scenario is not None else None
        raise (locate(message) if locate else Pn2plcError(message, file=str(plant_file))) from None


def _power_off(plant, view, clock_ms: int, off_ms: int, dt_ms: int, sampler) -> int:
    """The plant runs ``off_ms`` without the PLC (its hooks see ``view``); returns the new plant time."""
    end = clock_ms + off_ms
    while clock_ms < end:
        try:
            if hasattr(plant, "read"):
                plant.read(view)
            if hasattr(plant, "write"):
                plant.write(view)
        except Pn2plcError:
            raise
        except Exception as exc:  # noqa: BLE001 - raised by the plant's hooks
            raise Pn2plcError(f"the plant model failed at t = {clock_ms / 1000.0:.3f} s (PLC off): "
                              f"{type(exc).__name__}: {exc}") from None
        sampler.sample(view, clock_ms // dt_ms)
        clock_ms += dt_ms
    return clock_ms


def _signal_paths(net, mapping) -> dict:
    """Net input name -> (runtime path, origin 'input' | 'fb_output')."""
    out = {}
    for tr in net.transitions:
        entry = mapping["transitions"][tr.name]
        for key in ("signal", "guard"):
            if key in entry:
                name = tr.input_signal if key == "signal" else tr.guard
                out[name] = (entry[key]["path"], entry[key]["origin"])
    for p in net.places:
        entry = mapping["places"][p.name]
        if p.switch and "switch" in entry:
            out[p.switch] = (entry["switch"], "input")
    missing = [n for n in net.input_names if n not in out]
    if missing:
        raise Pn2plcError(f"the generated program does not say where inputs {', '.join(missing)} come from")
    return out


def _scan(rt, now: float, dt_ms: int | None) -> None:
    """One scan (``dt_ms`` after the previous one; None: the runtime's cycle time); a failing plant
    model is bad input, reported with the time it failed."""
    try:
        if dt_ms is None:
            rt.scan()
        else:
            rt.scan(dt_ms=dt_ms)
    except Pn2plcError:
        raise
    except Exception as exc:  # noqa: BLE001 - raised by the plant's read/write hooks
        raise Pn2plcError(f"the plant model failed at t = {now:.3f} s: {type(exc).__name__}: {exc}") from None


def _consumers(net, mapping, seqs) -> dict:
    """Sequence -> [(request pulse variable, weight)] of the transitions that take its start tokens."""
    out = {}
    for name, marked in seqs.items():
        pulses = []
        for t, tr in enumerate(net.transitions):
            weight = sum(w for p, w in net.pre_arcs[t] if p in marked)
            if not weight:
                continue
            entry = mapping["transitions"][tr.name]
            if entry.get("kind") != "controllable":
                raise Pn2plcError(f"cycles of sequence '{name}' cannot be counted: transition '{tr.name}' takes "
                                  "its start token but is not a service request")
            pulses.append((entry["request"], weight))
        out[name] = pulses
    return out


def supervise(net):
    """The net with monitor places for its constraints (unchanged when it has none or has them)."""
    if not net.constraints or net.monitor_places:
        return net
    from pn2plc.supervisor import synthesize

    return synthesize(net)


def _net(net):
    if isinstance(net, (str, Path)):
        from pn2plc.io import load_net

        net = load_net(net)
    return supervise(net)


def _scenario(plant_file, name: str, options: dict | None):
    """A scenario file (``.yaml``), else the plant file's own scenario ``name`` (its ``scenario(name)``,
    if it has one), else a common one."""
    from pn2plc.sim import faults
    from pn2plc.sim.scenario_file import is_scenario_file, read_scenario_file

    if is_scenario_file(name):
        return read_scenario_file(name)
    own = getattr(load_plant_module(plant_file), "scenario", None)
    found = own(name, **(options or {})) if callable(own) else None
    return found if found is not None else faults.scenario(name, **(options or {}))


class Summary(dict):
    """The summary of a closed-loop run; ``plant_keys`` are the keys the plant model's ``summary()`` added."""

    plant_keys: tuple = ()


def simulate_file(net_path, plant_file, *, seconds: float = DEFAULT_SECONDS, target: str = "codesys",
                  style: str = "oop", dt_ms: int = 10, plot=None, scenario: str | None = None,
                  scenario_options: dict | None = None, stall_seconds: float = DEFAULT_STALL_SECONDS,
                  engine: str = "st", retain: str | None = None, reset_while_running: bool = False) -> dict:
    """What ``pn2plc simulate --engine st --plant ...`` does: run, write the picture, return the summary.

    ``scenario`` is a scenario file (:mod:`pn2plc.sim.scenario_file`), a name the plant
    file's ``scenario(name)`` knows, or one from ``pn2plc.sim.faults.SCENARIOS``;
    ``retain`` and ``reset_while_running`` are generate's options. A ``cell.yaml`` plant runs the cell's resources
    (:mod:`pn2plc.sim.cell_plant`); its ``scenario`` is a scenario file, and ``engine="reference"``
    runs the net on the reference engine instead of the emitted code. The summary has
    ``cycles, violations, faults, deadlock, seconds, scans`` (plus ``stalled``,
    ``target``, ``style``, with a scenario ``scenario`` and its ``notes``, and
    whatever the plant's ``summary()`` adds, named in its ``plant_keys``).
    """
    from pn2plc.sim.timeline import write_svg

    if Path(plant_file).suffix in (".yaml", ".yml"):  # a cell description: its resources are the plant
        from pn2plc.sim.cell_plant import simulate_cell_file

        return simulate_cell_file(net_path, plant_file, seconds=seconds, scenario_path=scenario, target=target,
                                  style=style, dt_ms=dt_ms, plot=plot, stall_seconds=stall_seconds, engine=engine)
    if engine != "st":
        raise Pn2plcError("--plant PLANT.py runs the emitted code: use it with --engine st")
    chosen = _scenario(plant_file, scenario, scenario_options) if scenario else None
    net = _net(net_path)
    result = run(net, plant_file=plant_file, target=target, style=style, seconds=seconds, dt_ms=dt_ms,
                 scenario=chosen, stall_seconds=min(stall_seconds, seconds), retain=retain,
                 reset_while_running=reset_while_running)
    if plot is not None:
        if hasattr(result.plant, "write_svg"):  # a plant with a picture of its own (the warehouse's SUs)
            result.plant.write_svg(plot)
        else:
            write_svg(result.timeline, plot, title=f"{net.name}: services, levels and temperatures")
    summary = Summary(result.summary)
    if chosen is not None:
        summary["scenario"] = chosen.name
        summary["notes"] = dict(chosen.notes)
    if hasattr(result.plant, "summary"):  # what the plant model observed (e.g. the warehouse's missions)
        observed = {k: v for k, v in result.plant.summary().items() if k not in summary}
        summary.update(observed)
        summary.plant_keys = tuple(observed)
    return summary
