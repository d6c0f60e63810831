"""PNML (ISO/IEC 15909-2) in and out.

``read_pnml(path)`` gives a :class:`~pn2plc.model.PetriNet`; ``read_pnml_document``
also gives the layout (node positions) and the PNML ids; ``write_pnml`` writes
2009-grammar ``ptnet`` PNML that pn2plc reads back to an equal model.

Names. A node's PetriNet name is its ``<name>`` text when that is present and
unique, else its PNML id; either is made readable and safe (ASCII letters,
digits and ``_``: ``"send mail"`` -> ``send_mail``, ``t1.1`` -> ``t1_1``), and
a clash left after that gets a ``_2``, ``_3``... suffix in document order.
When the PNML id differs from the chosen name it is kept in ``label``, and the
writer uses a label that is a valid XML id as the PNML id again, so
pnml -> yaml -> pnml keeps node ids (arc ids are regenerated).

Nothing is changed silently: every name that is not the node's ``<name>`` (made
an identifier, a duplicate named by its id, a ``_2`` suffix), parallel arcs
whose weights are added up, a broken position that is dropped and pn2plc data
of a node that no longer exists is a :class:`PnmlWarning` of the document
(``file:line: warning: element: message``); :func:`read_pnml` writes them to
stderr.

What PNML cannot say (controllability, timing, FB bindings, constraints,
instances, monitor places) comes, in increasing precedence, from:

1. a ``<toolspecific tool="pn2plc">`` block written by :func:`write_pnml`,
2. a side file (YAML, see :func:`read_side_file`),
3. ``uncontrollable`` patterns (fnmatch, e.g. ``END_*``) on transition names.

Without any of them every transition is controllable.
"""

from __future__ import annotations

import fnmatch
import json
import re
import sys
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

from pn2plc.errors import ModelError, Pn2plcError
from pn2plc.io import safexml
from pn2plc.io.pnml_read import PN2PLC_TOOL, PnmlWarning, RawNet, read_raw
from pn2plc.model import (
    CONTROLLABLE,
    EDGES,
    HOLD,
    KINDS,
    MONITOR,
    ON_FAULT_POLICIES,
    PLANT,
    TIMED,
    UNCONTROLLABLE,
    Constraint,
    PetriNet,
    Place,
    Transition,
    did_you_mean,
    parse_duration,
)
from pn2plc.model.constraint import ConstraintSyntaxError, parse_constraints_text

__all__ = ["PnmlDocument", "PnmlWarning", "read_pnml", "read_pnml_document", "write_pnml", "read_side_file",
           "readable_name", "SIDE_FILE_KEYS", "TRANSITION_KEYS"]

SIDE_FILE_KEYS = ("name", "uncontrollable", "transitions", "constraints", "instances")
TRANSITION_KEYS = ("kind", "request", "event", "signal", "guard", "priority", "edge", "delay",
                   "observable", "label")
MAX_SIDE_FILE_BYTES = 4 * 1024 * 1024


@dataclass(frozen=True)
class PnmlDocument:
    """A PNML net as pn2plc reads it: the model plus what the model has no room for."""

    net: PetriNet
    net_id: str
    layout: dict = field(default_factory=dict)  # node name -> (x, y) from <graphics><position>
    ids: dict = field(default_factory=dict)  # node name -> PNML id
    pages: tuple = ()  # page ids in document order (the model is flat)
    # node name -> other tools' <toolspecific> blocks on that node (bytes); write_pnml
    # re-emits them when given this document. Net- and page-level blocks describe the
    # whole net (e.g. NUPN units) and would be wrong after an edit, so they are dropped.
    toolspecific: dict = field(default_factory=dict)
    # What reading changed or dropped (names made identifiers, parallel arcs added up...).
    warnings: tuple = ()


# ------------------------------------------------------------------------------- names
_NOT_WORD = re.compile(r"[^A-Za-z0-9_]+")
_UNDERSCORES = re.compile(r"__+")


def readable_name(text: str | None, prefix: str = "n") -> str:
    """ASCII letters, digits and single underscores; '' when nothing usable is left.

    ``prefix`` goes in front of a name that would start with a digit."""
    if not text:
        return ""
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode("ascii")
    name = _UNDERSCORES.sub("_", _NOT_WORD.sub("_", ascii_text)).strip("_")
    if name and name[0].isdigit():
        name = f"{prefix}_{name}"
    return name


