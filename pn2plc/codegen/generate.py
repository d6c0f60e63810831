"""generate(net, ...) -> GeneratedProject: the library entry point of code generation.

mapping.json (``GeneratedProject.mapping``, format 1; keys in this order, same
input -> same bytes)::

    format, generator, net, input {file, sha256}, target, style, alloc,
    program            name of the coordination POU (<NET>_COORDINATION)
    file               file holding it (<stem>.xml, or <program>.st)
    files              every code file of the output (what an importer or a harness loads)
    body_first_line    file line of body line 1 (.st files; 1 for XML, where lines
                       count inside the POU body text)
    marking_type       INT | DINT
    inputs             [{name: IEC VAR_INPUT, original: net name}] (signals, guards, switches)
    fault_count, overflow   output variable names
    controls   {ENABLE, RESET, ACK: the program's control inputs}
    latched    {uncontrollable transition: its latched fault (FaultsLatched.<member>)}
    fault_active, reset_refused   output variable names
    retain     none | markings | all: what a warm start keeps (the RETAIN variables)
    on_fault   hold | continue: the net's fault policy the code implements
    reset_while_running   whether RESET is taken while a service runs
    alloc_fault        (alloc dynamic only) the BOOL output PN_ALLOC_FAULT: __NEW failed, no scan runs
    places     {name: {index, marking: where its marking is read (Marking.<member>), kind,
                       switch?: input, lines: [body lines of statements that change it]}}
    transitions {name: {index, kind, priority, candidate: flag path,
                        lines: {evaluate, fire, fault?},
                        controllable:   request (variable), request_is_output, drives [INST.PIN],
                                        guard? {origin: input|fb_output, path}
                        uncontrollable: edge, fault (Faults.<member>), signal {origin, path}
                        timed:          delay_ms, timer (PN_TMR[k]; PN_TMR_k on the plcopen target)}}
    instances  {name: {name: IEC name, type, external, call: event|always|never,
                       nservices?: its NSERVICES output (service FBs), line}}
    configuration  (iec, plcopen) {configuration, resource, task, instance, interval}: the names of
               the one configuration, its task and program instance, the interval an IEC literal
    stand_ins  (iec) the types the file declares as interface-only stand-ins of external FB types

A harness drives ``inputs`` by name, overwrites ``signal.path`` of FB-driven
events before each scan, and reads markings, requests and fault flags by path.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import orjson

from pn2plc import iec
from pn2plc.codegen import targets
from pn2plc.codegen.names import comment_text, file_stem, too_long
from pn2plc.codegen.oop import ALLOC_FAULT
from pn2plc.codegen.plan import NetPlan, plan_net
from pn2plc.codegen.program import DEFAULT_RETAIN, RETAIN_CHOICES, build_program, watch_types
from pn2plc.codegen.scan import latched_flag
from pn2plc.errors import ModelError, Pn2plcError
from pn2plc.source_date import source_date

STYLES = (targets.OOP, targets.FLAT)
ALLOCS = ("static", "dynamic")
MAPPING_FORMAT = 1
# fileHeader/@creationDateTime when SOURCE_DATE_EPOCH is not set: fixed, so output is reproducible.
DEFAULT_CREATION = "2000-01-01T00:00:00"


@dataclass(frozen=True)
class GenerateOptions:
    target: str = "codesys"
    style: str = "oop"
    alloc: str = "static"
    bounds: object = None  # {place: largest |marking|} or PlaceBounds; None: unknown (DINT + guard); "auto": analyse
    creation_datetime: str | None = None  # fileHeader timestamp; default SOURCE_DATE_EPOCH or fixed
    product_version: str = "pn2plc"  # fileHeader/@productVersion suffix
    warnings: tuple = ()  # said in the header and the report, e.g. that the supervisor is not proven
    dt_ms: int = 10  # task interval of the targets that write a configuration (iec, plcopen)
    retain: str = DEFAULT_RETAIN  # what a warm start keeps: none | markings | all
    reset_while_running: bool = False  # take RESET while a service runs (FBs that abort on RESET)
    work_bound: bool = False  # count the statements per scan for the report even over work_bound.REPORT_LIMIT


@dataclass
class GeneratedProject:
    name: str  # the net name
    stem: str  # portable file name stem derived from it
    program: str  # name of the coordination POU
    target: str
    style: str
    alloc: str
    files: dict  # {relative file name: bytes}
    mapping: dict
    # makes the text report: its statement count (work_bound.report_line) parses the emitted files
    # again, so it is made when ``report`` is first read, not by every caller of generate
    make_report: Callable[[], str] = field(repr=False, compare=False)
    project: iec.Project = field(repr=False, default=None)
    plan: NetPlan = field(repr=False, default=None)
    # What generation itself warns about (an empty net, identifiers too long for the target);
    # also in the report. GenerateOptions.warnings come from the caller and are not repeated here.
    warnings: tuple = ()
    _report: str | None = field(repr=False, compare=False, init=False, default=None)

    @property
    def report(self) -> str:
        """The text report."""
        if self._report is None:
            self._report = self.make_report()
        return self._report

    def mapping_json(self) -> bytes:
        # orjson writes what json.dumps(indent=2, ensure_ascii=False) writes, byte for byte, 20 times
        # faster: Python's json has no C encoder for indented output (0.3 s of a 10k-transition run)
        return orjson.dumps(self.mapping, option=orjson.OPT_INDENT_2) + b"\n"


def source_digest(net) -> tuple[str | None, str | None]:
    """(file name, sha256) of the file the net came from, when it still exists."""
    if not net.source:
        return None, None
    path = Path(net.source)
    try:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        digest = None
    return path.name, digest


def header_text(net, plan: NetPlan, options: GenerateOptions) -> str:
    from pn2plc import __version__
    from pn2plc.codegen.fb_interface import external_interfaces, interface_lines, standard_lines

    name, digest = source_digest(net)
    lines = [f"Generated by pn2plc {__version__} - do not edit, regenerate from the net.",
             f"Net: {net.name}",
             f"Input: {name or '(not from a file)'}" + (f" sha256 {digest}" if digest else ""),
             f"Target: {options.target}; style: {options.style}; alloc: {options.alloc}",
             "Scan contract: events, uncontrollable phase, timed phase, one-pass controllable phase, "
             "FB calls (SEMANTICS.md).",
             f"Call {plan.program} once per cycle from exactly one cyclic task, and from nowhere else:",
             "every call is one scan. Timed transitions run on TON: a delay is accurate to one task cycle.",
             *policy_lines(net, options)]
    lines += [f"WARNING: {warning}" for warning in options.warnings]
    lines += interface_lines(external_interfaces(plan))
    lines += standard_lines(plan)
    return "\n   ".join(comment_text(line) for line in lines)


def policy_lines(net, options: GenerateOptions) -> list:
    """What the header and the report say about faults, restarts and RESET."""
    faults = {"hold": "on_fault hold: no request fires while a fault is latched (until ACK)",
              "continue": "on_fault continue: a latched fault only informs, requests go on firing"}[net.on_fault]
    kept = {"none": "nothing (a warm start is a cold start)",
            "markings": "the marking and the bound FB instances",
            "all": "the marking, the bound FB instances, the latched faults and FAULT_COUNT"}[options.retain]
    from pn2plc.model.handshakes import EXECUTE, request_pins

    runs = "a service or command" if any(pin.handshake == EXECUTE for pin in request_pins(net)) else "a service"
    reset = f"taken while {runs} runs (--reset-while-running)" if options.reset_while_running else \
        f"refused while {runs} runs (RESET_REFUSED)"
    lines = [f"Faults: {faults}.", f"Retain {options.retain}: a warm start keeps {kept}.", f"RESET: {reset}."]
    return lines + request_lines(net)


def request_lines(net) -> list:
    """What the header and the report say about the request handshakes (SEMANTICS.md)."""
    from pn2plc.model.handshakes import EXECUTE, request_pins

    pins = request_pins(net)
    if not pins:
        return []
    lines = ["Requests: a request pin is FALSE at one FB call at least between two requests (the next "
             "request waits a scan), so an FB that detects its rising edge sees each one."]
    for pin in pins:
        if pin.handshake == EXECUTE:
            lines.append(f"Handshake execute: {pin.name} is held TRUE from its request until {pin.ends_text} rises.")
    return lines


def creation_datetime(options: GenerateOptions) -> str:
    if options.creation_datetime:
        return options.creation_datetime
    moment = source_date()
    return DEFAULT_CREATION if moment is None else moment.strftime("%Y-%m-%dT%H:%M:%S")


def _check(options: GenerateOptions):
    target = targets.get(options.target)
    if options.style not in STYLES:
        raise Pn2plcError(f"unknown style {options.style!r} (expected {', '.join(STYLES)})")
    if options.alloc not in ALLOCS:
        raise Pn2plcError(f"unknown alloc {options.alloc!r} (expected {', '.join(ALLOCS)})")
    target.check(options.style)
    if not isinstance(options.dt_ms, int) or isinstance(options.dt_ms, bool) or options.dt_ms < 1:
        raise Pn2plcError(f"the task interval dt_ms must be a whole number of milliseconds >= 1, not {options.dt_ms!r}")
    if options.retain not in RETAIN_CHOICES:
        raise Pn2plcError(f"unknown retain {options.retain!r} (expected {', '.join(RETAIN_CHOICES)})")
    if not isinstance(options.reset_while_running, bool):
        raise Pn2plcError(f"reset_while_running must be True or False, not {options.reset_while_running!r}")
    if not isinstance(options.work_bound, bool):
        raise Pn2plcError(f"work_bound must be True or False, not {options.work_bound!r}")
    if options.alloc == "dynamic" and options.style != "oop":
        raise Pn2plcError("--alloc dynamic applies to the oop style only")
    return target


def build_project(net, options: GenerateOptions) -> tuple[iec.Project, NetPlan, dict]:
    """The IEC model of the whole output (no rendering yet) and the mapping."""
    from pn2plc.codegen.library import fb_catalog

    target = _check(options)
    from pn2plc.codegen.bounds import PlaceBounds, place_bounds

    bounds = options.bounds
    if bounds == "auto":
        bounds = place_bounds(net)
    if isinstance(bounds, PlaceBounds):
        bounds = bounds.values
    elif bounds is not None and not isinstance(bounds, dict):
        raise Pn2plcError("bounds must be a {place: bound} mapping, PlaceBounds, 'auto' or None")
    catalog = fb_catalog()
    services = _service_library(target)
    if services is not None:
        from pn2plc.services import bind_instances, codegen_catalog

        catalog = {**codegen_catalog(services), **catalog}
    try:  # what this target cannot write for the net: located in the net file as the loader's checks are
        plan = plan_net(net, bounds=bounds, library=catalog, target=target)
        target.check_plan(plan)
    except ModelError as error:
        from pn2plc.io.yaml_net import locate_in_net_file

        raise locate_in_net_file(error, getattr(net, "source", None)) from None
    if services is not None:  # a shipped service FB acts on the device FB its pointer names
        bind_instances(services, dict(net.instances), library_types_only=True)
    header = header_text(net, plan, options)
    if options.style == "flat":
        from pn2plc.codegen.flat import FlatStyle

        style = FlatStyle()
        data_types, pous = (), ()
    else:
        from pn2plc.codegen.oop import OopStyle, runtime_units

        style = OopStyle(options.alloc)
        data_types, pous = runtime_units(plan, options.alloc)
    program, mapping = build_program(plan, style, header, target.printer(), retain=options.retain,
                                     reset_while_running=options.reset_while_running)
    data_types = watch_types(plan) + tuple(data_types)  # the Marking and Faults outputs' STRUCTs
    # FB types of the instances that the library ships go into the project too.
    from pn2plc.codegen.library import units_for

    shipped = [i.type for i in plan.instances if not i.external]
    lib_types, lib_pous = units_for(shipped)
    interfaces = ()
    if services is not None:  # service FBs and device FBs described by specs (library/silos, ...)
        wanted = sorted({t for t in shipped if t in services}, key=str.upper)
        interfaces, service_pous = services.units(wanted, form=target.service_form)
        lib_pous = tuple(lib_pous) + tuple(service_pous)
    have = {d.name.upper() for d in data_types} | {p.name.upper() for p in pous}
    data_types = tuple(data_types) + tuple(d for d in lib_types if d.name.upper() not in have)
    pous = tuple(pous) + tuple(p for p in lib_pous if p.name.upper() not in have)
    project = iec.Project(net.name, tuple(data_types), tuple(pous) + (program,), tuple(interfaces), header)
    return project, plan, mapping


def _service_library(target):
    """The shipped service-FB library, for targets that can carry it.

    Service FBs need methods, interfaces and POINTER TO; on a target without them
    (``service_form`` None) the FB types stay external."""
    if target.service_form is None:
        return None
    from pn2plc.services import Library

    return Library()


def generate(net, target: str = "codesys", style: str = "oop", alloc: str = "static", retain: str = DEFAULT_RETAIN,
             reset_while_running: bool = False, **more) -> GeneratedProject:
    """Generate the code of ``net`` for one target (see GenerateOptions for ``more``)."""
    from pn2plc.gc_pause import paused_gc

    # Generation allocates millions of small objects that all stay alive until the
    # end; the cyclic collector would rescan them again and again (superlinear time).
    with paused_gc():
        return _generate(net, GenerateOptions(target=target, style=style, alloc=alloc, retain=retain,
                                              reset_while_running=reset_while_running, **more))


def _generate(net, options: GenerateOptions) -> GeneratedProject:
    if options.bounds == "auto":  # analysed once, so the report can say what proved them
        from dataclasses import replace

        from pn2plc.codegen.bounds import place_bounds

        options = replace(options, bounds=place_bounds(net))
    project, plan, mapping = build_project(net, options)
    from pn2plc import __version__

    name, digest = source_digest(net)
    target = targets.get(options.target)
    files, program_file, first_line = target.emit(project, plan, options)
    full = {
        "format": MAPPING_FORMAT,
        "generator": f"pn2plc {__version__}",
        "net": net.name,
        "input": {"file": name, "sha256": digest},
        "target": options.target, "style": options.style, "alloc": options.alloc,
        "program": plan.program,
        "file": program_file,
        "files": sorted(files),
        "body_first_line": first_line,
        "marking_type": plan.marking_type,
        "inputs": [{"name": n, "original": o} for n, o in plan.inputs],
        "fault_count": "FAULT_COUNT",
        "overflow": "OVERFLOW",
        **({"alloc_fault": ALLOC_FAULT} if options.alloc == "dynamic" else {}),
        "controls": {"ENABLE": "ENABLE", "RESET": "RESET", "ACK": "ACK"},
        "latched": {net.transitions[t].name: latched_flag(plan, t) for t in plan.fault_index},
        "fault_active": "FAULT_ACTIVE",
        "reset_refused": "RESET_REFUSED",
        "retain": options.retain,
        "on_fault": net.on_fault,
        "reset_while_running": options.reset_while_running,
        "places": mapping["places"],
        "transitions": mapping["transitions"],
        "instances": mapping["instances"],
        "pins": mapping["pins"],
        **target.mapping_extra(plan, options),
    }
    warnings = generation_warnings(net, plan, project.pou(plan.program), options.target)
    report = report_text(net, plan, options, files, warnings)
    return GeneratedProject(net.name, file_stem(net.name), plan.program, options.target, options.style, options.alloc, files, full,
                            report, project, plan, warnings)


def generation_warnings(net, plan: NetPlan, program: iec.Pou, target: str) -> tuple:
    """What the user should hear about the generated code: an empty net, and identifiers
    longer than the target's documented limit (its ``identifier_limit``)."""
    warnings = []
    if not net.places:
        warnings.append("the net has no places: the program keeps no marking (its place arrays are "
                        "ARRAY[1..1], IEC 61131-3 has no empty arrays)")
    if not net.transitions:
        warnings.append("the net has no transitions: nothing ever fires")
    names = [program.name]
    for var_list in program.var_lists:
        for variable in var_list.variables:
            names.append(variable.name)
            if isinstance(variable.type, iec.Derived):
                names.append(variable.type.name)
    warnings += targets.get(target).warnings(plan)
    limit = targets.get(target).identifier_limit
    for name in too_long(names, limit):
        warnings.append(f"identifier {name} is {len(name)} characters long, over the "
                        f"{limit}-character limit of the {target} target; shorten the "
                        f"name it comes from")
    return tuple(warnings)


