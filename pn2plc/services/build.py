"""FB specs -> POUs and interfaces of the IEC model (``pn2plc.iec``).

``form="sfc"``: a service FB's body is the ECSFC as an SFC network whose step
actions are POU actions ``A_<step>`` (qualifier N), each guarded by the step
flag ``<step>.X`` because IEC 61131-3 runs an N action once more after its step
is left. ``form="st"``: the same chart translated to ST (``st_form``).
"""

from __future__ import annotations

from pn2plc import iec
from pn2plc.codegen.names import comment_text
from pn2plc.errors import Pn2plcError
from pn2plc.iec.from_st import type_from_text
from pn2plc.services import ecsfc, st_form
from pn2plc.services.spec import FbSpec, VarSpec
from pn2plc.st.errors import StError

FORMS = ("sfc", "st")


def parse_type(text: str, where=None) -> iec.Type:
    """IEC type text -> model type (elementary, FB/struct name, POINTER TO, ARRAY[..] OF), read by
    the runtime's ST parser; an error is located at ``where`` (a spec element) when given."""
    try:
        return type_from_text(text)
    except StError as exc:
        message = f"type '{text.strip()}' is not supported ({exc.message})"
        if where is not None:
            raise where.error(message) from None
        raise Pn2plcError(message) from None


def _var(v: VarSpec) -> iec.Variable:
    return iec.Variable(v.name, parse_type(v.type, v.where), v.initial,
                        comment_text(v.comment) if v.comment else None)


def _bool(name: str, comment: str | None = None) -> iec.Variable:
    return iec.Variable(name, iec.Elementary("BOOL"), None, comment)


def _int(name: str, comment: str | None = None) -> iec.Variable:
    return iec.Variable(name, iec.Elementary("INT"), None, comment)


def _lists(*pairs) -> tuple[iec.VarList, ...]:
    return tuple(iec.VarList(kind, tuple(vs)) for kind, vs in pairs if vs)


def _methods(spec: FbSpec) -> list[iec.Method]:
    out = []
    for m in spec.methods:
        out.append(iec.Method(
            m.name,
            _lists(("VAR_INPUT", [_var(v) for v in m.inputs]), ("VAR_OUTPUT", [_var(v) for v in m.outputs]),
                   ("VAR", [_var(v) for v in m.locals])),
            None if m.body is None else iec.StBody(m.body.strip("\n")),
            parse_type(m.return_type, m.where) if m.return_type else None,
            None, comment_text(m.comment) if m.comment else None))
    return out


def _properties(spec: FbSpec, interface: bool = False) -> list[iec.Property]:
    out = []
    for p in spec.properties:
        if interface:
            out.append(iec.Property(p.name, parse_type(p.type, p.where), None, None, None,
                                    has_get=p.get is not None or p.set is None, has_set=p.set is not None))
        else:
            out.append(iec.Property(p.name, parse_type(p.type, p.where),
                                    iec.StBody(p.get.strip("\n")) if p.get is not None else None,
                                    iec.StBody(p.set.strip("\n")) if p.set is not None else None,
                                    None, has_get=p.get is not None, has_set=p.set is not None))
    return out


def build_interface(spec: FbSpec) -> iec.Interface:
    if spec.kind != "interface":
        raise ValueError(f"{spec.name} is not an interface")
    return iec.Interface(spec.name, tuple(_methods(spec)), tuple(_properties(spec, interface=True)),
                         (spec.extends,) if spec.extends else ())


def build_pou(spec: FbSpec, form: str = "sfc") -> iec.Pou:
    """The FB of ``spec``; ``form`` chooses the ECSFC body (ignored for device FBs)."""
    if form not in FORMS:
        raise ValueError(f"form must be one of {FORMS}")
    if spec.kind == "interface":
        raise ValueError(f"{spec.name} is an interface; use build_interface")
    comment = comment_text(spec.comment) if spec.comment else None
    if spec.kind == "device":
        return iec.Pou(spec.name, "functionBlock",
                       _lists(("VAR_INPUT", [_var(v) for v in spec.inputs + spec.data]),
                              ("VAR_OUTPUT", [_var(v) for v in spec.outputs]),
                              ("VAR", [_var(v) for v in spec.locals])),
                       iec.StBody(spec.body), None, spec.extends, spec.implements, tuple(_methods(spec)),
                       tuple(_properties(spec)), (), comment)
    return _service_pou(spec, form, comment)


def _service_pou(spec: FbSpec, form: str, comment) -> iec.Pou:
    chart = ecsfc.build_chart(spec)
    inputs = []
    if spec.dfb is not None:
        inputs.append(iec.Variable(spec.dfb.name, iec.Pointer(iec.Derived(spec.dfb.type)), None,
                                   comment_text(spec.dfb.comment) if spec.dfb.comment else "the device FB"))
    for s in spec.services:
        inputs.append(_bool(s.request, "initialisation event" if s.is_init else f"request of service {s.name}"))
    inputs += [_var(v) for v in spec.inputs + spec.data]
    outputs = [_bool(s.completion, "initialisation completed event" if s.is_init else f"service {s.name} completed")
               for s in spec.services]
    outputs += [_int("NSERVICES", "number of running services (0 or 1)"),
                _int("SERVICE", "running service: 0 idle, " + ", ".join(
                    f"{spec.service_number(s.name)} {s.name}" for s in spec.services))]
    outputs += [_var(v) for v in spec.outputs]
    local = [_var(v) for v in spec.locals]
    for s in spec.services:
        local += [_bool(ecsfc.suspend_flag(s), f"suspension of {s.name} requested"),
                  _bool(ecsfc.reset_flag(s), f"reset of {s.name} requested")]
    local.append(_bool("SUSPENDED", "the running service is suspended"))
    actions: tuple[iec.Action, ...] = ()
    if form == "st":
        local.append(_bool(st_form.STARTED, "the initial step has been activated"))
        local += [_bool(st_form.marker(step.name), f"step {step.name} active") for step in chart.steps]
        local += [_bool(name, f"{tr.source} -> {tr.target} fires")
                  for name, tr in zip(st_form.transition_markers(chart), chart.transitions)]
        body: iec.Body = iec.StBody(st_form.st_body(chart))
    else:
        body, actions = sfc_body(chart)
    bool_t = iec.Elementary("BOOL")
    methods = tuple(_methods(spec)) + (
        iec.Method("Suspend", (), iec.StBody(ecsfc.suspend_method_body(spec)), bool_t, None,
                   "suspend the running service and make its field outputs safe"),
        iec.Method("Reset", (), iec.StBody(ecsfc.reset_method_body(spec)), bool_t, None,
                   "return a suspended service to idle"))
    return iec.Pou(spec.name, "functionBlock",
                   _lists(("VAR_INPUT", inputs), ("VAR_OUTPUT", outputs), ("VAR", local)),
                   body, None, spec.extends, spec.implements, methods, tuple(_properties(spec)), actions, comment)


def action_name(step: str) -> str:
    return f"A_{step}"


def sfc_body(chart: ecsfc.Chart) -> tuple[iec.SfcBody, tuple[iec.Action, ...]]:
    steps = tuple(iec.SfcStep(s.name, i == 0, (iec.SfcAction(action_name(s.name), "N"),))
                  for i, s in enumerate(chart.steps))
    transitions = tuple(iec.SfcTransition(t.source, t.target, t.condition) for t in chart.transitions)
    actions = tuple(iec.Action(action_name(s.name),
                               iec.StBody(f"IF {s.name}.X THEN\n{ecsfc.indent(s.action)}\nEND_IF;"))
                    for s in chart.steps)
    return iec.SfcBody(steps, transitions), actions
