"""net.yaml: read both styles (arc and matrix) into a PetriNet, write the canonical arc style.

Reading is three steps, each with located errors: the YAML node tree
(:mod:`pn2plc.io.yamldoc`), the JSON Schema (:mod:`pn2plc.io.schema_check`),
then the checks a schema cannot express (names that must exist and be unique,
kind-specific keys, durations, constraint text, matrix shapes). Whatever still
slips through is caught by the model's own validation and located on the
element it names.

Writing produces deterministic bytes and is lossless: ``parse(dump(net)) ==
net`` for every valid net (a constraint keeps its text when the text says what
its coefficients say; otherwise its coefficients are written out).
"""

from __future__ import annotations

import io
import re
from pathlib import Path

import yaml

from pn2plc.errors import ModelError, Pn2plcError
from pn2plc.io.schema_check import MATRIX_STYLE, check_schema
from pn2plc.io.yamldoc import DEFAULT_MAX_BYTES, Document, load_yaml_file, load_yaml_text
from pn2plc.model import (
    CONTROLLABLE,
    HOLD,
    MONITOR,
    PLANT,
    RISING,
    TIMED,
    UNCONTROLLABLE,
    Constraint,
    ConstraintSyntaxError,
    PetriNet,
    Place,
    Transition,
    did_you_mean,
    format_duration,
    parse_constraint_text,
    parse_duration,
)
from pn2plc.model.constraint import parse_constraints_text
from pn2plc.model.handshakes import STANDARD_FB_TYPES

# Keys that belong to one transition kind only.
_KIND_KEYS = {"guard": CONTROLLABLE, "request": CONTROLLABLE, "signal": UNCONTROLLABLE,
              "event": UNCONTROLLABLE, "edge": UNCONTROLLABLE, "delay": TIMED}
_MONITOR_KEYS = ("constraint", "switch")
# Free-form sections: YAML 1.1 scalars are read as YAML reads them.
_FREE_FORM = ("instances",)


# --------------------------------------------------------------------------- reading
def read_net_yaml(path, *, max_bytes: int | None = DEFAULT_MAX_BYTES, check_program: bool = True,
                  supervisor: bool = False) -> PetriNet:
    """Load a net.yaml file (either style). Raises Pn2plcError located in the file.

    ``check_program``: also refuse what no PLC program can do; ``supervisor``: and
    constraints no supervisor can enforce (:func:`pn2plc.validate.validate_net`)."""
    doc = load_yaml_file(path, max_bytes=max_bytes, lenient_under=_FREE_FORM, what="net file")
    return net_from_document(doc, default_name=Path(path).stem, source=str(path), check_program=check_program,
                             supervisor=supervisor)


def parse_net_yaml(text: str, name: str = "<input>", *, default_name: str | None = None,
                   check_program: bool = False) -> PetriNet:
    """Load net.yaml text; ``name`` is the file name used in messages."""
    doc = load_yaml_text(text, name, lenient_under=_FREE_FORM)
    stem = default_name or Path(name).stem or "net"
    return net_from_document(doc, default_name=stem, source=None if name == "<input>" else name,
                             check_program=check_program)


def net_from_document(doc: Document, *, default_name: str, source: str | None = None,
                      check_program: bool = False, supervisor: bool = False) -> PetriNet:
    """Build the net of a composed document (schema check, semantic checks, model; with
    ``check_program``, the checks of :func:`pn2plc.validate.validate_net`)."""
    style = check_schema(doc)
    data = doc.data
    if style == MATRIX_STYLE:
        places, transitions, owners = _matrix_style(doc)
    else:
        places, transitions, owners = _arc_style(doc)
    constraints = _constraints(doc, {p.name for p in places}, owners)
    instances = data.get("instances") or {}
    owners.update({f"instance '{name}'": ("instances", name) for name in instances})
    owners.update({f"fb_types '{name}'": ("fb_types", name) for name in data.get("fb_types") or {}})
    owners["on_fault"] = ("on_fault",)
    try:
        instances = with_type_settings(instances, data.get("fb_types") or {})
        net = PetriNet(name=data.get("name", default_name), places=places, transitions=transitions,
                       constraints=constraints, instances=instances, source=source,
                       on_fault=data.get("on_fault", HOLD))
        if check_program:
            from pn2plc.validate import validate_net  # the code generator's checks: imported when needed

            validate_net(net, supervisor=supervisor)
        return net
    except ModelError as error:  # a rule only the model knows: put it on its element (and value)
        raise _located(error, doc, owners) from None