def _choose_names(raw: RawNet) -> tuple[dict[str, str], dict[str, str]]:
    """PNML id -> PetriNet name, unique over places and transitions together, and
    PNML id -> why the name is not the node's ``<name>`` (for the import's warnings)."""
    nodes = list(raw.nodes.values())
    prefix = {"place": "p", "transition": "t"}
    from_name = {n.id: readable_name(n.name, prefix[n.tag]) for n in nodes}
    users: dict[str, list] = {}
    for n in nodes:
        if from_name[n.id]:
            users.setdefault(from_name[n.id], []).append(n)
    chosen: dict[str, str] = {}
    changes: dict[str, str] = {}
    taken: set[str] = set()
    for n in nodes:
        candidate = from_name[n.id]
        if candidate and len(users[candidate]) == 1:
            source, reason = n.name, None
        else:
            source = n.id
            candidate = readable_name(n.id, prefix[n.tag]) or f"{prefix[n.tag]}{len(chosen) + 1}"
            if n.name and from_name[n.id]:
                other = next(o for o in users[from_name[n.id]] if o is not n)
                where = f"{other.tag} '{other.id}' (line {other.line})"
                if other.name == n.name:
                    clash = f"is also used by {where}"
                elif from_name[n.id] == n.name:
                    clash = f"is also what the name {other.name!r} of {where} reads as"
                else:
                    clash = f"reads as {from_name[n.id]!r}, as does the name {other.name!r} of {where}"
                reason = f"the name {n.name!r} {clash}; names must be unique: named by its id"
            elif n.name:
                reason = f"the name {n.name!r} has no letter or digit: named by its id"
            else:
                reason = None
        name, k = candidate, 2
        while name in taken:
            name = f"{candidate}_{k}"
            k += 1
        taken.add(name)
        chosen[n.id] = name
        if reason is not None:
            changes[n.id] = f"{reason}, {name!r}"
        elif name != source:
            what = "name" if source == n.name else "id"
            if name == candidate:
                changes[n.id] = f"{what} {source!r} is not an identifier: named {name!r}"
            elif candidate == source:
                changes[n.id] = f"{what} {source!r} is taken by another node: named {name!r}"
            else:
                changes[n.id] = f"{what} {source!r} reads as {candidate!r}, which is taken: named {name!r}"
    return chosen, changes


# ------------------------------------------------------------------------------- reading
def read_pnml(path, net_id: str | None = None, uncontrollable=(), side_file=None, *, warn=None,
              **options) -> PetriNet:
    """The P/T net of a PNML file as a PetriNet (see the module notes for names and bindings).

    Each :class:`PnmlWarning` (what reading changed) is passed to ``warn``; by default it is
    written to stderr as ``file:line: warning: ...``, so that no change goes unsaid."""
    document = read_pnml_document(path, net_id=net_id, uncontrollable=uncontrollable, side_file=side_file,
                                  **options)
    for warning in document.warnings:
        (warn or print_warning)(warning)
    return document.net


def print_warning(warning: PnmlWarning) -> None:
    sys.stderr.write(f"{warning}\n")


def read_pnml_document(path, net_id: str | None = None, uncontrollable=(), side_file=None, *,
                       max_bytes: int | None = None, max_depth: int = safexml.DEFAULT_MAX_DEPTH) -> PnmlDocument:
    """The net plus its layout, PNML ids and pages.

    ``net_id`` picks one ``<net>`` of a document holding several (required then);
    ``uncontrollable`` are fnmatch patterns on transition names or PNML ids;
    ``side_file`` is the YAML of :func:`read_side_file`. ``max_bytes`` defaults to
    64 MiB (or ``PN2PLC_MAX_XML_BYTES``), ``max_depth`` to 256 nested elements.
    Raises Pn2plcError naming the file, line and element.
    """
    file = str(path)
    limit = max_bytes if max_bytes is not None else safexml.max_bytes_from_env()
    tree = safexml.parse_file(path, max_bytes=limit, max_depth=max_depth)
    raw = read_raw(tree, file, net_id)
    try:
        return _build(raw, Path(path), uncontrollable, side_file)
    except ModelError as error:
        raise error.located(file=file) from None


