"""What the coordination program needs from an FB type it declares but does not ship.

An *external* FB type (one that neither ``library/`` nor the service library
describes) must be supplied by the user's project. This module derives, from
the plan, the pins the generated program reads and writes, with the IEC type
it relies on and the role each pin plays, so that the header of the program
can state the contract and the equivalence check can build stand-in FBs.
"""

from __future__ import annotations

import re
import textwrap
from dataclasses import dataclass, field

from pn2plc.codegen.plan import NetPlan

# Generic types name what a literal initialiser accepts; stand-ins need one concrete type.
CONCRETE = {"ANY_INT": "DINT", "ANY_REAL": "LREAL"}
WIDTH = 110  # header lines are wrapped to stay readable in an editor


@dataclass
class Pin:
    name: str
    roles: list = field(default_factory=list)  # what the program does with it
    types: list = field(default_factory=list)  # IEC types the program relies on (generic for numbers)
    details: list = field(default_factory=list)  # which instance/transition uses the pin, and how

    @property
    def concrete_type(self) -> str:
        return CONCRETE.get(self.types[0], self.types[0])

    def add(self, iec_type: str, detail: str | None = None) -> None:
        if iec_type not in self.types:
            self.types.append(iec_type)
        if detail and detail not in self.details:
            self.details.append(detail)

    def text(self, kind: str) -> str:
        more = f" ({', '.join(self.details)})" if self.details else ""
        common = "; bound to instances of different types: declare it with a base type they all EXTEND" \
            if len(self.types) > 1 else ""
        return f"{kind} {self.name} : {' or '.join(self.types)} - {self.role}{common}{more}"

    @property
    def role(self) -> str:
        return "; ".join(self.roles)


@dataclass
class FbInterface:
    type: str
    instances: list = field(default_factory=list)  # IEC names of the instances of this type
    inputs: dict = field(default_factory=dict)  # pin -> Pin
    outputs: dict = field(default_factory=dict)  # pin -> Pin


def literal_type(text: str) -> str:
    """The IEC type a parameter literal (as the plan writes it) initialises."""
    if text in ("TRUE", "FALSE"):
        return "BOOL"
    if re.fullmatch(r"(L?T|L?TIME)#.*", text, re.IGNORECASE):
        return "TIME"
    if re.fullmatch(r"-?\d+", text):
        return "ANY_INT"
    return "ANY_REAL"


def external_interfaces(plan: NetPlan, pointer_type: str = "POINTER TO") -> list[FbInterface]:
    """One FbInterface per external FB type, in the order of first declaration.

    ``pointer_type`` is how a pointer binding is typed: ``POINTER TO`` (CODESYS)
    or ``REF_TO`` (IEC 61131-3 ed. 3, the plcopen target)."""
    net = plan.net
    type_of = {inst.name: inst.type for inst in plan.instances}
    fired_by = {name: net.transitions[t].name for t, name in plan.requests.items()}
    found: dict[str, FbInterface] = {}
    for inst in plan.instances:
        if not inst.external:
            continue
        fb = found.setdefault(inst.type.upper(), FbInterface(inst.type))
        fb.instances.append(inst.name)
        for pin, request in inst.requests:
            _pin(fb.inputs, pin, "request: TRUE in the scan its transition fires").add("BOOL", fired_by[request])
        for pin, value in inst.bindings:
            if pin in inst.pointers:
                target = inst.pointers[pin]
                how = "assigned by the program every scan" if plan.pointers_in_body else "set by the initialiser"
                _pin(fb.inputs, pin, f"pointer to the bound instance, {how}").add(
                    f"{pointer_type} {type_of[target]}", f"{inst.name}: {target}")
            else:
                _pin(fb.inputs, pin, "parameter, set by the instance's initialiser").add(
                    literal_type(value), f"{inst.name}: {value}")
        for pin, role, detail in output_uses(plan).get(inst.name, ()):
            _pin(fb.outputs, pin, role).add("BOOL", detail)
        if inst.call == "event" and inst.requests and inst.has_nservices:
            _pin(fb.outputs, "NSERVICES", "services running: while > 0 the program keeps calling the FB").add(
                "INT")
    return list(found.values())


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


def _pin(pins: dict, name: str, role: str) -> Pin:
    pin = pins.setdefault(name, Pin(name))
    if role not in pin.roles:
        pin.roles.append(role)
    return pin


def interface_lines(interfaces: list[FbInterface]) -> list[str]:
    """The header's statement of what each external FB type must offer."""
    if not interfaces:
        return []
    lines = ["External FB types: not generated; the project must provide them with at least these pins."]
    for fb in interfaces:
        lines.append(f"  FUNCTION_BLOCK {fb.type} (instances {', '.join(fb.instances)})")
        for kind, pins in (("VAR_INPUT", fb.inputs), ("VAR_OUTPUT", fb.outputs)):
            for pin in pins.values():
                lines += textwrap.wrap(pin.text(kind), WIDTH, initial_indent="    ", subsequent_indent="        ",
                                       break_on_hyphens=False)
        if not fb.inputs and not fb.outputs:
            lines.append("    (no pins used: declared only)")
    return lines


__all__ = ["Pin", "FbInterface", "external_interfaces", "interface_lines", "literal_type"]