def with_type_settings(instances: dict, fb_types: dict) -> dict:
    """The instances with the settings of their FB type under ``fb_types`` (handshake, done, error,
    busy) where they do not give their own; a type no instance has is refused (a typo)."""
    by_type: dict[str, tuple] = {}
    for name, settings in fb_types.items():
        if name.upper() in by_type:
            raise ModelError(f"'{by_type[name.upper()][0]}' and '{name}' are one FB type (IEC names ignore case)",
                             element=f"fb_types '{name}'")
        if name.upper() in STANDARD_FB_TYPES and settings:
            raise ModelError(f"a standard FB ({name}) takes no handshake (the program drives its pins by the "
                             f"standard FBs' rule, see the README)", element=f"fb_types '{name}'")
        by_type[name.upper()] = (name, settings)
    if not all(isinstance(spec, dict) and isinstance(spec.get("type"), str) for spec in instances.values()):
        return instances  # an instance without its type: the generator's own error names it
    types = {spec["type"] for spec in instances.values()}
    for upper, (name, _settings) in by_type.items():
        if upper not in {t.upper() for t in types}:
            raise ModelError(f"no instance has the FB type '{name}'{did_you_mean(name, sorted(types))}",
                             element=f"fb_types '{name}'")
    if not by_type:
        return instances
    merged = {}
    for name, spec in instances.items():
        shared = by_type.get(spec["type"].upper())
        merged[name] = {**spec, **{k: v for k, v in shared[1].items() if k not in spec}} if shared else spec
    return merged


def _located(error: ModelError, doc: Document, owners: dict) -> ModelError:
    path = owners.get(error.element)
    line, column = doc.position(path + error.key) if path is not None else (None, None)
    return error.located(file=doc.file, line=line, column=column)


def locate_in_net_file(error: ModelError, source: str | None) -> ModelError:
    """Put a ModelError found after loading (a target's own refusal, at generate time) on its element
    and value in the net file ``source`` (``net.source``), as the loader does for its own checks."""
    if source is None or error.file is not None:
        return error
    if Path(source).suffix.lower() not in (".yaml", ".yml") or not Path(source).is_file():
        return error.located(file=source)
    doc = load_yaml_file(source, lenient_under=_FREE_FORM, what="net file")
    _places, _transitions, owners = _matrix_style(doc) if check_schema(doc) == MATRIX_STYLE else _arc_style(doc)
    owners.update({f"instance '{name}'": ("instances", name) for name in doc.data.get("instances") or {}})
    return _located(error, doc, owners)


class _Names:
    """Places and transitions share one name space; report clashes with the first use."""

    def __init__(self, doc: Document):
        self.doc = doc
        self.first: dict[str, tuple[str, tuple]] = {}

    def claim(self, name: str, noun: str, path: tuple) -> None:
        if name in self.first:
            other, other_path = self.first[name]
            line, _ = self.doc.position(other_path)
            what = f"duplicate {noun} name" if other == noun else f"name already used by a {other}"
            raise self.doc.error(f"{what} (first on line {line})", path, element=f"{noun} '{name}'")
        self.first[name] = (noun, path)


