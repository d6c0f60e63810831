"""What both code styles need to know about a net, decided once.

Names (sanitised, unique per scope), the program interface (inputs, requests,
faults), where each signal comes from (a VAR_INPUT or an FB output), the FB
instances with their initialisers, the marking type, and the sparse
"who must be re-evaluated when this changes" lists that make a scan's work
proportional to what changed.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cached_property

from pn2plc.codegen.bound_type_variants import split_by_bound_type
from pn2plc.codegen.fb_pins import FbPins, has_pin, in_out_pin
from pn2plc.codegen.literals import LiteralError, parameter_literal
from pn2plc.codegen.names import Namer, comment_text, is_valid_identifier, sanitize
from pn2plc.codegen.standard_fbs import StandardFb, standard_fb
from pn2plc.errors import ModelError
from pn2plc.model import CONTROLLABLE, MONITOR, RISING, TIMED, UNCONTROLLABLE, did_you_mean, format_duration
from pn2plc.model import handshakes
from pn2plc.model.handshakes import EXECUTE, HANDSHAKE_KEYS, PULSE, instance_handshake

INT_MAX = 32767
DINT_MAX = 2147483647

# Transitions of one phase are split into groups; a group flag says "some member
# may have to be evaluated", so a quiescent scan tests one flag per group.
GROUP_SIZE = 32

# The program's interface: the names engineers read and wire, kept short and unprefixed.
PROGRAM_INTERFACE = ("M", "places", "FAULT", "Marking", "Faults", "FAULT_COUNT", "OVERFLOW",
                     "ENABLE", "RESET", "ACK", "FaultsLatched", "FAULT_ACTIVE", "RESET_REFUSED")
# The program's own machinery carries the PN_ prefix, so it stays out of the net's way
# (a net may well have a signal K or a request READY); net names yield to both.
PROGRAM_INTERNAL = ("PN_K", "PN_CAND", "PN_MEM", "PN_TMR", "PN_TIMING", "PN_PULSED", "PN_STARTED",
                    "PN_MEM_RESET", "PN_MEM_ACK", "PN_MEM_ENABLE", "PN_M0", "PN_TAKEN",
                    "PN_CG_U", "PN_CG_T", "PN_CG_C", "PN_ANY_U", "PN_ANY_T", "PN_ANY_C",
                    "PN_TRANSITIONS", "PN_READY", "PN_LINKED_AT", "PN_ARCS", "PN_LINKS", "PN_PA", "PN_PL",
                    "PN_ALLOC_FAULT", "PN_M_INIT", "PN_T_PHASE", "PN_T_GROUP", "PN_T_ARMED", "PN_ARC_T", "PN_ARC_P",
                    "PN_ARC_W", "PN_ARC_KIND", "PN_LINK_P", "PN_LINK_T", "PN_HOLD", "PN_NO_FAULTS", "PN_PLACES",
                    "PN_REQ_LAST", "PN_EXECUTE", "PN_REQ_NOW")
PROGRAM_RESERVED = PROGRAM_INTERFACE + PROGRAM_INTERNAL


def timer_name(k: int) -> str:
    """The portable flat style's timer of the k-th timed transition (1-based): one TON each."""
    return f"PN_TMR_{k}"


def timer_names(net) -> tuple:
    return tuple(timer_name(k) for k in range(1, len(net.indices_of_kind(TIMED)) + 1))


# Names of the shipped library (POU and type names live in the project scope).
LIBRARY_NAMES = ("PN_PLACE", "PN_TRANSITION", "PN_ARC", "PN_LINK", "PN_MARKING")


@dataclass(frozen=True)
class Source:
    """A BOOL read by the net: a program input or an FB instance output."""

    expr: str  # IEC expression: 'START' or 'FIL1.FILLOK'
    original: str
    origin: str  # 'input' | 'fb_output'


