"""What the coordination program needs from an FB type it declares but does not ship.

An *external* FB type (one that neither ``library/`` nor the service library
describes) must be supplied by the user's project. This module derives, from
the plan, the pins the generated program reads and writes, with the IEC type
it relies on and the role each pin plays, so that the header of the program
can state the contract and the equivalence check can build stand-in FBs.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, field

from pn2plc.codegen.literals import ANY_INT, ANY_REAL, INTEGER_RANGES, REAL_TYPES
from pn2plc.codegen.plan import NetPlan
from pn2plc.errors import ModelError, Pn2plcError

# Generic types name what a literal initialiser accepts; stand-ins need one concrete type.
CONCRETE = {"ANY_INT": "DINT", "ANY_REAL": "LREAL"}
DINT_MAX = 2 ** 31 - 1
WIDTH = 110  # header lines are wrapped to stay readable in an editor


@dataclass
class Pin:
    name: str  # as first written
    kind: str  # request | pointer | in_out | parameter | output
    roles: list = field(default_factory=list)  # what the program does with it
    types: list = field(default_factory=list)  # IEC types the program relies on (generic for numbers)
    details: list = field(default_factory=list)  # which instance/transition uses the pin, and how
    pointees: list = field(default_factory=list)  # pointer and in_out pins: the FB types of the bound instances
    wide: bool = False  # an integer parameter beyond DINT
    enum_values: list = field(default_factory=list)  # an enumerated parameter: the values the net gives

    @property
    def role(self) -> str:
        return "; ".join(self.roles)

    @property
    def concrete_type(self) -> str:
        if self.types[0] == "ANY_INT" and self.wide:
            return "LINT"
        return CONCRETE.get(self.types[0], self.types[0])

    def text(self, kind: str) -> str:
        more = f" ({', '.join(self.details)})" if self.details else ""
        common = "; bound to instances of different types: declare it with a base type they all EXTEND" \
            if len(self.pointees) > 1 else ""
        values = f"; an enumerated type with at least {', '.join(self.enum_values)}" if self.enum_values else ""
        return f"{kind} {self.name} : {' or '.join(self.types)} - {self.role}{values}{common}{more}"


@dataclass
class FbInterface:
    type: str
    instances: list = field(default_factory=list)  # IEC names of the instances of this type
    inputs: dict = field(default_factory=dict)  # PIN (upper case) -> Pin, VAR_IN_OUT pins (kind in_out) too
    outputs: dict = field(default_factory=dict)  # PIN (upper case) -> Pin
    variant_of: str | None = None  # the net's FB type this one repeats for another bound type


def external_interfaces(plan: NetPlan) -> list[FbInterface]:
    """One FbInterface per external FB type, in the order of first declaration.

    Instances of one type that use a pin in incompatible ways are a located error."""
    net = plan.net
    type_of = {inst.name: inst.type for inst in plan.instances}
    fired_by = {name: net.transitions[t].name for t, name in plan.requests.items()}
    read = output_uses(plan)
    how = "assigned by the program every scan" if plan.pointers_in_body else \
        "set by the initialiser and re-assigned every scan"
    found: dict[str, FbInterface] = {}
    for inst in plan.instances:
        if not inst.external:
            continue
        fb = found.setdefault(inst.type.upper(), FbInterface(inst.type, variant_of=inst.variant_of))
        fb.instances.append(inst.name)
        element = f"instance '{inst.original}'"
        for pin, request in inst.requests:
            _use(fb.inputs, pin, "request", REQUEST_ROLES[inst.handshake], "BOOL", fired_by[request], element)
        for pin, value in inst.bindings:
            if pin in inst.in_outs:
                target = inst.in_outs[pin]
                used = _use(fb.inputs, pin, "in_out", IN_OUT_ROLE, type_of[target], f"{inst.name}: {target}",
                            element)
                if type_of[target] not in used.pointees:
                    used.pointees.append(type_of[target])
            elif pin in inst.pointers:
                target = inst.pointers[pin]
                used = _use(fb.inputs, pin, "pointer", f"pointer to the bound instance, {how}",
                            f"{plan.pointer_type} {type_of[target]}", f"{inst.name}: {target}", element)
                if type_of[target] not in used.pointees:
                    used.pointees.append(type_of[target])
            else:
                literal = inst.literals[pin]
                used = _use(fb.inputs, pin, "parameter", "parameter, set by the instance's initialiser",
                            literal.type, f"{inst.name}: {value}", element)
                used.wide = used.wide or (literal.type == ANY_INT and abs(literal.value) > DINT_MAX)
                if literal.is_enum and literal.value not in used.enum_values:
                    used.enum_values.append(literal.value)
        for pin, role, detail in read.get(inst.name, ()):
            _use(fb.outputs, pin, "output", role, "BOOL", detail, element)
        if inst.busy is not None:
            keeps = "the program keeps calling the FB and " if inst.call == "event" and inst.requests else ""
            _use(fb.outputs, inst.busy.split(".", 1)[1], "output", f"busy: TRUE while a command runs ({keeps}RESET "
                 f"waits for it, unless generated with --reset-while-running)", "BOOL", None, element)
        if inst.reports_services:
            keeps = "the program keeps calling the FB and " if inst.call == "event" and inst.requests else ""
            _use(fb.outputs, "NSERVICES", "output", f"services running: while > 0 {keeps}RESET waits (unless generated with --reset-while-running)",
                 "INT", None, element)
        clash = set(fb.inputs) & set(fb.outputs)
        if clash:
            raise ModelError(f"FB type {fb.type}: '{fb.inputs[min(clash)].name}' is an input of one instance and "
                             f"an output the net reads of another", element=element)
    return list(found.values())


IN_OUT_ROLE = "the bound instance, passed by the program at every call of the FB"
REQUEST_ROLES = {
    "pulse": "request: TRUE in the scan its transition fires, FALSE for at least one call before the next",
    "execute": "request, handshake execute: TRUE from its transition's firing until the done or error output "
               "rises, then FALSE for at least one call before the next",
}


def sections(fb: FbInterface) -> tuple:
    """(VAR_INPUT, VAR_IN_OUT, VAR_OUTPUT) with their pins, as the contract and the stand-ins declare them."""
    return (("VAR_INPUT", {k: p for k, p in fb.inputs.items() if p.kind != "in_out"}),
            ("VAR_IN_OUT", {k: p for k, p in fb.inputs.items() if p.kind == "in_out"}),
            ("VAR_OUTPUT", fb.outputs))


def output_uses(plan: NetPlan) -> dict[str, list]:
    """instance -> [(pin, role, detail)] for every FB output the net reads."""
    net = plan.net
    uses: dict[str, list] = {}

    def use(source: int, role: str, detail: str) -> None:
        src = plan.sources[source]
        if src.origin == "fb_output":
            inst, pin = src.expr.split(".")
            uses.setdefault(inst, []).append((pin, role, detail))

    for t, s in plan.signal_source.items():
        tr = net.transitions[t]
        use(s, "completion: fires its transition", f"{tr.name}: {'rising edge' if tr.edge == 'rising' else 'while TRUE'}")
    for t, s in plan.guard_source.items():
        use(s, "guard: its transition may fire only while TRUE", net.transitions[t].name)
    for p, s in plan.switch_source.items():
        use(s, "switch: its monitor place restricts only while TRUE", net.places[p].name)
    return uses


def _use(pins: dict, name: str, kind: str, role: str, iec_type: str, detail: str | None, element: str) -> Pin:
    """Record one use of a pin by one instance; uses by instances of one type must agree."""
    pin = pins.setdefault(name.upper(), Pin(name, kind))
    if pin.kind != kind:
        raise ModelError(f"'{name}' is a {kind} here but a {pin.kind} of another instance of the same FB type",
                         element=element)
    if role not in pin.roles:
        pin.roles.append(role)
    if detail and detail not in pin.details:
        pin.details.append(detail)
    if iec_type not in pin.types:
        if kind in ("pointer", "in_out") or not pin.types:
            pin.types.append(iec_type)
        elif _common_type(iec_type, pin.types[0]):
            pin.types = [_common_type(iec_type, pin.types[0])]
        else:
            raise ModelError(f"'{name}' is given a {iec_type} here but a {pin.types[0]} by another instance of "
                             f"the same FB type", element=element)
    return pin


def _common_type(a: str, b: str) -> str | None:
    """The one type both literals initialise: an untyped number yields to a typed one of its family,
    and an integer literal initialises a REAL too."""
    for x, y in ((a, b), (b, a)):
        if x == ANY_INT and (y in INTEGER_RANGES or y in REAL_TYPES or y == ANY_REAL):
            return y
        if x == ANY_REAL and y in REAL_TYPES:
            return y
    return None


def interface_lines(interfaces: list[FbInterface]) -> list[str]:
    """The header's statement of what each external FB type must offer."""
    if not interfaces:
        return []
    lines = ["External FB types: not generated; the project must provide them with at least these pins."]
    for fb in interfaces:
        lines.append(f"  FUNCTION_BLOCK {fb.type} (instances {', '.join(fb.instances)})")
        if fb.variant_of:
            lines.append(f"    the same FB as {fb.variant_of} for a different bound type: no inheritance here, a "
                         f"VAR_IN_OUT takes one type")
        for kind, pins in sections(fb):
            for pin in pins.values():
                lines += textwrap.wrap(pin.text(kind), WIDTH, initial_indent="    ", subsequent_indent="        ",
                                       break_on_hyphens=False)
        if not fb.inputs and not fb.outputs:
            lines.append("    (no pins used: declared only)")
    return lines