def _arc_style(doc: Document):
    data = doc.data
    names = _Names(doc)
    owners: dict[str, tuple] = {}
    places = []
    for i, item in enumerate(data["places"]):
        path = ("places", i)
        name = item["name"]
        element = f"place '{name}'"
        names.claim(name, "place", path + ("name",))
        owners[element] = path
        kind = item.get("kind", PLANT)
        if kind != MONITOR:
            for key in _MONITOR_KEYS:
                if key in item:
                    raise doc.error(f"'{key}' belongs to monitor places (add 'kind: monitor')",
                                    path + (key,), key=True, element=element)
        marking = item.get("marking", 0)
        if marking < 0 and not (kind == MONITOR and item.get("switch")):
            raise doc.error(f"negative marking {marking}", path + ("marking",), element=element)
        places.append(Place(name=name, marking=marking, kind=kind, switch=item.get("switch"),
                            constraint=item.get("constraint"), label=item.get("label")))
    place_names = [p.name for p in places]
    known = set(place_names)
    transitions = []
    for j, item in enumerate(data["transitions"]):
        path = ("transitions", j)
        name = item["name"]
        element = f"transition '{name}'"
        names.claim(name, "transition", path + ("name",))
        owners[element] = path
        kind = item.get("kind", CONTROLLABLE)
        for key, owner in _KIND_KEYS.items():
            if key in item and kind != owner:
                raise doc.error(f"'{key}' belongs to {owner} transitions (this one is {kind})",
                                path + (key,), key=True, element=element)
        delay_ms = None
        if kind == TIMED:
            if "delay" not in item:
                raise doc.error("a timed transition needs a delay, e.g. 'delay: T#2s'", path, element=element)
            delay_ms = _duration(doc, item["delay"], path + ("delay",), element, "delay: ")
        arcs = {}
        for side in ("pre", "post"):
            given = item.get(side) or {}
            for place in given:
                if place not in known:
                    raise doc.error(f"{side}: place '{place}' does not exist{did_you_mean(place, place_names)}",
                                    path + (side, place), key=True, element=element)
            arcs[side] = dict(given)
        if item.get("signal") and item.get("event") and item["signal"] != item["event"]:
            raise doc.error("give either 'signal' or 'event', not both", path + ("signal",), key=True,
                            element=element)
        transitions.append(Transition(
            name=name, kind=kind, pre=arcs["pre"], post=arcs["post"], priority=item.get("priority"),
            edge=item.get("edge", RISING), delay_ms=delay_ms, signal=item.get("signal"),
            guard=item.get("guard"), request=_request(item.get("request")), event=item.get("event"),
            observable=item.get("observable", True), label=item.get("label")))
    return places, transitions, owners


def _request(value):
    """One FB input as text, several as a tuple (the model's two spellings)."""
    return tuple(value) if isinstance(value, list) else value


def _matrix_style(doc: Document):
    data = doc.data
    names = _Names(doc)
    owners: dict[str, tuple] = {}
    place_names = data["places"]
    transition_names = data["transitions"]
    for i, name in enumerate(place_names):
        names.claim(name, "place", ("places", i))
        owners[f"place '{name}'"] = ("places", i)
    for j, name in enumerate(transition_names):
        names.claim(name, "transition", ("transitions", j))
        owners[f"transition '{name}'"] = ("transitions", j)
    n_p, n_t = len(place_names), len(transition_names)
    pre = _check_matrix(doc, "pre", n_p, n_t)
    post = _check_matrix(doc, "post", n_p, n_t)
    m0 = data.get("m0", [0] * n_p)
    if len(m0) != n_p:
        raise doc.error(f"m0 has {len(m0)} entries; expected {n_p}, one per place", ("m0",))

    known = set(transition_names)

    def transition_key(section: str, name: str, path: tuple) -> None:
        if name not in known:
            raise doc.error(f"{section}: transition '{name}' does not exist"
                            f"{did_you_mean(name, transition_names)}", path, key=isinstance(path[-1], str))

    uncontrollable: dict[str, int] = {}
    for k, name in enumerate(data.get("uncontrollable", [])):
        transition_key("uncontrollable", name, ("uncontrollable", k))
        if name in uncontrollable:
            raise doc.error(f"uncontrollable: transition '{name}' is listed twice", ("uncontrollable", k))
        uncontrollable[name] = k
    delays = {}
    for name, text in data.get("timed", {}).items():
        transition_key("timed", name, ("timed", name))
        if name in uncontrollable:
            raise doc.error(f"timed: transition '{name}' is also listed as uncontrollable", ("timed", name),
                            key=True)
        delays[name] = _duration(doc, text, ("timed", name), None, f"timed: '{name}': ")
    priorities = data.get("priority", {})
    for name in priorities:
        transition_key("priority", name, ("priority", name))
    signals = data.get("signals", {})
    for name in signals:
        transition_key("signals", name, ("signals", name))
        if name not in uncontrollable:
            raise doc.error(f"signals: transition '{name}' is not uncontrollable (list it under 'uncontrollable')",
                            ("signals", name), key=True)
    places = [Place(name=name, marking=m0[i]) for i, name in enumerate(place_names)]
    transitions = []
    for j, name in enumerate(transition_names):
        kind = UNCONTROLLABLE if name in uncontrollable else TIMED if name in delays else CONTROLLABLE
        transitions.append(Transition(
            name=name, kind=kind,
            pre={place_names[i]: pre[i][j] for i in range(n_p) if pre[i][j]},
            post={place_names[i]: post[i][j] for i in range(n_p) if post[i][j]},
            priority=priorities.get(name), delay_ms=delays.get(name), signal=signals.get(name)))
    return places, transitions, owners