@dataclass
class InstancePlan:
    name: str  # IEC name of the instance
    original: str
    type: str
    initial: str | None  # '(PTSILO := ADR(S1), T_MIX := T#15s)'
    bindings: list  # [(input pin, value text)]
    pointers: dict = field(default_factory=dict)  # input pin -> IEC name of the instance it points to
    in_outs: dict = field(default_factory=dict)  # VAR_IN_OUT pin -> IEC name of the bound instance (passed
    #                                              at every call; targets whose bindings are in_out)
    requests: list = field(default_factory=list)  # [(pin, request variable)]
    call: str = "event"  # event | always | never
    variant_of: str | None = None  # the net's FB type, when the instance is declared with a variant of it for
    #                                another bound type (bound_type_variants: in_out bindings without EXTENDS)
    has_nservices: bool = True
    external: bool = True
    literals: dict = field(default_factory=dict)  # parameter pin -> Literal (its IEC type for the FB contract)
    standard: StandardFb | None = None  # a standard FB (TON, CTU...): called every scan, see standard_fbs
    holds: list = field(default_factory=list)  # standard FBs: [(request pin, PN_HOLD index)] held pins
    releases: list = field(default_factory=list)  # standard FBs: outputs the net reads; one TRUE releases holds
    handshake: str = PULSE  # pulse | execute (SEMANTICS.md, request handshakes)
    busy: str | None = None  # IEC path of the BOOL output that says a command runs (RESET waits for it)
    pins: list = field(default_factory=list)  # [PinPlan] of its request pins

    @property
    def reports_services(self) -> bool:
        """The program reads its NSERVICES: it is called and says how many services run (RESET waits)."""
        return self.has_nservices and self.busy is None and self.call != "never"

    @property
    def running(self) -> str | None:
        """TRUE while the FB says a command or service runs (its busy output, or NSERVICES > 0)."""
        if self.busy is not None and self.call != "never":
            return self.busy
        return f"({self.name}.NSERVICES > 0)" if self.reports_services else None


@dataclass(frozen=True)
class PinPlan:
    """A separated request pin (SEMANTICS.md, request handshakes): ``PN_REQ_LAST[index]`` is its
    value at the FB's last call, ``PN_EXECUTE[held]`` (execute only) the command waiting for its
    done, error or aborted."""

    index: int
    original: str  # INSTANCE.PIN as the net names it
    instance: str  # IEC name of the instance
    pin: str  # as the target spells it
    held: int | None  # execute: 1-based index into PN_EXECUTE
    drivers: tuple  # controllable transitions that drive it, in declaration order
    releases: tuple  # execute: the sources whose rising edge ends the command
    now: int | None = None  # pulse with several drivers: 1-based index into PN_REQ_NOW

    @property
    def last(self) -> str:
        return f"PN_REQ_LAST[{self.index}]"

    @property
    def waiting(self) -> str | None:
        return f"PN_EXECUTE[{self.held}]" if self.held else None

    @property
    def requested(self) -> str | None:
        """Pulse with several drivers: TRUE once one of them fired in this scan (ended at the call)."""
        return f"PN_REQ_NOW[{self.now}]" if self.now else None

    @property
    def taken(self) -> str | None:
        """The BOOL a firing sets so that no other request of this scan takes the pin (None: one driver)."""
        return self.waiting or self.requested


@dataclass(frozen=True)
class WatchNames:
    """What a watch window or an HMI reads by name: the program's outputs ``Marking`` (a STRUCT
    ``marking_type`` with one member per place) and ``Faults`` (``faults_type``, one BOOL per
    uncontrollable transition). The type names are project-scope names, unique against the
    POUs, FB types and the program's variables; member names are unique within their STRUCT."""

    marking_type: str
    faults_type: str
    places: tuple  # member of each place, in declaration order
    faults: dict  # uncontrollable transition index -> member


def watch_names(net, namer: Namer, scope_names, fault_index: dict) -> WatchNames:
    base = sanitize(net.name.upper(), "NET")
    marking_type = namer.unique(f"{base}_MARKING")
    faults_type = namer.unique(f"{base}_FAULTS")
    # a member never takes a project-scope name (ed. 2 compilers such as matiec refuse SILO : SILO)
    reserved = tuple(scope_names) + (marking_type.upper(), faults_type.upper())
    members = Namer(reserved)
    places = tuple(members.unique(p.name, "P") for p in net.places)
    members = Namer(reserved)
    faults = {t: members.unique(net.transitions[t].name, "T") for t in fault_index}
    return WatchNames(marking_type, faults_type, places, faults)


