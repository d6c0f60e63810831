"""The IEC 61131-3 standard function blocks as FB instance types of a net.

``instances: {T1: {type: TON, PT: T#2s}}`` declares a timer that a request
starts (``request: T1.IN``) and whose output a completion listens to
(``event: T1.Q``). Their pins are the standard's; CODESYS spells a few inputs
its own way (``RESET`` for ``R``, ``LOAD`` for ``LD``, ``SET1`` for ``S1``...),
so the code uses the target's spelling and net.yaml accepts both.

How the program drives them (README, "Standard FBs"): a standard FB is called
once every scan, since it measures time or edges between calls. A request pin
is TRUE in the scan its transition fires, except a timer's ``IN``, which is
held from its request until an output of the instance that the net reads is
TRUE, so that a TON started by a request goes on timing. In a scan where a
request fires, the FB is first called with that pin FALSE, so every request is
a rising edge of its own (a TON restarts, a counter counts it).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pn2plc.codegen.statements import Assign, Call, if_


@dataclass(frozen=True)
class StandardPin:
    name: str  # IEC 61131-3 name
    direction: str  # input | output
    type: str
    codesys: str | None = None  # CODESYS' spelling when it differs


@dataclass(frozen=True)
class StandardFb:
    name: str
    pins: tuple
    held: frozenset = field(default_factory=frozenset)  # request pins held until an output the net reads

    def pin(self, name: str) -> StandardPin | None:
        """The pin called ``name`` (IEC or CODESYS spelling, any case), or None."""
        key = name.upper()
        return next((p for p in self.pins if key in (p.name, p.codesys)), None)

    def spelled(self, pin: StandardPin, vendor: bool) -> str:
        """The pin as the target writes it: CODESYS' spelling on the CODESYS targets."""
        return pin.codesys if vendor and pin.codesys else pin.name

    def names(self, direction: str) -> str:
        return ", ".join(p.name for p in self.pins if p.direction == direction)


def _pins(*specs) -> tuple:
    return tuple(StandardPin(*spec) for spec in specs)


_TIMER = _pins(("IN", "input", "BOOL"), ("PT", "input", "TIME"), ("Q", "output", "BOOL"), ("ET", "output", "TIME"))
_TRIGGER = _pins(("CLK", "input", "BOOL"), ("Q", "output", "BOOL"))

STANDARD_FBS = {fb.name: fb for fb in (
    StandardFb("TON", _TIMER, frozenset({"IN"})),
    StandardFb("TOF", _TIMER, frozenset({"IN"})),
    StandardFb("TP", _TIMER, frozenset({"IN"})),
    StandardFb("CTU", _pins(("CU", "input", "BOOL"), ("R", "input", "BOOL", "RESET"), ("PV", "input", "INT"),
                            ("Q", "output", "BOOL"), ("CV", "output", "INT"))),
    StandardFb("CTD", _pins(("CD", "input", "BOOL"), ("LD", "input", "BOOL", "LOAD"), ("PV", "input", "INT"),
                            ("Q", "output", "BOOL"), ("CV", "output", "INT"))),
    StandardFb("CTUD", _pins(("CU", "input", "BOOL"), ("CD", "input", "BOOL"), ("R", "input", "BOOL", "RESET"),
                             ("LD", "input", "BOOL", "LOAD"), ("PV", "input", "INT"), ("QU", "output", "BOOL"),
                             ("QD", "output", "BOOL"), ("CV", "output", "INT"))),
    StandardFb("R_TRIG", _TRIGGER),
    StandardFb("F_TRIG", _TRIGGER),
    StandardFb("SR", _pins(("S1", "input", "BOOL", "SET1"), ("R", "input", "BOOL", "RESET"), ("Q1", "output", "BOOL"))),
    StandardFb("RS", _pins(("S", "input", "BOOL", "SET"), ("R1", "input", "BOOL", "RESET1"), ("Q1", "output", "BOOL"))),
)}


def standard_call(inst, element=None) -> list:
    """Phase 5 for one standard FB instance (an InstancePlan), as statements; ``element``
    tags the call itself.

    Held pins are ``PN_HOLD[k]``: set by a request, kept until an output the net reads is
    TRUE (read before the call, as the net read it)."""
    statements = []
    reqs: dict[str, list] = {}
    for pin, req in inst.requests:
        reqs.setdefault(pin, []).append(req)
    held = dict(inst.holds)
    fired = {pin: " OR ".join(names) for pin, names in reqs.items()}
    release = " OR ".join(inst.releases)
    for pin, k in inst.holds:
        keep = f"PN_HOLD[{k}] AND NOT ({release})" if release else f"PN_HOLD[{k}]"
        statements.append(Assign(f"PN_HOLD[{k}]", f"{fired[pin]} OR ({keep})"))
    value = {pin: f"PN_HOLD[{held[pin]}]" if pin in held else fired[pin] for pin in reqs}
    if reqs:
        # a request is a rising edge of its own: the pin it drives is FALSE for one call first
        restart = [(pin, "FALSE") for pin in reqs]
        statements.append(if_(" OR ".join(dict.fromkeys(r for _p, r in inst.requests)),
                              [Call(inst.name, restart)]))
    statements.append(Call(inst.name, list(value.items()), element=element))
    return statements


def standard_fb(type_name) -> StandardFb | None:
    """The standard FB called ``type_name`` (IEC names ignore case), or None."""
    return STANDARD_FBS.get(type_name.upper()) if isinstance(type_name, str) else None


__all__ = ["STANDARD_FBS", "StandardFb", "StandardPin", "standard_fb", "standard_call"]