def _check_matrix(doc: Document, key: str, rows: int, columns: int):
    matrix = doc.data[key]
    if len(matrix) != rows:
        where = (key, rows) if len(matrix) > rows else (key,)
        raise doc.error(f"{key} has {len(matrix)} rows; expected {rows}, one per place", where)
    for i, row in enumerate(matrix):
        if len(row) != columns:
            place = doc.data["places"][i]
            raise doc.error(f"{key}: row {i + 1} (place '{place}') has {len(row)} entries; expected {columns}, "
                            "one per transition", (key, i))
    return matrix


def _duration(doc: Document, text, path, element, prefix) -> int:
    try:
        return parse_duration(text)
    except ValueError as exc:
        raise doc.error(f"{prefix}{exc}", path, element=element) from None


_DELIMITER = r"[\s+\-*<>=()]"


def _constraints(doc: Document, places: set[str], owners: dict):
    """The ``constraints`` list (an equation gives two, see EQUATION_SUFFIXES), then matrix-style ``L``/``b``."""
    items = doc.data.get("constraints") or []
    seen: dict[str, tuple] = {}
    out = []
    place_list = sorted(places)

    def claim(name: str, path: tuple, element: str) -> None:
        if name in seen:
            line, _ = doc.position(seen[name])
            raise doc.error(f"duplicate constraint name (first on line {line})", path, element=element)
        seen[name] = path

    for k, item in enumerate(items):
        path = ("constraints", k)
        text = item["expr"]
        element = f"constraint '{item['name']}'"
        try:
            parsed = parse_constraints_text(text)
        except ConstraintSyntaxError as exc:
            raise doc.error(f"expr: {exc}", path + ("expr",), offset=exc.offset, element=element) from None
        coeffs = parsed[0].coeffs
        for place in coeffs:
            if place not in places:
                found = re.search(rf"(?:^|(?<={_DELIMITER})){re.escape(place)}(?={_DELIMITER}|$)", text)
                raise doc.error(f"expr: place '{place}' does not exist{did_you_mean(place, place_list)}",
                                path + ("expr",), offset=found.start() if found else 0, element=element)
        if not coeffs:
            raise doc.error("expr: the constraint names no place", path + ("expr",), element=element)
        for half in parsed:
            name = item["name"] + half.suffix
            element = f"constraint '{name}'"
            claim(name, path + ("name",), element)
            owners[element] = path
            out.append(Constraint(name=name, coeffs=half.coeffs, bound=half.bound, switch=item.get("switch"),
                                  text=half.text))
    if doc.data.get("L") is not None or doc.data.get("b") is not None:
        out.extend(_matrix_constraints(doc, owners, claim))
    elif "constraint_names" in doc.data:
        raise doc.error("constraint_names names the rows of L; give L and b too", ("constraint_names",),
                        key=True)
    return out


