"""Function-block specs: the YAML format of library/services/README.md as plain values.

A spec describes one function block or interface. ``load_spec`` reads a file,
checks it against ``schema/fb.schema.json`` (located messages), builds the
immutable :class:`FbSpec` and then checks what a schema cannot: identifiers,
unique names, step/transition references, reachability, ST syntax.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources


from pn2plc.errors import Pn2plcError
from pn2plc.io.yamldoc import Document, load_yaml_file, load_yaml_text

DONE = "DONE"  # transition target meaning "the service completes"
IDLE = "IDLE"  # the ECSFC's initial step
INIT = "INIT"  # the initialisation service (request input INIT, completion INITOK)
INTERFACE = "SUSPEND_AND_RESET"


@dataclass(frozen=True)
class Located:
    """Where a spec element came from (for error messages)."""

    file: str = "<input>"
    line: int | None = None
    column: int | None = None

    def error(self, message: str, element: str | None = None) -> Pn2plcError:
        return Pn2plcError(message, file=self.file, line=self.line, column=self.column, element=element)


@dataclass(frozen=True)
class VarSpec:
    name: str
    type: str
    initial: str | None = None
    comment: str | None = None
    where: Located = field(default=Located(), compare=False)


@dataclass(frozen=True)
class StepSpec:
    name: str
    action: str = ""
    comment: str | None = None
    where: Located = field(default=Located(), compare=False)


@dataclass(frozen=True)
class TransitionSpec:
    source: str
    target: str
    condition: str = "TRUE"
    where: Located = field(default=Located(), compare=False)


@dataclass(frozen=True)
class ServiceSpec:
    """One service: REQ_<name> starts it, <name>OK pulses when it completes.

    ``request``/``completion`` are the variable names (INIT / INITOK for the
    initialisation service); ``condition`` is the ECSFC branch condition.
    """

    name: str
    request: str
    completion: str
    condition: str
    steps: tuple[StepSpec, ...]
    transitions: tuple[TransitionSpec, ...]
    safe: tuple[tuple[str, str], ...] = ()
    on_suspend: str = ""
    comment: str | None = None
    where: Located = field(default=Located(), compare=False)

    @property
    def entry(self) -> str:
        return self.steps[0].name

    @property
    def is_init(self) -> bool:
        return self.name == INIT


@dataclass(frozen=True)
class DfbPointer:
    name: str
    type: str
    parameter: str
    comment: str | None = None
    where: Located = field(default=Located(), compare=False)


@dataclass(frozen=True)
class MethodSpec:
    name: str
    inputs: tuple[VarSpec, ...] = ()
    outputs: tuple[VarSpec, ...] = ()
    locals: tuple[VarSpec, ...] = ()
    return_type: str | None = None
    body: str | None = None
    comment: str | None = None
    where: Located = field(default=Located(), compare=False)


@dataclass(frozen=True)
class PropertySpec:
    name: str
    type: str
    get: str | None = None
    set: str | None = None
    comment: str | None = None
    where: Located = field(default=Located(), compare=False)


@dataclass(frozen=True)
class FbSpec:
    name: str
    kind: str  # service | device | interface
    comment: str | None = None
    extends: str | None = None
    implements: tuple[str, ...] = ()
    dfb: DfbPointer | None = None
    inputs: tuple[VarSpec, ...] = ()
    outputs: tuple[VarSpec, ...] = ()
    data: tuple[VarSpec, ...] = ()
    locals: tuple[VarSpec, ...] = ()
    services: tuple[ServiceSpec, ...] = ()  # in branch (priority) order, INIT included
    methods: tuple[MethodSpec, ...] = ()
    properties: tuple[PropertySpec, ...] = ()
    body: str = ""
    where: Located = field(default=Located(), compare=False)

    @property
    def user_services(self) -> tuple[ServiceSpec, ...]:
        """The services other than INIT, in declaration order (their SERVICE numbers 1..n)."""
        return tuple(s for s in self.services if not s.is_init)

    def service_number(self, name: str) -> int:
        """0 = idle, 1..n = services in declaration order, n+1 = INIT."""
        users = [s.name for s in self.user_services]
        return users.index(name) + 1 if name in users else len(users) + 1

    def service(self, name: str) -> ServiceSpec:
        for s in self.services:
            if s.name == name:
                return s
        raise KeyError(name)


# ------------------------------------------------------------------------- loading

@lru_cache(maxsize=1)
def fb_schema() -> dict:
    source = resources.files("pn2plc.services").joinpath("schema", "fb.schema.json")
    return json.loads(source.read_text(encoding="utf-8"))


def load_spec(path) -> FbSpec:
    """Read, validate and build the spec in ``path`` (Pn2plcError on any problem)."""
    return build_spec(load_yaml_file(path, what="function-block spec"))


def load_spec_text(text: str, name: str = "<input>") -> FbSpec:
    return build_spec(load_yaml_text(text, name))


def build_spec(doc: Document) -> FbSpec:
    if not isinstance(doc.data, dict):
        raise doc.error("a function-block spec is a mapping with at least 'name'")
    _check_schema(doc)
    spec = _Builder(doc).spec()
    from pn2plc.services.validate import validate_spec  # after building: needs the values

    validate_spec(spec)
    return spec


def _check_schema(doc: Document) -> None:
    from jsonschema import Draft202012Validator  # here: a net without service FBs never loads a spec

    errors = [e for e in _leaves(Draft202012Validator(fb_schema()).iter_errors(doc.data))
              if not (e.validator == "unevaluatedProperties" and not _unknown_keys(e))]
    if not errors:
        return

    def order(error):
        line, column = doc.position(tuple(error.absolute_path))
        return (line or 0, column or 0, -len(tuple(error.absolute_path)))

    error = min(errors, key=order)
    path = tuple(error.absolute_path)
    where = ".".join(f"[{p + 1}]" if isinstance(p, int) else str(p) for p in path).replace(".[", "[")
    prefix = f"{where}: " if where else ""
    if error.validator in ("additionalProperties", "unevaluatedProperties"):
        allowed = _allowed(error)
        extra = _unknown_keys(error)
        name = extra[0] if extra else "?"
        raise doc.error(f"{prefix}unknown key '{name}'; allowed: {', '.join(allowed)}", path + (name,),
                        key=True, element=_element(doc, path))
    if error.validator == "required":
        missing = [r for r in error.validator_value if r not in (error.instance or {})]
        message = f"missing key '{missing[0] if missing else '?'}'"
    elif error.validator == "type":
        message = f"expected {error.validator_value}, not {type(error.instance).__name__} {error.instance!r}"
    elif error.validator == "enum":
        message = f"unknown value {error.instance!r}; expected one of: {', '.join(map(str, error.validator_value))}"
    elif error.validator in ("minLength", "minItems"):
        message = "must not be empty"
    else:
        message = error.message
    raise doc.error(prefix + message, path, element=_element(doc, path))


def _leaves(errors):
    """The innermost errors (allOf/anyOf wrap the real problems in ``context``)."""
    for error in errors:
        if error.context:
            yield from _leaves(error.context)
        else:
            yield error


def _allowed(error) -> list:
    allowed = list(error.schema.get("properties", {}))
    if error.validator == "unevaluatedProperties":
        allowed += [k for k in fb_schema()["$defs"]["algorithm"]["properties"] if k not in allowed]
    return allowed


def _unknown_keys(error) -> list:
    if not isinstance(error.instance, dict):
        return []
    allowed = _allowed(error)
    return [k for k in error.instance if k not in allowed]


def _element(doc: Document, path) -> str | None:
    name = doc.data.get("name") if isinstance(doc.data, dict) else None
    return f"function block '{name}'" if isinstance(name, str) else None


def st_literal(value) -> str:
    """A YAML scalar as ST text: booleans TRUE/FALSE, numbers as written, text verbatim."""
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    return str(value)


class _Builder:
    def __init__(self, doc: Document):
        self.doc = doc
        self.data = doc.data

    def at(self, *path) -> Located:
        line, column = self.doc.position(path)
        return Located(self.doc.file, line, column)

    def variables(self, items, path) -> tuple[VarSpec, ...]:
        out = []
        for i, v in enumerate(items or ()):
            initial = v.get("initial")
            out.append(VarSpec(v["name"], v["type"].strip(), None if initial is None else st_literal(initial),
                               v.get("comment"), self.at(*path, i)))
        return tuple(out)

    def algorithm(self, name, raw, path, *, request, completion) -> ServiceSpec:
        steps = tuple(StepSpec(s["name"], s.get("action", "") or "", s.get("comment"), self.at(*path, "steps", i))
                      for i, s in enumerate(raw["steps"]))
        transitions = tuple(
            TransitionSpec(t["from"], t["to"], st_literal(t.get("when", True)), self.at(*path, "transitions", i))
            for i, t in enumerate(raw["transitions"]))
        safe = tuple((k, st_literal(v)) for k, v in (raw.get("safe") or {}).items())
        return ServiceSpec(name, request, completion, raw.get("when") or request, steps, transitions, safe,
                           raw.get("on_suspend", "") or "", raw.get("comment"), self.at(*path))

    def spec(self) -> FbSpec:
        d = self.data
        kind = d.get("kind") or ("service" if "services" in d else "device")
        services = []
        if kind == "service":
            if "services" not in d:
                raise self.doc.error("a service FB needs 'services'", ("kind",), element=_element(self.doc, ()))
            for i, raw in enumerate(d["services"]):
                services.append(self.algorithm(raw["name"], raw, ("services", i),
                                               request=f"REQ_{raw['name']}", completion=f"{raw['name']}OK"))
            services.append(self._init(d, services))
            services = self._ordered(services)
        else:
            for key in ("services", "init", "priority", "dfb"):
                if key in d:
                    raise self.doc.error(f"'{key}' is only allowed in a service FB (one with 'services')",
                                         (key,), key=True, element=_element(self.doc, ()))
        dfb = None
        if "dfb" in d:
            raw = d["dfb"]
            parameter = raw.get("parameter") or _default_parameter(raw["name"])
            dfb = DfbPointer(raw["name"], raw["type"], parameter, raw.get("comment"), self.at("dfb"))
        methods = tuple(
            MethodSpec(m["name"], self.variables(m.get("inputs"), ("methods", i, "inputs")),
                       self.variables(m.get("outputs"), ("methods", i, "outputs")),
                       self.variables(m.get("locals"), ("methods", i, "locals")),
                       m.get("return"), m.get("body"), m.get("comment"), self.at("methods", i))
            for i, m in enumerate(d.get("methods") or ()))
        properties = tuple(
            PropertySpec(p["name"], p["type"], p.get("get"), p.get("set"), p.get("comment"), self.at("properties", i))
            for i, p in enumerate(d.get("properties") or ()))
        implements = tuple(d.get("implements") or ())
        if kind == "service" and INTERFACE.upper() not in (n.upper() for n in implements):
            implements = implements + (INTERFACE,)
        return FbSpec(
            name=d["name"], kind=kind, comment=d.get("comment"), extends=d.get("extends"), implements=implements,
            dfb=dfb, inputs=self.variables(d.get("inputs"), ("inputs",)),
            outputs=self.variables(d.get("outputs"), ("outputs",)), data=self.variables(d.get("data"), ("data",)),
            locals=self.variables(d.get("locals"), ("locals",)), services=tuple(services), methods=methods,
            properties=properties, body=(d.get("body") or "").rstrip("\n"), where=self.at())

    def _init(self, d, services) -> ServiceSpec:
        if "init" in self.data:
            return self.algorithm(INIT, d["init"], ("init",), request=INIT, completion="INITOK")
        # Default initialisation: make every field output safe, then report INITOK.
        action = "\n".join([f"{k} := {v};" for s in services for k, v in s.safe]
                           + [s.on_suspend.strip() for s in services if s.on_suspend.strip()])
        where = self.at()
        return ServiceSpec(INIT, INIT, "INITOK", INIT, (StepSpec("INITIALIZING", action, None, where),),
                           (TransitionSpec("INITIALIZING", DONE, "TRUE", where),), (), "", None, where)

    def _ordered(self, services) -> list:
        if "priority" not in self.data:
            return [services[-1]] + services[:-1]  # INIT first, then as declared
        order = list(self.data["priority"])
        by_name = {s.name.upper(): s for s in services}
        seen = set()
        for i, name in enumerate(order):
            if name.upper() not in by_name:
                raise self.doc.error(f"'{name}' is not a service of this FB (services: "
                                     f"{', '.join(s.name for s in services)})", ("priority", i),
                                     element=_element(self.doc, ()))
            if name.upper() in seen:
                raise self.doc.error(f"'{name}' is listed twice", ("priority", i), element=_element(self.doc, ()))
            seen.add(name.upper())
        missing = [s.name for s in services if s.name.upper() not in seen]
        if missing:
            raise self.doc.error(f"priority must list every service; missing: {', '.join(missing)}",
                                 ("priority",), element=_element(self.doc, ()))
        return [by_name[n.upper()] for n in order]


def _default_parameter(pointer: str) -> str:
    lower = pointer.lower()
    return lower[2:] if lower.startswith("pt") and len(lower) > 2 else lower