@dataclass
class NetPlan:
    net: object
    program: str
    place_names: list  # original names in declaration order
    place_ids: list  # IEC-safe names (comments, OOP labels)
    transition_ids: list
    inputs: list  # [(iec name, original)] in net.input_names order
    sources: list  # [Source], each once, in first-use order
    signal_source: dict  # transition index -> source index
    guard_source: dict  # transition index -> source index
    switch_source: dict  # place index -> source index
    requests: dict  # controllable transition index -> request variable name
    request_is_output: dict  # transition index -> bool
    request_pins: dict  # transition index -> [(instance, pin)]
    fault_index: dict  # uncontrollable transition index -> 1-based FAULT index
    instances: list  # [InstancePlan]
    marking_type: str  # INT | DINT
    marking_limit: int
    overflow_guard: bool
    phases: dict  # 'U' | 'T' | 'C' -> [transition index] in priority order
    group_of: dict  # transition index -> (phase, 1-based group number)
    consumers: list  # place index -> [transition index] (level/timed/controllable with the place in pre)
    timer_index: dict  # timed transition index -> 1-based timer number
    on_rise: dict  # source index -> [transition index] to mark when it rises
    on_fall: dict  # source index -> [transition index] to mark when it falls
    namer: Namer = None
    pointers_in_body: bool = False  # pointer bindings only as assignments of the program, not in initialisers
    pointer_type: str = "POINTER TO"  # how a pointer pin is typed: POINTER TO (CODESYS) or REF_TO (ed. 3)
    scalar_timers: bool = False  # flat style: PN_TMR_1, PN_TMR_2, ... instead of an ARRAY OF TON
    switched: frozenset = frozenset()  # indices of switchable monitor places
    hold_count: int = 0  # size of PN_HOLD: held request pins of standard FBs
    pins: list = field(default_factory=list)  # [PinPlan]: the separated request pins
    pins_of: dict = field(default_factory=dict)  # controllable transition -> [PinPlan] it drives
    watch: WatchNames = None  # the Marking and Faults outputs, by name
    # signals heard by several rising transitions: source index -> (PN_TAKEN index, listeners in
    # pass order); one edge is one event, which the first enabled listener takes
    shared_events: dict = field(default_factory=dict)
    shared_event_of: dict = field(default_factory=dict)  # rising listener -> its source in shared_events

    @cached_property
    def ends_of_source(self) -> dict:
        """Source index -> the execute pins its rising edge ends (their done, error or aborted)."""
        ends: dict = {}
        for pin in self.pins:
            for s in pin.releases:
                ends.setdefault(s, []).append(pin)
        return ends

    @cached_property
    def can_fault(self) -> bool:
        """Whether the net has a rising transition, the only kind whose event can be a fault."""
        return any(self.net.transitions[t].edge == RISING for t in self.fault_index)

    def groups(self, phase: str) -> list:
        members = self.phases[phase]
        return [members[i:i + GROUP_SIZE] for i in range(0, len(members), GROUP_SIZE)]

    def arcs_comment(self, t: int) -> str:
        """``REQ_FIL1 [controllable, priority 0]: S1_ready -1, S1_filling +1``."""
        net = self.net
        tr = net.resolved_transitions[t]
        pre = ", ".join(f"{p}*{w}" for p, w in tr.pre.items()) or "-"
        post = ", ".join(f"{p}*{w}" for p, w in tr.post.items()) or "-"
        extra = ""
        if tr.kind == TIMED:
            extra = f", delay {format_duration(tr.delay_ms)}"
        elif tr.kind == UNCONTROLLABLE:
            extra = f", {tr.edge} {tr.input_signal}"
        elif tr.guard:
            extra = f", guard {tr.guard}"
        return comment_text(f"t{t + 1} {tr.name} [{tr.kind}, priority {tr.priority}{extra}]: pre {pre}; post {post}")


def program_name(net) -> str:
    return sanitize(f"{net.name}_COORDINATION".upper(), "NET")


def _pins(value) -> tuple:
    if value is None:
        return ()
    if isinstance(value, str):
        return (value,)
    return tuple(value)