def _build(raw: RawNet, path: Path, uncontrollable, side_file) -> PnmlDocument:
    file = raw.file
    names, renamed = _choose_names(raw)
    net_name = readable_name(raw.name) or readable_name(raw.id) or readable_name(path.stem) or "net"
    warnings = list(raw.warnings)

    places: dict[str, dict] = {}
    transitions: dict[str, dict] = {}
    for ident, node in raw.nodes.items():
        name = names[ident]
        label = ident if ident != name else None
        if node.tag == "place":
            places[ident] = {"name": name, "marking": node.marking, "label": label}
        else:
            transitions[ident] = {"name": name, "label": label, "pre": {}, "post": {}}
    first_arc = {}
    for arc in raw.arcs:
        if arc.source in places:
            side, place, transition = "pre", arc.source, arc.target
        else:
            side, place, transition = "post", arc.target, arc.source
        arcs = transitions[transition][side]
        # Parallel arcs add up: a P/T arc inscription is a multiplicity.
        if place in arcs:
            first = first_arc[(side, place, transition)]
            warnings.append(PnmlWarning(
                f"a second arc from '{arc.source}' to '{arc.target}' (the first is arc '{first.id}', line "
                f"{first.line}): their weights are added, {arcs[place]} + {arc.weight} = {arcs[place] + arc.weight}",
                file, arc.line, f"arc '{arc.id}'"))
        else:
            first_arc[(side, place, transition)] = arc
        arcs[place] = arcs.get(place, 0) + arc.weight
    constraints: list[Constraint] = []
    instances: dict = {}
    on_fault = HOLD
    named_by_tool: set[str] = set()
    if raw.toolspecific is not None:
        net_name, constraints, instances, on_fault = _apply_toolspecific(raw, places, transitions, net_name,
                                                               constraints, instances, named_by_tool, warnings)
    net_named = raw.id in named_by_tool  # ids are unique over the net and its nodes
    for ident, change in renamed.items():
        if ident not in named_by_tool:
            node = raw.nodes[ident]
            warnings.append(PnmlWarning(change, file, node.line, f"{node.tag} '{ident}'"))
    # From here on names may have changed (toolspecific): index by name.
    by_name = {t["name"]: t for t in transitions.values()}
    place_names = {ident: p["name"] for ident, p in places.items()}
    if side_file is not None:
        side = read_side_file(side_file)
        net_name = side.get("name", net_name)
        net_named = net_named or "name" in side
        _apply_side_transitions(side, by_name, transitions, str(side_file))
        if "constraints" in side:
            constraints = _side_constraints(side["constraints"], places, str(side_file))
        if "instances" in side:
            instances = side["instances"]
        uncontrollable = list(side.get("uncontrollable", [])) + list(uncontrollable)
    _apply_patterns(uncontrollable, by_name, transitions, file)

    place_objects = []
    for p in places.values():
        place_objects.append(Place(name=p["name"], marking=p["marking"], kind=p.get("kind", PLANT),
                                   switch=p.get("switch"), constraint=p.get("constraint"), label=p["label"]))
    transition_objects = []
    for t in transitions.values():
        pre = {place_names[p]: w for p, w in t["pre"].items()}
        post = {place_names[p]: w for p, w in t["post"].items()}
        transition_objects.append(Transition(
            name=t["name"], kind=t.get("kind", CONTROLLABLE), pre=pre, post=post, priority=t.get("priority"),
            edge=t.get("edge", "rising"), delay_ms=t.get("delay_ms"), signal=t.get("signal"),
            guard=t.get("guard"), request=t.get("request"), event=t.get("event"),
            observable=t.get("observable", True), label=t["label"]))
    given = raw.name or raw.id
    if not net_named and given and net_name != given:
        what = "name" if raw.name else "id"
        warnings.append(PnmlWarning(f"the net {what} {given!r} is not an identifier: named {net_name!r}", file,
                                    raw.line, f"net '{raw.id}'"))
    net = PetriNet(name=net_name, places=tuple(place_objects), transitions=tuple(transition_objects),
                   constraints=tuple(constraints), instances=instances, source=file, on_fault=on_fault)
    final_names = {ident: rec["name"] for ident, rec in {**places, **transitions}.items()}
    layout = {final_names[i]: n.position for i, n in raw.nodes.items() if n.position is not None}
    tools = {final_names[i]: n.tools for i, n in raw.nodes.items() if n.tools}
    warnings.sort(key=lambda w: w.line or 0)  # document order (the sort is stable)
    return PnmlDocument(net=net, net_id=raw.id, layout=layout,
                        ids={name: ident for ident, name in final_names.items()}, pages=tuple(raw.pages),
                        toolspecific=tools, warnings=tuple(warnings))