def report_text(net, plan: NetPlan, options: GenerateOptions, files: dict, warnings: tuple = ()) -> Callable[[], str]:
    """The report, as the function that makes its text: what it says of the net, plan and files is
    read now; the statement count (work_bound.report_line, costly) is made when the function runs."""
    from pn2plc.codegen.bounds import marking_type_note
    from pn2plc.codegen.work_bound import report_line

    s = net.summary()
    lines = [f"pn2plc generate: net '{net.name}' -> {plan.program}",
             f"target {options.target}, style {options.style}, alloc {options.alloc}",
             f"places {s['places']} (monitors {s['monitor_places']}), transitions {s['transitions']} "
             f"({s['by_kind']['controllable']} controllable, {s['by_kind']['uncontrollable']} uncontrollable, "
             f"{s['by_kind']['timed']} timed), arcs {s['arcs']}",
             marking_type_note(plan, options.bounds),
             f"inputs {len(plan.inputs)}, requests {len(plan.requests)} "
             f"({sum(plan.request_is_output.values())} as outputs), FAULT flags {len(plan.fault_index)}",
             None,  # the statement count: made by text()
             *policy_lines(net, options)]
    counted = lines.index(None)
    lines += [f"WARNING: {warning}" for warning in (*options.warnings, *warnings)]
    external = sorted({i.type for i in plan.instances if i.external})
    if plan.instances:
        lines.append(f"FB instances {len(plan.instances)}; external FB types (not in library/, declared and "
                     f"called only): {', '.join(external) if external else 'none'}")
    renames = renamed_names(plan)
    if renames:
        lines.append(f"names changed to be valid, unique IEC identifiers ({len(renames)}):")
        lines += [f"  {what} {original!r} -> {name}" for what, original, name in renames]
    lines.append("files:")
    for name in sorted(files):
        lines.append(f"  {name}: {len(files[name])} bytes")
    files, program, opaque = dict(files), plan.program, tuple(sorted({i.type for i in plan.instances}))

    def text() -> str:
        lines[counted] = report_line(files, program, opaque, force=options.work_bound)
        return "\n".join(lines) + "\n"
    return text


def renamed_names(plan: NetPlan) -> list:
    """(what, net name, IEC name) of every program-level name that differs from the net's."""
    out = [("input", original, name) for name, original in plan.inputs if name != original]
    out += [("request of", plan.net.transitions[t].name, name) for t, name in plan.requests.items()
            if name != plan.net.transitions[t].name]
    out += [("instance", i.original, i.name) for i in plan.instances if i.name != i.original]
    return out