def _matrix_constraints(doc: Document, owners: dict, claim):
    """``L m <= b``: one constraint per row of L, named by ``constraint_names`` (default c1..ck)."""
    data = doc.data
    if data.get("L") is None:
        raise doc.error("b needs L (the rows of L m <= b, one per constraint)", ("b",), key=True)
    if data.get("b") is None:
        raise doc.error("L needs b (the bounds of L m <= b, one per row of L)", ("L",), key=True)
    matrix, bounds, place_names = data["L"], data["b"], data["places"]
    names = data.get("constraint_names") or [f"c{k + 1}" for k in range(len(matrix))]
    if len(bounds) != len(matrix):
        raise doc.error(f"b has {len(bounds)} entries; expected {len(matrix)}, one per row of L", ("b",))
    if len(names) != len(matrix):
        raise doc.error(f"constraint_names has {len(names)} entries; expected {len(matrix)}, one per row of L",
                        ("constraint_names",))
    out = []
    for k, row in enumerate(matrix):
        name = names[k]
        element = f"constraint '{name}'"
        if len(row) != len(place_names):
            raise doc.error(f"L: row {k + 1} has {len(row)} entries; expected {len(place_names)}, one per place",
                            ("L", k), element=element)
        coeffs = {place_names[i]: c for i, c in enumerate(row) if c != 0}
        if not coeffs:
            raise doc.error(f"L: row {k + 1} is all zero (the constraint names no place)", ("L", k),
                            element=element)
        path = ("constraint_names", k) if "constraint_names" in data else ("L", k)
        claim(name, path, element)
        owners[element] = ("L", k)
        out.append(Constraint(name=name, coeffs=coeffs, bound=bounds[k]))
    return out


# --------------------------------------------------------------------------- writing
# The layout is fixed (places and constraints one flow mapping per line, transitions
# one block each), so it is written directly; every scalar that is not a plain
# identifier is rendered by PyYAML's emitter, which knows YAML's quoting rules.
_STR = "tag:yaml.org,2002:str"
_SEQ = "tag:yaml.org,2002:seq"
# Characters PyYAML may fold or drop unless they are escaped in a double-quoted scalar: control
# characters (line breaks included), the YAML 1.1 line breaks NEL/LS/PS, the BOM, and
# everything outside the BMP.
_NEEDS_ESCAPE = re.compile("[^\\x20-\\x7e\\xa0-\\u2027\\u202a-\\ud7ff\\ue000-\\ufefe\\uff00-\\ufffd]")
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_.]*\Z")
_RESOLVER = yaml.resolver.Resolver()
# PyYAML (and libyaml) only find a "key:" within 1024 characters; longer keys use "? key".
_SIMPLE_KEY_MAX = 128


def _scalar(value: str) -> str:
    """``value`` as a one-line YAML scalar that reads back as exactly this text."""
    if _IDENTIFIER.match(value) and _RESOLVER.resolve(yaml.ScalarNode, value, (True, False)) == _STR:
        return value
    style = '"' if _NEEDS_ESCAPE.search(value) else None
    node = yaml.SequenceNode(_SEQ, [yaml.ScalarNode(_STR, value, style=style)], flow_style=True)
    out = yaml.serialize(node, Dumper=yaml.SafeDumper, allow_unicode=True, width=float("inf"))
    return out.strip()[1:-1]  # "[scalar]" -> "scalar"


def _flow(pairs) -> str:
    """A flow mapping ``{key: value, ...}``; values are already rendered."""
    parts = []
    for key, value in pairs:
        rendered = _scalar(key)
        parts.append(f"? {rendered}: {value}" if len(rendered) > _SIMPLE_KEY_MAX else f"{rendered}: {value}")
    return "{" + ", ".join(parts) + "}"


def _arcs(arcs) -> str:
    return _flow((place, str(int(weight))) for place, weight in arcs.items())


def _place_line(place: Place) -> str:
    pairs = [("name", _scalar(place.name)), ("marking", str(int(place.marking)))]
    if place.kind != PLANT:
        pairs.append(("kind", _scalar(place.kind)))
    for key in ("constraint", "switch", "label"):
        value = getattr(place, key)
        if value is not None:
            pairs.append((key, _scalar(value)))
    return "  - " + _flow(pairs)