# ------------------------------------------------------------------------------- pn2plc toolspecific
def _apply_toolspecific(raw, places, transitions, net_name, constraints, instances, named, warnings):
    """Apply pn2plc's own block; ``named`` collects the ids it names (the net's too), ``warnings`` what it drops."""
    from pn2plc.io.safexml import localname

    tool = raw.toolspecific
    on_fault = HOLD

    def fail(message, element, what):
        return Pn2plcError(message, file=raw.file, line=element.sourceline,
                           element=f'toolspecific "{PN2PLC_TOOL}": {what}')

    for entry in tool:
        tag = localname(entry)
        if not tag:
            continue
        if tag == "net":
            if entry.get("name"):
                net_name = entry.get("name")
                named.add(raw.id)
            if entry.get("on_fault") is not None:
                if entry.get("on_fault") not in ON_FAULT_POLICIES:
                    raise fail(f"on_fault must be {' or '.join(ON_FAULT_POLICIES)}, not {entry.get('on_fault')!r}",
                               entry, "net")
                on_fault = entry.get("on_fault")
        elif tag in ("place", "transition"):
            ident = entry.get("id") or ""
            table = places if tag == "place" else transitions
            what = f"{tag} '{ident}'"
            if ident not in table:  # the node was deleted in another tool: its extra data goes too
                warnings.append(PnmlWarning(f"no {tag} '{ident}' in the net (deleted in another tool?): its "
                                            f"pn2plc settings are dropped", raw.file, entry.sourceline,
                                            f'toolspecific "{PN2PLC_TOOL}": {what}'))
                continue
            record = table[ident]
            if entry.get("name"):
                record["name"] = entry.get("name")
                named.add(ident)
            if "label" in entry.attrib:
                record["label"] = entry.get("label")
            elif entry.get("name"):
                record["label"] = None
            if tag == "place":
                kind = entry.get("kind", PLANT)
                if kind not in (PLANT, MONITOR):
                    raise fail(f"unknown place kind {kind!r}", entry, what)
                record["kind"] = kind
                for key in ("switch", "constraint"):
                    if entry.get(key):
                        record[key] = entry.get(key)
                if entry.get("marking") is not None:
                    try:
                        record["marking"] = int(entry.get("marking"))
                    except ValueError:
                        raise fail(f"marking must be a whole number, not {entry.get('marking')!r}",
                                   entry, what) from None
            else:
                _transition_attributes(record, dict(entry.attrib), lambda m: fail(m, entry, what))
        elif tag == "constraint":
            what = f"constraint '{entry.get('name')}'"
            coeffs = {}
            for term in entry:
                if localname(term) != "term":
                    continue
                ident = term.get("place") or ""
                if ident not in places:
                    raise fail(f"place '{ident}' does not exist", term, what)
                try:
                    coeffs[places[ident]["name"]] = int(term.get("coeff", "1"))
                except ValueError:
                    raise fail(f"coefficient must be a whole number, not {term.get('coeff')!r}",
                               term, what) from None
            try:
                bound = int(entry.get("bound", "0"))
            except ValueError:
                raise fail(f"bound must be a whole number, not {entry.get('bound')!r}", entry, what) from None
            constraints = [*constraints, Constraint(name=entry.get("name") or f"c{len(constraints) + 1}",
                                                    coeffs=coeffs, bound=bound, switch=entry.get("switch"),
                                                    text=entry.get("text") or "")]
        elif tag == "instances":
            try:
                instances = json.loads("".join(entry.itertext()) or "{}")
            except ValueError as exc:
                raise fail(f"instances are not valid JSON: {exc}", entry, "instances") from None
            if not isinstance(instances, dict):
                raise fail("instances must be a mapping", entry, "instances")
    return net_name, constraints, instances, on_fault