_DOTTED = re.compile(r"^([^.]+)\.([^.]+)$")


def _split_path(text: str, instances: dict, element: str, what: str, key: tuple):
    """'FIL1.FILLOK' -> ('FIL1', 'FILLOK') when FIL1 is an instance, else None."""
    m = _DOTTED.match(text)
    if not m:
        return None
    inst, pin = m.groups()
    if inst not in instances:
        raise ModelError(f"{what} '{text}' names instance '{inst}', which is not declared under 'instances'"
                         f"{did_you_mean(inst, instances)}", element=element, key=key)
    if not is_valid_identifier(pin) and not (standard_fb(_type_of(instances[inst])) and pin.isidentifier()):
        raise ModelError(f"{what} '{text}': '{pin}' is not a valid IEC identifier for an FB pin",
                         element=element, key=key)
    return inst, pin


def _type_of(spec):
    return spec.get("type") if isinstance(spec, dict) else None


def marking_type_for(net, bounds) -> tuple[str, int, bool]:
    """(type, limit, overflow_guard) from per-place absolute bounds (None = unknown)."""
    if bounds is not None:
        values = [bounds.get(p.name) for p in net.places]
        weights = [w for arcs in (net.pre_arcs, net.post_arcs) for column in arcs for _p, w in column]
        if values and all(v is not None for v in values) and max(abs(int(v)) for v in values) <= INT_MAX \
                and all(abs(p.marking) <= INT_MAX for p in net.places) and max(weights, default=0) <= INT_MAX:
            return "INT", INT_MAX, False
        if not net.places:
            return "INT", INT_MAX, False
    return "DINT", DINT_MAX, True


def _check_pin_uses(instance: str, call: str, bindings, requests, read: set) -> None:
    """One pin, one job: a parameter, a request input or an output the net reads."""
    element = f"instance '{instance}'"
    driven = {pin.upper() for pin, _request in requests}
    if requests and call == "never":
        raise ModelError(f"call: never, but the net drives its input(s) {', '.join(sorted(driven))}: the FB "
                         f"would never see a request (use call: event or always)", element=element, key=("call",))
    for pin, _value, key in bindings:
        if pin.upper() in driven:
            raise ModelError(f"'{pin}' is both a parameter and a request input", element=element, key=(key,))
        if pin.upper() in read:
            raise ModelError(f"'{pin}' is both a parameter (an input) and an output the net reads",
                             element=element, key=(key,))
    both = driven & read
    if both:
        raise ModelError(f"'{sorted(both)[0]}' is both a request input and an output the net reads",
                         element=element)


def _typo(value, instances: dict) -> str:
    """A hint when a text parameter looks like a misspelt instance name."""
    return did_you_mean(value, instances) if isinstance(value, str) and "#" not in value else ""