def _transition_lines(t: Transition, index: int) -> list[str]:
    pairs = [("kind", t.kind), ("pre", _arcs(t.pre)), ("post", _arcs(t.post))]
    if t.kind == TIMED:
        pairs.append(("delay", format_duration(t.delay_ms)))
    for key in ("guard", "request", "event", "signal"):
        value = getattr(t, key)
        if isinstance(value, (tuple, list)):
            pairs.append((key, "[" + ", ".join(_scalar(v) for v in value) + "]"))
        elif value is not None:
            pairs.append((key, _scalar(value)))
    if t.edge != RISING:
        pairs.append(("edge", t.edge))
    if t.priority is not None and t.priority != index:
        pairs.append(("priority", str(int(t.priority))))
    if not t.observable:
        pairs.append(("observable", "false"))
    if t.label is not None:
        pairs.append(("label", _scalar(t.label)))
    return [f"  - name: {_scalar(t.name)}"] + [f"    {key}: {value}" for key, value in pairs]


def _constraint_line(c: Constraint) -> str:
    text = c.text
    try:
        faithful = bool(text) and parse_constraint_text(text) == (dict(c.coeffs), c.bound)
    except ConstraintSyntaxError:
        faithful = False
    pairs = [("name", _scalar(c.name)), ("expr", _scalar(text if faithful else c.describe()))]
    if c.switch is not None:
        pairs.append(("switch", _scalar(c.switch)))
    return "  - " + _flow(pairs)


def _plain(value):
    """Free-form data as plain YAML types (tuples become lists, numpy scalars Python ones)."""
    if isinstance(value, dict) or hasattr(value, "items"):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, (str, bytes)):  # numpy scalar
        return value.item()
    return value


class _Dumper(yaml.SafeDumper):
    """Indents lists under their key, as people write them."""

    def increase_indent(self, flow=False, indentless=False):
        return super().increase_indent(flow, False)


def _free_form(key: str, value) -> str:
    """A top-level section of free-form data (``instances``), written by PyYAML itself:
    flow style for collections of scalars only, escapes where text needs them."""
    dumper = yaml.SafeDumper(io.StringIO(), sort_keys=False)
    dumper.ignore_aliases = lambda data: True
    node = dumper.represent_data({key: _plain(value)})
    _set_flow(node)
    node.flow_style = False
    return yaml.serialize(node, Dumper=_Dumper, allow_unicode=True, width=100, line_break="\n")


def _set_flow(node) -> bool:
    """Flow style for collections whose members are all scalars; returns whether ``node`` is a scalar."""
    if isinstance(node, yaml.ScalarNode):
        if node.tag == _STR and _NEEDS_ESCAPE.search(node.value):
            node.style = '"'
        return True
    members = [v for pair in node.value for v in pair] if isinstance(node, yaml.MappingNode) else node.value
    simple = all([_set_flow(m) for m in members])
    node.flow_style = simple and bool(members)
    return False


def dump_net_yaml(net: PetriNet) -> str:
    """The canonical arc-style net.yaml text of ``net`` (deterministic, lossless)."""
    lines = [f"name: {_scalar(net.name)}"]
    lines.append("places:" if net.places else "places: []")
    lines.extend(_place_line(p) for p in net.places)
    lines.append("transitions:" if net.transitions else "transitions: []")
    for index, t in enumerate(net.transitions):
        lines.extend(_transition_lines(t, index))
    if net.constraints:
        lines.append("constraints:")
        lines.extend(_constraint_line(c) for c in net.constraints)
    text = "\n".join(lines) + "\n"
    if net.on_fault != HOLD:
        text += f"on_fault: {net.on_fault}\n"
    if net.instances:
        text += _free_form("instances", net.instances)
    return text


def write_net_yaml(net: PetriNet, path) -> None:
    """Write ``net`` to ``path`` atomically (the old file stays until the new one is complete)."""
    from pn2plc.atomic import write_text

    text = dump_net_yaml(net)
    try:
        write_text(path, text)
    except OSError as exc:
        raise Pn2plcError(f"cannot write the net file: {exc.strerror or exc}", file=str(path)) from None