def _transition_attributes(record: dict, values: dict, fail) -> None:
    """Copy kind/bindings/priority/... from a mapping of (text or YAML) values."""
    values = dict(values)
    values.pop("id", None)
    values.pop("name", None)
    values.pop("label", None)
    if "kind" in values:
        kind = values.pop("kind")
        if kind not in KINDS:
            raise fail(f"unknown kind {kind!r} (expected one of {', '.join(KINDS)})")
        record["kind"] = kind
    if "edge" in values:
        edge = values.pop("edge")
        if edge not in EDGES:
            raise fail(f"unknown edge {edge!r} (expected rising or level)")
        record["edge"] = edge
    if "priority" in values:
        priority = values.pop("priority")
        if isinstance(priority, str) and re.fullmatch(r"[+-]?\d+", priority.strip()):
            priority = int(priority)
        if isinstance(priority, bool) or not isinstance(priority, int):
            raise fail(f"priority must be a whole number, not {priority!r}")
        record["priority"] = priority
    if "delay" in values:
        delay = values.pop("delay")
        try:
            record["delay_ms"] = parse_duration(delay)
        except ValueError as exc:
            raise fail(str(exc)) from None
    if "observable" in values:
        observable = values.pop("observable")
        if isinstance(observable, str) and observable in ("true", "false"):
            observable = observable == "true"
        if not isinstance(observable, bool):
            raise fail(f"observable must be true or false, not {observable!r}")
        record["observable"] = observable
    if "request" in values:  # one FB input, a list, or (toolspecific) several separated by spaces
        value = values.pop("request")
        if isinstance(value, str):
            value = value.split()
        if value is not None and not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
            raise fail(f"request must name FB inputs such as FIL1.REQ_FILL, not {value!r}")
        record["request"] = tuple(value) if value else None
    for key in ("event", "signal", "guard"):
        if key in values:
            value = values.pop(key)
            if value is not None and not isinstance(value, str):
                raise fail(f"{key} must be a name, not {value!r}")
            record[key] = value or None
    if values:
        key = sorted(values)[0]
        raise fail(f"unknown key '{key}'{did_you_mean(key, TRANSITION_KEYS)}")