def plan_net(net, bounds=None, library=None, target=None) -> NetPlan:
    """Decide names, interface and bindings for the coordination program of ``net``.

    ``target`` (a :class:`pn2plc.codegen.targets.Target`, default codesys) gives the
    dialect's traits: how a pointer binding is written (``ADR``/``POINTER TO`` or
    ``REF``/``REF_TO``), whether it may sit in an instance initialiser or the program
    assigns it every scan, an ARRAY OF TON or one TON per timed transition, and how
    standard FBs' pins are spelled.

    What the net asks that no program can do is a ModelError naming the element
    and the key of the value (pn2plc.validate runs this for every command)."""
    if target is None:
        from pn2plc.codegen.targets import DEFAULT, get

        target = get(DEFAULT)
    address_operator = target.pointer_operator
    in_out = target.bindings == "in_out"
    library = library or {}
    instances_spec = dict(net.instances or {})
    namer = Namer(PROGRAM_RESERVED + (timer_names(net) if target.scalar_timers() else ()) + LIBRARY_NAMES
                  + target.reserved)
    prog = program_name(net)
    if namer.taken(prog):
        prog = prog + "_PRG"
    namer.reserve(prog)

    # FB type names are project-scope names: no variable may take them, and they may
    # not take a name the program or the net library needs.
    fb_types: set = set()
    for original, spec in instances_spec.items():
        if not isinstance(spec, dict) or not isinstance(spec.get("type"), str):
            raise ModelError("an instance needs 'type: FB_TYPE'", element=f"instance '{original}'")
        if spec["type"].upper() in fb_types:
            continue
        if namer.taken(spec["type"]):
            raise ModelError(f"type '{spec['type']}' is a name the generated code needs for itself "
                             f"(the program {prog}, its interface, or the net library): rename the FB type",
                             element=f"instance '{original}'", key=("type",))
        if not is_valid_identifier(spec["type"]) and not standard_fb(spec["type"]):
            raise ModelError(f"type '{spec['type']}' is not a valid IEC identifier", element=f"instance '{original}'",
                             key=("type",))
        fb_types.add(spec["type"].upper())
        namer.reserve(spec["type"])
    pins_of = {original: FbPins(spec["type"], standard_fb(spec["type"]), library.get(spec["type"].upper()),
                               target.vendor_pins) for original, spec in instances_spec.items()}
    # FB instances first: their names appear in request/event paths the user wrote.
    inst_names: dict[str, str] = {original: namer.unique(original, "FB") for original in instances_spec}
    # project-scope names an FB's pin may not take (ed. 2 compilers such as matiec refuse SILO : SILO)
    scope_names = frozenset(name.upper() for name in (*fb_types, prog, *LIBRARY_NAMES, *target.reserved))
    bound_types: dict[tuple, tuple] = {}  # (FB type, VAR_IN_OUT pin) -> (first instance, bound instance, key)

    n_t = len(net.transitions)

    # Sources: one per distinct signal/guard/switch text, in net.input_names order.
    sources: list[Source] = []
    source_index: dict[str, int] = {}
    inputs: list = []

    spelled: dict[tuple, str] = {}  # (instance, PIN) -> the pin as first written

    def same_spelling(inst: str, pin: str, element: str, key: tuple) -> None:
        """IEC names ignore case: V.Ready and V.READY are one pin, so the net must not treat them as two."""
        first = spelled.setdefault((inst, pins_of[inst].name(pin)), pin)
        if first != pin:
            raise ModelError(f"'{inst}.{pin}' and '{inst}.{first}' are the same FB pin (IEC names ignore "
                             f"case{', and a standard FB pin has one name' if pins_of[inst].standard else ''}): "
                             f"write it one way", element=element, key=key)

    def source_for(text: str, element: str, what: str, key: tuple) -> int:
        if text in source_index:
            return source_index[text]
        path = _split_path(text, instances_spec, element, what, key)
        if path:
            same_spelling(*path, element, key)
            try:
                pin = pins_of[path[0]].output(path[1], f"{'an' if what == 'event' else 'a'} {what}")
            except ValueError as exc:
                raise ModelError(f"{what} '{text}': {exc}", element=element, key=key) from None
            src = Source(f"{inst_names[path[0]]}.{pin}", text, "fb_output")
        else:
            name = namer.unique(text, "IN")
            inputs.append((name, text))
            src = Source(name, text, "input")
        source_index[text] = len(sources)
        sources.append(src)
        return source_index[text]

    signal_source, guard_source, switch_source = {}, {}, {}
    for i, t in enumerate(net.transitions):
        if t.kind == UNCONTROLLABLE:
            key = ("signal",) if t.signal else ("event",) if t.event else ()
            signal_source[i] = source_for(t.input_signal, f"transition '{t.name}'", "event", key)
    for i, t in enumerate(net.transitions):
        if t.kind == CONTROLLABLE and t.guard:
            guard_source[i] = source_for(t.guard, f"transition '{t.name}'", "guard", ("guard",))
    for i, p in enumerate(net.places):
        if p.switch:
            switch_source[i] = source_for(p.switch, f"place '{p.name}'", "switch", ("switch",))
    # Constraint switches without a monitor yet are still inputs of the program.
    for c in net.constraints:
        if c.switch:
            source_for(c.switch, f"constraint '{c.name}'", "switch", ("switch",))

    place_ids = [sanitize(p.name, "P") for p in net.places]
    transition_ids = [sanitize(t.name, "T") for t in net.transitions]

    requests, request_is_output, request_pins = {}, {}, {}
    inst_requests: dict[str, list] = {k: [] for k in instances_spec}
    for i, t in enumerate(net.transitions):
        if t.kind != CONTROLLABLE:
            continue
        name = namer.unique(t.name, "REQ")
        requests[i] = name
        pins = []
        listed = _pins(t.request)
        for k, text in enumerate(listed):
            element, key = f"transition '{t.name}'", ("request", k) if not isinstance(t.request, str) else ("request",)
            path = _split_path(text, instances_spec, element, "request", key)
            if not path:
                raise ModelError(f"request '{text}' must be INSTANCE.INPUT (an instance under 'instances')",
                                 element=element, key=key)
            same_spelling(*path, element, key)
            try:
                pin = pins_of[path[0]].request(path[1], "a request")
            except ValueError as exc:
                raise ModelError(f"request '{text}': {exc}", element=element, key=key) from None
            pins.append((inst_names[path[0]], pin))
            inst_requests[path[0]].append((pin, name))
        request_pins[i] = pins
        request_is_output[i] = not pins
    read_pins: dict[str, dict] = {}  # instance -> {PIN (upper case): IEC expression} of FB outputs the net reads
    for src in sources:
        if src.origin == "fb_output":
            inst = _DOTTED.match(src.original).group(1)
            read_pins.setdefault(inst, {})[src.expr.split(".")[1].upper()] = src.expr

    fault_index = {}
    for i, t in enumerate(net.transitions):
        if t.kind == UNCONTROLLABLE:
            fault_index[i] = len(fault_index) + 1

    instances = []
    hold_count = 0
    for original, spec in instances_spec.items():
        element = f"instance '{original}'"
        pins = pins_of[original]
        standard = pins.standard
        fb_type = standard.name if standard else spec["type"]
        lib = None if standard else library.get(fb_type.upper())
        pin_map = (lib or {}).get("bindings", {})
        call = "always" if standard else "event" if inst_requests[original] else "never"
        bindings, pointers, in_outs, literals = [], {}, {}, {}
        for key, value in spec.items():
            if key == "type":
                continue
            if key in HANDSHAKE_KEYS:
                continue  # the handshake settings, below
            if key == "call":
                if value not in ("event", "always", "never"):
                    raise ModelError("call must be event, always or never", element=element, key=(key,))
                if standard and value != "always":
                    raise ModelError(f"a standard FB ({fb_type}) measures time or edges between calls, so the "
                                     f"program calls it every scan: call: {value} is not possible (leave it out)",
                                     element=element, key=(key,))
                call = value
                continue
            if isinstance(value, str) and value in instances_spec:
                if standard:
                    raise ModelError(f"'{key}: {value}': a standard FB ({fb_type}) has no pointer inputs",
                                     element=element, key=(key,))
                if in_out and lib is not None:  # the shipped FBs are written with pointer pins
                    raise ModelError(f"'{key}: {value}': the shipped FB type {fb_type} takes the bound instance "
                                     f"through a pointer, which the {target.name} target does not write (its "
                                     f"bindings are VAR_IN_OUT)", element=element, key=(key,))
                if in_out:
                    pin = in_out_pin(key, scope_names)
                    bound_types.setdefault((fb_type.upper(), pin.upper()), (original, value, key))
                else:
                    pin = pin_map.get(key) or (key if key.isupper() else "PT" + key.upper())
                if lib is not None and not has_pin(lib["inputs"], pin):
                    missing = pins.missing(pin, "input", f"a{'n in_out' if in_out else ' pointer'} binding sets "
                                                         f"one of its inputs")
                    raise ModelError(f"'{key}: {value}': {missing}", element=element, key=(key,))
                if in_out:
                    text = inst_names[value]
                    in_outs[pin] = inst_names[value]
                else:
                    text = f"{address_operator}({inst_names[value]})"
                    pointers[pin] = inst_names[value]
            else:
                try:
                    literal = parameter_literal(value)
                    pin = pins.parameter(pin_map.get(key) or key.upper(), literal)
                except (LiteralError, ValueError) as exc:
                    raise ModelError(f"parameter '{key}': {exc}{_typo(value, instances_spec)}", element=element,
                                     key=(key,)) from None
                if literal.is_enum and namer.taken(literal.type):  # one scope for type and variable names
                    raise ModelError(f"parameter '{key}': the enumerated type {literal.type} would have the name "
                                     f"of an FB type, an instance or a variable of the program", element=element,
                                     key=(key,))
                text = literal.text
                literals[pin] = literal
            if not is_valid_identifier(pin) and not standard:
                raise ModelError(f"parameter '{key}' does not give a valid FB input name", element=element,
                                 key=(key,))
            if any(pin.upper() == bound.upper() for bound, _text, _key in bindings):
                raise ModelError(f"parameter '{key}' sets the input {pin} a second time", element=element,
                                 key=(key,))
            bindings.append((pin, text, key))
        _check_pin_uses(original, call, bindings, inst_requests[original], set(read_pins.get(original, {})))
        bindings = [(pin, text) for pin, text, _key in bindings]
        in_initialiser = [(p, v) for p, v in bindings
                          if p not in in_outs and (target.pointer_initialisers or p not in pointers)]
        initial = "(" + ", ".join(f"{p} := {v}" for p, v in in_initialiser) + ")" if in_initialiser else None
        outputs = (lib or {}).get("outputs")
        handshake = instance_handshake(original, spec)
        busy = None
        if handshake.busy is not None:
            try:
                busy = f"{inst_names[original]}.{pins.output(handshake.busy, 'busy')}"
            except ValueError as exc:
                raise ModelError(f"busy '{handshake.busy}': {exc}", element=element, key=("busy",)) from None
        holds = []
        if standard:
            for pin in dict.fromkeys(p for p, _r in inst_requests[original]):
                if pins.name(pin) in standard.held:
                    hold_count += 1
                    holds.append((pin, hold_count))
        instances.append(InstancePlan(
            name=inst_names[original], original=original, type=fb_type, initial=initial, bindings=bindings,
            pointers=pointers, in_outs=in_outs, requests=inst_requests[original], call=call,
            # a command FB (PLCopen) says it runs through busy, never through NSERVICES
            has_nservices=not standard and handshake.handshake != EXECUTE
            and (("NSERVICES" in outputs) if outputs is not None else True),
            external=lib is None and not standard, literals=literals, standard=standard, holds=holds,
            releases=list(read_pins.get(original, {}).values()) if standard else [],
            handshake=handshake.handshake, busy=busy))
    pin_plans, driven_pins = _pin_plans(net, instances, inst_names, pins_of, source_index)

    if in_out:
        _check_in_outs_passed(instances, bound_types)
        if not target.oop:  # a VAR_IN_OUT has one type and no derived one passes for it
            split_by_bound_type(instances, namer, target.identifier_limit,
                                taken=[lit.type for inst in instances for lit in inst.literals.values() if lit.is_enum])

    mtype, limit, guard = marking_type_for(net, bounds)

    phases = {"U": list(net.indices_of_kind(UNCONTROLLABLE)), "T": list(net.indices_of_kind(TIMED)),
              "C": list(net.indices_of_kind(CONTROLLABLE))}
    group_of = {}
    for phase, members in phases.items():
        for pos, t in enumerate(members):
            group_of[t] = (phase, pos // GROUP_SIZE + 1)
    timer_index = {t: k + 1 for k, t in enumerate(phases["T"])}

    # Re-evaluation lists: a firing that adds tokens to p may enable p's consumers;
    # rising transitions only ever react to their edge, so they are not consumers.
    consumers = [[] for _ in net.places]
    for t in range(n_t):
        tr = net.transitions[t]
        if tr.kind == UNCONTROLLABLE and tr.edge == RISING:
            continue
        for p, _w in net.pre_arcs[t]:
            consumers[p].append(t)
    on_rise: dict[int, list] = {}
    on_fall: dict[int, list] = {}
    for t, s in signal_source.items():
        on_rise.setdefault(s, []).append(t)  # rising: the event; level: may now fire
    for t, s in guard_source.items():
        on_rise.setdefault(s, []).append(t)
    # A switch going FALSE releases its monitor's arcs: the monitor's consumers may become
    # enabled. (Going TRUE only restricts. Rising transitions are evaluated at their edge.)
    for p, s in switch_source.items():
        if not is_switched(net, p):
            continue
        targets = on_fall.setdefault(s, [])
        seen = set(targets)
        for t in consumers[p]:
            if t not in seen:
                seen.add(t)
                targets.append(t)

    listeners: dict[int, list] = {}
    for t in phases["U"]:
        if net.transitions[t].edge == RISING:
            listeners.setdefault(signal_source[t], []).append(t)
    shared = [(s, ts) for s, ts in listeners.items() if len(ts) > 1]
    shared_events = {s: (k, ts) for k, (s, ts) in enumerate(shared, start=1)}

    return NetPlan(
        net=net, program=prog, place_names=[p.name for p in net.places], place_ids=place_ids,
        transition_ids=transition_ids, inputs=inputs, sources=sources, signal_source=signal_source,
        guard_source=guard_source, switch_source=switch_source, requests=requests,
        request_is_output=request_is_output, request_pins=request_pins, fault_index=fault_index,
        instances=instances, marking_type=mtype, marking_limit=limit, overflow_guard=guard, phases=phases,
        group_of=group_of, consumers=consumers, timer_index=timer_index, on_rise=on_rise, on_fall=on_fall,
        hold_count=hold_count, pins=pin_plans, pins_of=driven_pins, namer=namer,
        watch=watch_names(net, namer, scope_names, fault_index),
        pointers_in_body=not target.pointer_initialisers,
        pointer_type=target.pointer_type, scalar_timers=target.scalar_timers(), switched=frozenset(p for p in range(len(net.places)) if is_switched(net, p)),
        shared_events=shared_events, shared_event_of={t: s for s, (_k, ts) in shared_events.items() for t in ts})


def _pin_plans(net, instances, inst_names: dict, fb_pins: dict, source_index: dict) -> tuple[list, dict]:
    """The separated request pins, numbered, each on its InstancePlan too; and per driver its pins
    (``fb_pins``: instance -> its FbPins, for the pins as the target spells them)."""
    by_name = {inst.original: inst for inst in instances}
    plans, of_transition, held, now = [], {}, 0, 0
    for k, pin in enumerate(handshakes.request_pins(net), start=1):
        execute = pin.handshake == EXECUTE
        held += execute
        shared = not execute and len(pin.drivers) > 1
        now += shared
        plan = PinPlan(k, pin.name, inst_names[pin.instance], fb_pins[pin.instance].request(pin.pin, "a request"),
                       held if execute else None, pin.drivers,
                       tuple(source_index[signal] for signal in pin.releases), now if shared else None)
        plans.append(plan)
        by_name[pin.instance].pins.append(plan)
        for t in pin.drivers:
            of_transition.setdefault(t, []).append(plan)
    return plans, of_transition


def _check_in_outs_passed(instances, bound_types: dict) -> None:
    """IEC 61131-3 wants a VAR_IN_OUT at every call: an instance the program calls passes each
    VAR_IN_OUT of its FB type, so it binds every pin another instance of the type binds."""
    for inst in instances:
        if inst.call == "never":
            continue
        for (fb_type, pin), (other, value, key) in bound_types.items():
            if fb_type == inst.type.upper() and not any(p.upper() == pin for p in inst.in_outs):
                raise ModelError(f"{inst.type} has the VAR_IN_OUT {pin} ('{key}: {value}' of {other}), which "
                                 f"every call must pass, and the program calls {inst.original} (call: {inst.call}): "
                                 f"bind its {key} too, or give it call: never", element=f"instance '{inst.original}'")


def is_switched(net, p: int) -> bool:
    place = net.places[p]
    return place.kind == MONITOR and bool(place.switch)


__all__ = ["NetPlan", "WatchNames", "timer_name", "timer_names", "InstancePlan", "Source", "plan_net", "program_name", "marking_type_for", "is_switched",
           "GROUP_SIZE", "PROGRAM_INTERFACE", "PROGRAM_INTERNAL", "PROGRAM_RESERVED"]
