"""How a request reaches its FB: the request pins of a net and their handshakes.

SEMANTICS.md, "Request handshakes". A request pin is an FB input that
controllable transitions drive (``request: AX1.Execute``). Every pin of a
service FB (not of a standard FB, which has its own rule) is *separated*: the
FB sees it FALSE for at least one call between two requests, so an FB that
detects the pin's rising edge never merges two of them. A transition whose pin
was TRUE at the FB's previous call waits. The handshake says how long the pin
stays TRUE:

- ``pulse`` (default): for the scan its transition fires;
- ``execute`` (PLCopen): from the firing until the rising edge of the FB's
  ``done``, ``error`` or ``aborted`` output (default ``Done``, ``Error`` and
  ``CommandAborted``), which the net must listen to as rising events.

``busy`` names a BOOL output that says a command runs: RESET waits for it
instead of ``NSERVICES``. The settings are keys of an instance, or of its FB
type under the net's ``fb_types`` (the instance's own keys win); the reader
merges ``fb_types`` into the instances, so the model sees instances only.

This module is part of the model: the reference engine and the code
generator both read the pins from here.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from pn2plc.errors import ModelError
from pn2plc.model.net import CONTROLLABLE, RISING, UNCONTROLLABLE, PetriNet

PULSE = "pulse"
EXECUTE = "execute"
HANDSHAKES = (PULSE, EXECUTE)
# the keys of an instance (or of its FB type under fb_types) that are the program's, not FB inputs
HANDSHAKE_KEYS = ("handshake", "done", "error", "aborted", "busy")
PROGRAM_KEYS = ("type", "call", *HANDSHAKE_KEYS)
ENDS = ("done", "error", "aborted")  # the outputs whose rising edge ends an execute command
PLCOPEN_PINS = {"done": "Done", "error": "Error", "aborted": "CommandAborted", "busy": "Busy"}  # under execute
NONE = "none"  # error: none / aborted: none / busy: none, the FB has no such output

# IEC 61131-3 standard FBs (their pins: pn2plc.codegen.standard_fbs): called every scan, a timer's
# IN held by their own rule, so they take no handshake.
STANDARD_FB_TYPES = frozenset({"TON", "TOF", "TP", "CTU", "CTD", "CTUD", "R_TRIG", "F_TRIG", "SR", "RS"})

_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


@dataclass(frozen=True)
class RequestPin:
    """One FB input driven by requests."""

    instance: str  # as named in the net
    pin: str  # as first written in a request
    handshake: str  # pulse | execute
    drivers: tuple[int, ...]  # controllable transitions that drive it, declaration order
    releases: tuple[str, ...] = ()  # execute: the net inputs whose rising edge ends the command

    @property
    def name(self) -> str:
        return f"{self.instance}.{self.pin}"

    @property
    def ends_text(self) -> str:
        """``AX1.Done, AX1.Error or AX1.CommandAborted``: what ends an execute command, in words."""
        *first, last = self.releases
        return f"{', '.join(first)} or {last}" if first else last


@dataclass(frozen=True)
class InstanceHandshake:
    handshake: str
    done: str | None  # execute only
    error: str | None  # execute only; None: the FB has no error output
    aborted: str | None  # execute only; None: no command of the FB is ever aborted
    busy: str | None  # a BOOL output: a command runs (RESET waits); None: none (pulse: NSERVICES, if any)

    @property
    def ends(self) -> tuple:
        """(key, output) of the outputs that end a command under execute."""
        return tuple((key, pin) for key, pin in zip(ENDS, (self.done, self.error, self.aborted)) if pin)


def is_standard(spec) -> bool:
    return isinstance(spec, dict) and isinstance(spec.get("type"), str) and spec["type"].upper() in STANDARD_FB_TYPES


def instance_handshake(name: str, spec) -> InstanceHandshake:
    """The handshake settings of instance ``name`` (a located ModelError for a bad value)."""
    spec = spec if isinstance(spec, dict) else {}
    element = f"instance '{name}'"
    given = [key for key in HANDSHAKE_KEYS if key in spec]
    if is_standard(spec):
        if given:
            raise ModelError(f"'{given[0]}': a standard FB ({spec['type']}) takes no handshake (the program "
                             f"drives its pins by the standard FBs' rule, see the README)", element=element,
                             key=(given[0],))
        return InstanceHandshake(PULSE, None, None, None, None)
    handshake = spec.get("handshake", PULSE)
    if handshake not in HANDSHAKES:
        raise ModelError(f"handshake must be {' or '.join(HANDSHAKES)}, not {handshake!r}", element=element,
                         key=("handshake",))
    pins = {}
    for key in (*ENDS, "busy"):
        if key not in spec:
            pins[key] = PLCOPEN_PINS[key] if handshake == EXECUTE else None
            continue
        value = spec[key]
        if value == NONE and key == "done":
            raise ModelError("done cannot be none: a command ends when its done output rises", element=element,
                             key=(key,))
        if value == NONE:
            pins[key] = None
        elif isinstance(value, str) and _IDENTIFIER.match(value) and value.upper() != "NSERVICES":
            pins[key] = value
        else:
            allowed = "a BOOL output of the FB" + ("" if key == "done" else " or none")
            raise ModelError(f"{key} must name {allowed}, not {value!r}", element=element, key=(key,))
        if key in ENDS and handshake != EXECUTE:
            raise ModelError(f"'{key}' is an output that ends a command under handshake: execute; this "
                             f"instance's handshake is {handshake}", element=element, key=(key,))
    named = [(key, pins[key]) for key in (*ENDS, "busy") if pins[key] is not None]
    for i, (key, pin) in enumerate(named):
        for other, other_pin in named[:i]:
            if pin.upper() == other_pin.upper():
                raise ModelError(f"{other} and {key} name the same output {pin}", element=element, key=(key,))
    return InstanceHandshake(handshake, pins["done"], pins["error"], pins["aborted"], pins["busy"])


def running_input(name: str, spec) -> str:
    """The input that says a command of instance ``name`` runs: ``<name>.<busy>`` with a busy output,
    else ``<name>.NSERVICES`` (TRUE: NSERVICES > 0)."""
    busy = instance_handshake(name, spec).busy
    return f"{name}.{busy}" if busy else f"{name}.NSERVICES"


def request_pins(net: PetriNet) -> tuple[RequestPin, ...]:
    """The separated request pins of ``net``, in the order of their first request (a located
    ModelError when an execute instance lacks what its handshake needs)."""
    instances = net.instances or {}
    by_upper = {name.upper(): name for name in instances}
    found: dict[tuple[str, str], list] = {}  # (instance, PIN) -> [pin as written, drivers]
    for i, t in enumerate(net.transitions):
        if t.kind != CONTROLLABLE:
            continue
        for text in t.requests:
            instance, _dot, pin = text.partition(".")
            instance = by_upper.get(instance.upper(), instance)
            if instance not in instances or not pin or is_standard(instances[instance]):
                continue  # not an FB pin (the generator names that error), or a standard FB's
            entry = found.setdefault((instance, pin.upper()), [pin, []])
            if i not in entry[1]:
                entry[1].append(i)
    for name, spec in instances.items():
        if instance_handshake(name, spec).handshake == EXECUTE and not any(i == name for i, _p in found):
            raise ModelError("handshake: execute, but no request drives this instance", element=f"instance '{name}'",
                             key=("handshake",) if "handshake" in spec else ())
    pins = []
    for (instance, _upper), (pin, drivers) in found.items():
        hs = instance_handshake(instance, instances[instance])
        releases = _releases(net, instance, hs) if hs.handshake == EXECUTE else ()
        pins.append(RequestPin(instance, pin, hs.handshake, tuple(drivers), releases))
    for instance in {p.instance for p in pins if p.handshake == EXECUTE}:
        own = [p.pin for p in pins if p.instance == instance]
        if len(own) > 1:
            raise ModelError(f"handshake: execute, but the net drives {', '.join(own)}: a command FB takes its "
                             f"commands on one input (its Execute)", element=f"instance '{instance}'",
                             key=("handshake",))
    return tuple(pins)


def _releases(net: PetriNet, instance: str, hs: InstanceHandshake) -> tuple[str, ...]:
    """The rising signals of ``instance``'s done, error and aborted outputs; each must have a listener,
    or the command would end without the net knowing."""
    found = []
    requested = {t.upper().partition(".")[2] for u in net.transitions if u.kind == CONTROLLABLE for t in u.requests
                 if t.partition(".")[0].upper() == instance.upper()}
    for key, pin in hs.ends:
        if pin.upper() in requested:
            raise ModelError(f"{key} names {pin}, a request input of {instance}: it must name an output that ends "
                             f"a command", element=f"instance '{instance}'",
                             key=(key,) if key in _given(net, instance) else ("handshake",))
        heard = [t.input_signal for t in net.transitions if t.kind == UNCONTROLLABLE and t.edge == RISING
                 and _is_output(t.input_signal, instance, pin)]
        if not heard:
            hint = {"error": " (an uncontrollable transition, e.g. into a fault place), or say error: none",
                    "aborted": " (a command aborted by another one on the same axis, or by a stop), or say "
                               "aborted: none"}.get(key, "")
            raise ModelError(f"handshake: execute ends a command on the rising edge of {instance}.{pin}, but no "
                             f"rising transition listens to it: add one with event: {instance}.{pin}{hint}",
                             element=f"instance '{instance}'", key=(key,) if key in _given(net, instance) else
                             ("handshake",))
        found.extend(dict.fromkeys(heard))
    return tuple(dict.fromkeys(found))


def _given(net: PetriNet, instance: str) -> set:
    spec = net.instances.get(instance)
    return set(spec) if isinstance(spec, dict) else set()


def _is_output(signal: str | None, instance: str, pin: str) -> bool:
    if not signal or "." not in signal:
        return False
    owner, _dot, output = signal.partition(".")
    return owner.upper() == instance.upper() and output.upper() == pin.upper()


__all__ = ["PULSE", "EXECUTE", "HANDSHAKES", "HANDSHAKE_KEYS", "PROGRAM_KEYS", "ENDS", "STANDARD_FB_TYPES", "RequestPin",
           "InstanceHandshake", "instance_handshake", "request_pins", "running_input", "is_standard"]