# ------------------------------------------------------------------------------- side file
def read_side_file(path) -> dict:
    """The YAML side file that supplies what PNML cannot say.

    ::

        uncontrollable: ["END_*", "FAULT"]      # fnmatch patterns on transition names
        transitions:                            # by name (or PNML id)
          REQ_FIL1: {request: FIL1.REQ_FILL, guard: SCHED_OK, priority: 3}
          END_FIL1: {kind: uncontrollable, event: FIL1.FILLOK, edge: rising}
          WAIT: {kind: timed, delay: T#2s}
        constraints:                            # as in net.yaml
          - {name: pipe, expr: "S3_filling + S4_filling <= 1"}
          - {name: power, expr: "S3_mixing + S4_mixing <= 1", switch: POWER}
        instances:                              # carried to code generation untouched
          FIL1: {type: FILLING, silo: S1}
        name: silos                             # optional net name

    Transition keys: kind, request, event, signal, guard, priority, edge, delay,
    observable, label. Unknown keys and names are errors.
    """
    import yaml

    file = str(path)
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise Pn2plcError("no such side file", file=file) from None
    except OSError as exc:
        raise Pn2plcError(f"cannot read the side file: {exc.strerror or exc}", file=file) from None
    if len(data) > MAX_SIDE_FILE_BYTES:
        raise Pn2plcError(f"the side file is larger than {MAX_SIDE_FILE_BYTES} bytes", file=file)
    try:
        content = yaml.safe_load(data.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise Pn2plcError(f"the side file is not UTF-8 text ({exc.reason})", file=file) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        problem = getattr(exc, "problem", None) or str(exc)
        raise Pn2plcError(f"not valid YAML: {problem}", file=file,
                          line=mark.line + 1 if mark else None, column=mark.column + 1 if mark else None) from None
    if content is None:
        return {}
    if not isinstance(content, dict):
        raise Pn2plcError("the side file must be a mapping with keys " + ", ".join(SIDE_FILE_KEYS), file=file)
    for key in content:
        if key not in SIDE_FILE_KEYS:
            raise Pn2plcError(f"unknown key '{key}'{did_you_mean(str(key), SIDE_FILE_KEYS)} "
                              f"(expected {', '.join(SIDE_FILE_KEYS)})", file=file, element=str(key))
    patterns = content.get("uncontrollable", [])
    if isinstance(patterns, str):
        patterns = [patterns]
    if not isinstance(patterns, list) or not all(isinstance(p, str) for p in patterns):
        raise Pn2plcError("'uncontrollable' must be a list of name patterns", file=file, element="uncontrollable")
    content["uncontrollable"] = patterns
    if not isinstance(content.get("transitions", {}) or {}, dict):
        raise Pn2plcError("'transitions' must map transition names to settings", file=file, element="transitions")
    if not isinstance(content.get("constraints", []) or [], list):
        raise Pn2plcError("'constraints' must be a list", file=file, element="constraints")
    if "instances" in content and not isinstance(content["instances"] or {}, dict):
        raise Pn2plcError("'instances' must be a mapping", file=file, element="instances")
    if "instances" in content:
        content["instances"] = content["instances"] or {}
    if "name" in content and (not isinstance(content["name"], str) or not content["name"]):
        raise Pn2plcError("'name' must be a non-empty text", file=file, element="name")
    return content


def _apply_side_transitions(side, by_name, transitions, file):
    for key, settings in (side.get("transitions") or {}).items():
        key = str(key)
        record = by_name.get(key) or transitions.get(key)
        what = f"transitions: '{key}'"
        if record is None:
            raise Pn2plcError(f"no transition '{key}' in the net{did_you_mean(key, by_name)}", file=file,
                              element=what)
        if settings is None:
            continue
        if not isinstance(settings, dict):
            raise Pn2plcError("settings must be a mapping such as {kind: uncontrollable}", file=file, element=what)
        if "label" in settings:
            record["label"] = None if settings["label"] is None else str(settings["label"])

        def fail(message, what=what):
            return Pn2plcError(message, file=file, element=what)

        _transition_attributes(record, settings, fail)


def _side_constraints(entries, places, file):
    names = {p["name"] for p in places.values()}
    by_id = {ident: p["name"] for ident, p in places.items()}
    out = []
    for i, entry in enumerate(entries or []):
        what = f"constraints[{i}]"
        if isinstance(entry, str):
            entry = {"expr": entry}
        if not isinstance(entry, dict) or "expr" not in entry:
            raise Pn2plcError("a constraint is {name: ..., expr: 'a + b <= 1', switch: ...}", file=file, element=what)
        unknown = set(entry) - {"name", "expr", "switch"}
        if unknown:
            raise Pn2plcError(f"unknown key '{sorted(unknown)[0]}' (expected name, expr, switch)", file=file,
                              element=what)
        name = str(entry.get("name") or f"c{i + 1}")
        what = f"constraint '{name}'"
        text = str(entry["expr"])
        try:
            parsed = parse_constraints_text(text)
        except ConstraintSyntaxError as exc:
            raise Pn2plcError(f"{exc} (at character {exc.offset + 1} of {text!r})", file=file,
                              element=what) from None
        switch = entry.get("switch")
        for half in parsed:  # an equation is two constraints, <name>_le and <name>_ge
            translated = {}
            for place, c in half.coeffs.items():
                if place not in names and place in by_id:
                    place = by_id[place]  # a PNML id stands for its place
                if place not in names:
                    raise Pn2plcError(f"place '{place}' does not exist{did_you_mean(place, names)}", file=file,
                                      element=what)
                translated[place] = translated.get(place, 0) + c
            out.append(Constraint(name=name + half.suffix, coeffs=translated, bound=half.bound,
                                  switch=str(switch) if switch else None, text=half.text))
    return out


def _apply_patterns(patterns, by_name, transitions, file):
    for pattern in patterns:
        if not isinstance(pattern, str) or not pattern:
            raise Pn2plcError(f"an uncontrollable pattern must be a non-empty text, not {pattern!r}", file=file)
        matched = [rec for ident, rec in transitions.items()
                   if fnmatch.fnmatchcase(rec["name"], pattern) or fnmatch.fnmatchcase(ident, pattern)]
        if not matched:
            raise Pn2plcError(f"the uncontrollable pattern '{pattern}' matches no transition "
                              f"{did_you_mean(pattern, by_name).strip()}".rstrip(), file=file)
        for rec in matched:
            if rec.get("kind") == TIMED:
                raise Pn2plcError(f"the uncontrollable pattern '{pattern}' matches a timed transition",
                                  file=file, element=f"transition '{rec['name']}'")
            rec["kind"] = UNCONTROLLABLE


def write_pnml(net: PetriNet, path, graphics=None) -> None:
    """Write ``net`` as 2009-grammar ptnet PNML (atomic, deterministic); see :mod:`pn2plc.io.pnml_write`."""
    from pn2plc.io.pnml_write import write_pnml as _write

    _write(net, path, graphics=graphics)
