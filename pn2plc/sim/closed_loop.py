"""Closed loop: the emitted project in the embedded runtime against a plant model.

``run(net, plant=...)`` emits the net's coordination program together with its
service FBs, loads the emitted files into the IEC runtime (as a PLC would),
scans it for ``seconds`` with the plant's ``read``/``write`` hooks around every
scan, and summarises:

- ``cycles``: completed cycles per sequence. A sequence is a connected
  component of the plant places; a cycle completes whenever a token comes
  back to one of its initially marked places. Tokens are conserved there, so
  returns = m - m0 + consumed, where consumed counts the request pulses of the
  controllable transitions that take tokens from those places (a token that
  returns and leaves again in one scan is still counted);
- ``violations``: the plant's physical-rule counts (scans in breach);
- ``faults``: the program's FAULT counter (events the net did not expect);
- ``deadlock``: the marking has not changed for ``stall_seconds`` at the end of
  the run and no service FB is running; ``stalled`` drops the second part;
- ``seconds``, ``scans``.

A scenario (``pn2plc.sim.faults``) can change the plant and act on the
program at given times.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
from dataclasses import dataclass, field
from pathlib import Path

from pn2plc.errors import Pn2plcError
from pn2plc.model import MONITOR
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


@dataclass
class RunResult:
    summary: dict
    timeline: Timeline
    markings: list  # per scan: tuple of markings (only with record_markings=True)
    faults_at: list  # seconds of scans in which the FAULT counter grew
    plant: object = None
    inputs: list = field(default_factory=list)  # per scan: the net's input signals as the program saw them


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
        record_inputs: bool = False, emitted=None) -> RunResult:
    """Run the closed loop; ``net`` is a PetriNet or a path to a net file.

    Constraints that have no monitor place yet are synthesized first
    (``supervise``), as ``pn2plc simulate`` does without ``--plant-only``.
    ``plant`` is a plant object, or give ``plant_file`` (and ``plant_options``).
    ``scenario`` (``pn2plc.sim.faults.Scenario``) adds plant options and timed
    actions on the runtime. ``emitted`` reuses an ``emit_project`` result.
    ``record_inputs`` keeps, per scan, the value of every net input as the
    program read it (FB completions and program inputs), so the run can be
    replayed on the reference semantics.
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
        plant = load_plant_module(plant_file).create_plant(dt_ms=dt_ms, **options)
    emitted = emitted or emit_project(net, target=target, style=style)
    project = load_runtime_project(emitted)
    rt = Runtime(project, program=emitted.program, dt_ms=dt_ms, plant=plant)

    place_paths = [emitted.mapping["places"][p.name]["marking"] for p in net.places]
    seqs = sequences(net)
    consumers = _consumers(net, emitted.mapping, seqs)
    services = {inst: info for inst, info in emitted.services.items()}
    timeline = Timeline(names={k: v["services"] for k, v in services.items()},
                        services={k: [] for k in services})
    scans = int(round(seconds * 1000.0 / dt_ms))
    sample_every = max(1, int(round(sample_ms / dt_ms)))
    consumed = {name: 0 for name in seqs}
    markings = []
    faults_at = []
    previous = tuple(rt.read(path) for path in place_paths)
    last_change = 0
    fault_count = 0
    # Scenario actions happen in time order; one waiting for its condition holds back the later ones.
    actions = sorted(scenario.actions, key=lambda a: a.at_s) if scenario is not None else []
    pending = list(actions)
    signal_paths = _signal_paths(net, emitted.mapping) if record_inputs else {}
    inputs = []
    for k in range(scans):
        now = k * dt_ms / 1000.0
        while pending and pending[0].ready(rt, now):
            pending.pop(0).apply(rt, now)
        for action in actions:
            action.tick(rt, now)
        if record_inputs:  # FB outputs as this scan reads them (the plant writes program inputs in the scan)
            row = {name: bool(rt.read(path)) for name, (path, origin) in signal_paths.items() if origin != "input"}
        _scan(rt, now)
        if record_inputs:
            row.update({name: bool(rt.read(path)) for name, (path, origin) in signal_paths.items()
                        if origin == "input"})
            inputs.append(row)
        marking = tuple(rt.read(path) for path in place_paths)
        for name, pulses in consumers.items():
            for path, weight in pulses:
                if rt.read(path):
                    consumed[name] += weight
        if marking != previous:
            last_change = k + 1
            previous = marking
        if record_markings:
            markings.append(marking)
        count = rt.read("FAULT_COUNT")
        if count != fault_count:
            faults_at.append(round((k + 1) * dt_ms / 1000.0, 3))
            fault_count = count
        if k % sample_every == 0 or k == scans - 1:
            timeline.times.append(round((k + 1) * dt_ms / 1000.0, 3))
            for inst in services:
                number = int(rt.read(f"{inst}.SERVICE"))
                timeline.services[inst].append(-number if rt.read(f"{inst}.SUSPENDED") else number)
            if hasattr(plant, "sample"):
                for key, value in plant.sample().items():
                    timeline.values.setdefault(key, []).append(value)
    cycles = {name: int(sum(previous[i] - net.places[i].marking for i in marked) + consumed[name])
              for name, marked in seqs.items()}
    running = any(rt.read(f"{inst}.NSERVICES") > 0 for inst in services)
    stalled = (scans - last_change) * dt_ms / 1000.0 >= stall_seconds
    summary = {
        "cycles": cycles,
        "violations": dict(getattr(plant, "violations", {})),
        "faults": int(fault_count),
        "deadlock": bool(stalled and not running),
        "seconds": round(scans * dt_ms / 1000.0, 3),
        "scans": scans,
        "stalled": bool(stalled),
        "target": target,
        "style": style,
    }
    return RunResult(summary, timeline, markings, faults_at, plant, inputs)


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


def _scan(rt, now: float) -> None:
    """One scan; a failing plant model is bad input, reported with the time it failed."""
    try:
        rt.scan()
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
    """The plant file's own scenario ``name`` (its ``scenario(name)``, if it has one), else a common one."""
    from pn2plc.sim import faults

    own = getattr(load_plant_module(plant_file), "scenario", None)
    found = own(name, **(options or {})) if callable(own) else None
    return found if found is not None else faults.scenario(name, **(options or {}))


class Summary(dict):
    """The summary of a closed-loop run; ``plant_keys`` are the keys the plant model's ``summary()`` added."""

    plant_keys: tuple = ()


def simulate_file(net_path, plant_file, *, seconds: float = DEFAULT_SECONDS, target: str = "codesys",
                  style: str = "oop", dt_ms: int = 10, plot=None, scenario: str | None = None,
                  scenario_options: dict | None = None, stall_seconds: float = DEFAULT_STALL_SECONDS,
                  engine: str = "st") -> dict:
    """What ``pn2plc simulate --engine st --plant ...`` does: run, write the picture, return the summary.

    ``scenario`` is a name the plant file's ``scenario(name)`` knows, else one from
    ``pn2plc.sim.faults.SCENARIOS``. A ``cell.yaml`` plant runs the cell's resources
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
                 scenario=chosen, stall_seconds=min(stall_seconds, seconds))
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