def stand_in_bases(interfaces: list[FbInterface]) -> dict[str, str]:
    """FB type -> base type for stand-ins, so that a pointer (or in_out) pin bound to instances of
    several types accepts them all (the header asks the real types for the same)."""
    external = {fb.type.upper() for fb in interfaces}
    bases: dict[str, str] = {}
    for fb in interfaces:
        for pin in fb.inputs.values():
            if len(pin.pointees) < 2:
                continue
            first, *others = pin.pointees
            for other in others:
                if _derives(other, first, bases):
                    continue
                root = other  # the top of other's chain takes first as its base
                while root.upper() in bases:
                    root = bases[root.upper()]
                if root.upper() not in external or _derives(first, root, bases):
                    raise Pn2plcError(f"FB type {fb.type}: stand-ins cannot give {first} and {other} a common "
                                      f"base for pin {pin.name}; verify this net with the real FB types "
                                      f"(extra_files)")
                bases[root.upper()] = first
    return bases


def _derives(name: str, base: str, bases: dict) -> bool:
    while name is not None:
        if name.upper() == base.upper():
            return True
        name = bases.get(name.upper())
    return False


def enumerated_types(interfaces: list[FbInterface]) -> dict[str, list]:
    """Enumerated types the parameters name -> the values given (stand-ins declare them)."""
    found: dict[str, list] = {}
    for fb in interfaces:
        for pin in fb.inputs.values():
            if pin.enum_values:
                values = found.setdefault(pin.types[0], [])
                values += [v for v in pin.enum_values if v not in values]
    return found


def standard_lines(plan: NetPlan) -> list[str]:
    """The header's word on how the program drives the standard FBs it declares."""
    lines = []
    for inst in plan.instances:
        if inst.standard is None:
            continue
        text = f"  {inst.name} : {inst.type} (standard FB) - called every scan"
        if inst.holds:
            until = f"until {' or '.join(inst.releases)} is TRUE" if inst.releases else \
                "on (the net reads none of its outputs)"
            text += f"; {', '.join(pin for pin, _k in inst.holds)} held from its request {until}"
        if inst.requests:
            text += "; a request is a rising edge of its own (first a call with the pin FALSE)"
        lines += textwrap.wrap(text, WIDTH, subsequent_indent="      ", break_on_hyphens=False)
    return ["Standard FBs:"] + lines if lines else []


__all__ = ["Pin", "FbInterface", "external_interfaces", "interface_lines", "sections", "IN_OUT_ROLE", "stand_in_bases", "enumerated_types",
           "standard_lines"]
