"""The scan of the coordination program, shared by both code styles.

One function builds the five steps of the scan contract (SEMANTICS.md) as
statements (:mod:`pn2plc.codegen.statements`; the target's printer writes them);
a *style* object says how to read the marking, test enabling, fire and flag a
transition (flat: a marking array and inline updates; oop: PN_PLACE and
PN_TRANSITION instances). Work per scan follows change: a transition is
evaluated only while its candidate flag is set, and flags are grouped
(``GROUP_SIZE`` per group, one flag per phase on top) so a quiescent scan tests
a handful of flags plus the change detection of the inputs.

Step 0 keeps that design: the first scan after a start sets the edge memories
from the current values (a flag the start re-initialises, ``PN_STARTED``), and
the control inputs ``RESET``, ``ACK`` and ``ENABLE`` are read by one change test.
A change that lifts a block on the requests (``ENABLE`` rising, ``ACK``
clearing the latches under ``on_fault: hold``, a ``RESET``) makes every
transition that is not a rising listener a candidate again, as at a start:
blocked requests consumed their flags without firing.
"""

from __future__ import annotations

import re

from pn2plc import iec
from pn2plc.codegen.plan import GROUP_SIZE, NetPlan
from pn2plc.codegen.printer import Lines
from pn2plc.codegen.standard_fbs import standard_call
from pn2plc.codegen.statements import Assign, Call, Comment, For, Here, If, Inline, if_
from pn2plc.model import HOLD, RISING, TIMED, UNCONTROLLABLE, format_duration

PHASE_NAMES = {"U": "uncontrollable", "T": "timed", "C": "controllable"}
TRUE = "TRUE"
FALSE = "FALSE"


def if_else(condition: str, body, orelse, negation: str | None = None, element=None):
    """``IF condition THEN body ELSE orelse END_IF;``, or, when ``body`` prints nothing (a firing
    that changes no marking and marks nothing), ``IF negation THEN orelse END_IF;``: no IF is
    written with an empty THEN (ed. 2 wants a statement there, and it reads badly). ``negation``
    is the condition's positive opposite where the style has one, else ``NOT (condition)``.
    The body's line tags (:class:`Here`) then go to the IF's line."""
    body = list(body)
    if any(not isinstance(statement, Here) for statement in body):
        return if_(condition, body, orelse, element=element)
    tags = tuple(element or ()) + tuple(tag for statement in body for tag in statement.element)
    return if_(negation or negated(condition), orelse, element=tags or None)


_OPERAND = re.compile(r"[A-Za-z_][A-Za-z0-9_.\[\]]*(\(\))?")


def negated(condition: str) -> str:
    """``NOT x`` for a variable or a method call, else ``NOT (condition)``."""
    return f"NOT {condition}" if _OPERAND.fullmatch(condition) else f"NOT ({condition})"


def fault_flag(plan: NetPlan, t: int) -> str:
    """The BOOL that pulses when the rising event of t finds it disabled: a member of ``Faults``."""
    return f"Faults.{plan.watch.faults[t]}"


def latched_flag(plan: NetPlan, t: int) -> str:
    """The BOOL that stays TRUE from t's fault until a rising edge of ACK: a member of ``FaultsLatched``."""
    return f"FaultsLatched.{plan.watch.faults[t]}"


def watched_sources(plan: NetPlan) -> list:
    """The sources whose changes mark candidates, each with an edge memory in PN_MEM."""
    return [s for s in range(len(plan.sources)) if plan.on_rise.get(s) or plan.on_fall.get(s)]


def running_condition(plan: NetPlan) -> str | None:
    """TRUE while a bound FB instance says a command or service runs (its busy output, NSERVICES > 0)
    or an execute request waits for its done or error; None when none can."""
    terms = [inst.running for inst in plan.instances if inst.running]
    terms += [pin.waiting for pin in plan.pins if pin.waiting]
    return " OR ".join(terms) or None


def permission(plan: NetPlan) -> str:
    """What a request needs besides its enabling: ENABLE, and under on_fault: hold no latched fault."""
    if plan.net.on_fault == HOLD and plan.can_fault:
        return "ENABLE AND NOT FAULT_ACTIVE"
    return "ENABLE"


def settle_memories(plan: NetPlan, mapping: dict) -> list:
    """Every edge memory takes its signal's current value: no edge in this scan (first scan, RESET)."""
    statements = [Assign(f"PN_MEM[{mapping['_mem'][s]}]", plan.sources[s].expr) for s in watched_sources(plan)]
    if plan.fault_index:
        statements.append(Assign("PN_MEM_ACK", "ACK"))
    return statements + [Assign("PN_MEM_RESET", "RESET"), Assign("PN_MEM_ENABLE", "ENABLE")]


def loop(n: int, body) -> list:
    """``FOR PN_K := 1 TO n DO body("PN_K") END_FOR;``, or ``body("1")`` when n is 1: matiec's iec2c
    compiles a FOR whose bounds are equal into a loop that never runs its body."""
    return body("1") if n == 1 else [For("PN_K", 1, n, body("PN_K"))]


def raise_all_flags(plan: NetPlan) -> list:
    """Every group and phase flag TRUE: each candidate flag is looked at in the next pass."""
    statements = []
    for name, size, _init in flag_declarations(plan):
        if size is None:
            statements.append(Assign(name, TRUE))
        else:
            statements += loop(size, lambda k, name=name: [Assign(f"{name}[{k}]", TRUE)])
    return statements


def reset_timers(plan: NetPlan, style) -> list:
    """Every on-delay timer of the net stopped: the next enabled scan starts it afresh."""
    if not plan.timer_index:
        return []
    if plan.scalar_timers:
        return [statement for k in plan.timer_index.values()
                for statement in (Call(style.timer(plan, k), [("IN", FALSE)]), Assign(f"PN_TIMING[{k}]", FALSE))]
    return loop(len(plan.timer_index), lambda k: [Call(style.timer(plan, k), [("IN", FALSE)]),
                                                  Assign(f"PN_TIMING[{k}]", FALSE)])


def start_statements(plan: NetPlan, style, mapping: dict) -> list:
    """Step 0: the first scan after a start (PN_STARTED is not retained, so every start clears it)."""
    return [Comment("0. first scan after a start (cold or warm): every edge memory takes its signal's value, "
                    "so a signal already TRUE is no event"),
            if_("NOT PN_STARTED", [Assign("PN_STARTED", TRUE), *style.load_marking(plan),
                                   *settle_memories(plan, mapping), *held_command_ends(plan, mapping)])]


def held_command_ends(plan: NetPlan, mapping: dict) -> list:
    """First scan: an execute command a warm start kept may have ended before the stop (a PLCopen FB
    holds Done TRUE while Execute is TRUE), so its done, error and aborted outputs count as FALSE before."""
    return [if_(pin.waiting, [Assign(f"PN_MEM[{mapping['_mem'][s]}]", FALSE) for s in pin.releases])
            for pin in plan.pins if pin.waiting]


def reset_statements(plan: NetPlan, style, mapping: dict) -> list:
    """RESET taken: the coordination re-initialised as a cold start does."""
    statements = []
    if plan.net.places:
        statements.append(Assign("Marking", "PN_M0"))
        statements += style.load_marking(plan)
    if plan.fault_index:
        statements += [Assign("FaultsLatched", "PN_NO_FAULTS"), Assign("FAULT_ACTIVE", FALSE)]
    statements += [Assign("FAULT_COUNT", "0"), Assign("OVERFLOW", FALSE)]
    statements += [Assign(pin.waiting, FALSE) for pin in plan.pins if pin.waiting]  # falls at this scan's call
    # a standard FB's held pin (a TON's IN) drops, so the timer a request of the old marking started stops
    statements += [Assign(f"PN_HOLD[{k}]", FALSE) for inst in plan.instances for _pin, k in inst.holds]
    statements += reset_timers(plan, style)
    statements += settle_memories(plan, mapping)
    return statements + style.rearm(plan)


def control_statements(plan: NetPlan, style, mapping: dict, reset_while_running: bool) -> list:
    """Step 0: RESET (refused while a service runs), ACK, and ENABLE rising, behind one change test."""
    reset = reset_statements(plan, style, mapping)
    running = None if reset_while_running else running_condition(plan)
    if running is not None:
        reset = [if_(running, [Assign("RESET_REFUSED", TRUE), Assign("PN_PULSED", TRUE)], orelse=reset)]
    branches = [("RESET", [Assign("PN_MEM_RESET", "RESET"), if_("RESET", reset)])]
    if plan.fault_index:
        cleared = [Assign("FaultsLatched", "PN_NO_FAULTS"), Assign("FAULT_ACTIVE", FALSE)]
        if permission(plan) != "ENABLE":  # hold: the blocked requests are candidates again
            cleared += style.rearm(plan)
        branches.append(("ACK", [Assign("PN_MEM_ACK", "ACK"), if_("ACK AND FAULT_ACTIVE", cleared)]))
    branches.append(("ENABLE", [Assign("PN_MEM_ENABLE", "ENABLE"), if_("ENABLE", style.rearm(plan))]))
    changed = [f"({name} <> PN_MEM_{name})" for name, _body in branches]
    return [Comment("0. control inputs: RESET re-initialises the coordination"
                    + (" unless a service is running (RESET_REFUSED)" if running else "")
                    + ", ACK clears the latched faults, ENABLE rising makes the requests candidates again"),
            if_(" OR ".join(changed), [if_(f"{name} <> PN_MEM_{name}", body) for name, body in branches])]


def fault_statements(plan: NetPlan, listeners) -> list:
    """An event no listener took: the FAULT pulse and latch of each listener, counted once."""
    statements = [Assign(fault_flag(plan, t), TRUE, element=(("fault", t),)) for t in listeners]
    statements += [Assign(latched_flag(plan, t), TRUE) for t in listeners]
    return statements + [Assign("FAULT_ACTIVE", TRUE), Assign("FAULT_COUNT", "FAULT_COUNT + 1"),
                         Assign("PN_PULSED", TRUE)]


def group_flag(phase: str, group: int) -> str:
    return f"PN_CG_{phase}[{group}]"


def any_flag(phase: str) -> str:
    return f"PN_ANY_{phase}"


def line_recorder(plan: NetPlan, mapping: dict):
    """record((kind, key), line): the printer's line of a tagged statement, into the mapping."""
    net = plan.net
    # By index: the line records, looked up once (no hashing of names per firing).
    transition_lines = [mapping["transitions"][t.name]["lines"] for t in net.transitions]
    place_lines = [mapping["places"][p.name]["lines"] for p in net.places]
    instances = mapping["instances"]

    def record(tag, line):
        kind, key = tag
        if kind == "place":
            place_lines[key].append(line)
        elif kind == "instance":
            instances[key]["line"] = line
        else:  # evaluate | fire | fault
            transition_lines[key][kind] = line
    return record


def scan_statements(plan: NetPlan, style, mapping: dict, reset_while_running: bool = False):
    """The body of the coordination program after the style's own preamble, as statements."""
    def fired(t: int, extra=()):
        """Fire t, then the statements that follow a successful firing."""
        return style.fire(plan, t, list(extra) + style.after_fire(plan, t))

    # --- 0. start of the scan: first scan, pulses of the previous scan, control inputs --
    yield from start_statements(plan, style, mapping)
    yield Comment("0. Faults and RESET_REFUSED are TRUE for one scan only")
    yield if_("PN_PULSED", [Assign("PN_PULSED", FALSE), Assign("RESET_REFUSED", FALSE)]
              + ([Assign("Faults", "PN_NO_FAULTS")] if plan.fault_index else []))
    yield from control_statements(plan, style, mapping, reset_while_running)

    # --- 1. events: change detection of every BOOL the net reads -----------------
    watched = watched_sources(plan)
    if watched:
        yield Comment("1. events: a changed signal, guard or switch marks the transitions it may fire")
    for start in range(0, len(watched), GROUP_SIZE):
        chunk = watched[start:start + GROUP_SIZE]
        cond = " OR ".join(f"({plan.sources[s].expr} <> PN_MEM[{mapping['_mem'][s]}])" for s in chunk)
        yield if_(cond, list(_event_changes(plan, style, mapping, chunk)))

    # --- 2..4. the three phases ----------------------------------------------------
    headings = {"U": "2. uncontrollable phase: triggered and enabled fires; a rising edge that "
                     "finds the transition disabled is a FAULT",
                "T": "3. timed phase: on-delay timer per transition, IN := enabled",
                "C": "4. controllable phase: one pass in priority order; a firing pulses its request"}
    for phase in ("U", "T", "C"):
        groups = plan.groups(phase)
        if not groups:
            continue
        yield Comment(headings[phase])
        yield if_(any_flag(phase), _phase(plan, style, phase, groups, fired))

    # --- 5. event-based FB calls ------------------------------------------------------
    calls = [i for i in plan.instances if i.call != "never"]
    if calls:
        yield Comment("5. FB calls: a service FB runs when a request pin is TRUE, in the call after (the pin FALSE, "
                      "so the next request is an edge of its own) and while a service is running")
    for inst in calls:
        tag = (("instance", inst.original),)
        if inst.standard is not None:
            yield from standard_call(inst, tag)
            continue
        yield from service_call(plan, style, inst, tag)


def pin_value(plan: NetPlan, pin) -> str:
    """What the FB gets on a request pin in this scan: the pulse of its drivers' requests, or the
    execute command held until its done, error or aborted."""
    return pin.waiting or pin.requested or plan.requests[pin.drivers[0]]


def service_call(plan: NetPlan, style, inst, tag):
    """Phase 5 for a service FB: each request pin takes its value (its drivers may fire again once it
    has been FALSE at a call), then the call; event-based, it runs while a pin is or was just TRUE
    or the FB says a command runs."""
    update = []
    for pin in inst.pins:
        falls = f"{pin.last} AND NOT {pin.waiting}" if pin.waiting else pin.last
        update += [if_(falls, style.mark(plan, pin.drivers)), Assign(pin.last, pin_value(plan, pin))]
        update += [Assign(pin.requested, FALSE)] if pin.requested else []
    # a VAR_IN_OUT (an in_out binding) is passed at every call, as IEC 61131-3 requires
    call = Call(inst.name, [(pin.pin, pin.last) for pin in inst.pins] + list(inst.in_outs.items()), element=tag)
    if inst.call == "always" or not inst.requests:
        yield from update
        yield call
        return
    terms = [term for pin in inst.pins for term in (pin_value(plan, pin), pin.last)]
    if inst.running:
        terms.append(inst.running)
    yield if_(" OR ".join(dict.fromkeys(terms)), [*update, call])


def pin_free(plan: NetPlan, t: int) -> list:
    """The tests that each request pin of t is free: FALSE at the FB's last call, and not requested
    in this scan already (by an earlier driver, or an execute command)."""
    tests = []
    for pin in plan.pins_of.get(t, ()):
        tests.append(f"NOT ({pin.last} OR {pin.taken})" if pin.taken else f"NOT {pin.last}")
    return tests


def pin_claims(plan: NetPlan, t: int) -> list:
    """What a firing of t sets besides its request: its execute commands, and the pins it shares."""
    return [Assign(pin.taken, TRUE) for pin in plan.pins_of.get(t, ()) if pin.taken]


def _event_changes(plan: NetPlan, style, mapping: dict, chunk):
    for s in chunk:
        src = plan.sources[s]
        mem = f"PN_MEM[{mapping['_mem'][s]}]"
        body = [Assign(mem, src.expr)]
        rise, fall = plan.on_rise.get(s), plan.on_fall.get(s)  # the transitions an edge may fire or release
        if rise:
            ended = [Assign(pin.waiting, FALSE) for pin in plan.ends_of_source.get(s, ())]
            body.append(if_(src.expr, ended + style.mark(plan, rise)))
        if fall:
            body.append(if_(f"NOT {src.expr}", style.mark(plan, fall)))
        yield if_(f"{src.expr} <> {mem}", body)


def _phase(plan: NetPlan, style, phase: str, groups, fired):
    yield Assign(any_flag(phase), FALSE)
    for g, members in enumerate(groups, start=1):
        yield if_(group_flag(phase, g), _group(plan, style, phase, g, members, fired))


def _group(plan: NetPlan, style, phase: str, g: int, members, fired):
    yield Assign(group_flag(phase, g), FALSE)
    for t in members:
        yield Comment(plan.arcs_comment(t))
        yield transition_statement(plan, style, t, phase, g, fired)


def transition_statement(plan: NetPlan, style, t: int, phase: str, g: int, fired):
    """Evaluate one candidate transition of its phase (tagged evaluate, fire, fault)."""
    tr = plan.net.transitions[t]
    cand = style.candidate(plan, t)
    evaluate = (("evaluate", t),)
    if tr.kind == TIMED:
        k = plan.timer_index[t]
        pt = format_duration(tr.delay_ms)
        timer = style.timer(plan, k)
        timing = f"PN_TIMING[{k}]"
        return if_(f"{cand} OR {timing}", [
            Assign(cand, FALSE),
            Assign(timing, style.enabled(plan, t)),
            Call(timer, [("IN", timing), ("PT", pt)]),
            if_(f"{timer}.Q", [Call(timer, [("IN", FALSE), ("PT", pt)]), Assign(timing, FALSE), *fired(t)]),
            # still running: evaluate again next scan
            if_(timing, [Inline([Assign(group_flag(phase, g), TRUE), Assign(any_flag(phase), TRUE)])]),
        ], element=evaluate)
    if tr.kind == UNCONTROLLABLE and tr.edge == RISING and t in plan.shared_event_of:
        # one edge, one event: the first enabled listener takes it; the last one clears the
        # taken flag, or faults all listeners when none took it
        k, listeners = plan.shared_events[plan.shared_event_of[t]]
        taken = f"PN_TAKEN[{k}]"
        if t != listeners[-1]:
            body = [if_(f"NOT {taken} AND {style.enabled(plan, t)}", [Assign(taken, TRUE), *fired(t)])]
        else:
            firing = list(fired(t))
            if any(not isinstance(statement, Here) for statement in firing):
                body = [If(((taken, [Assign(taken, FALSE)]), (style.enabled(plan, t), firing)),
                           fault_statements(plan, listeners))]
            else:  # a firing that prints nothing: no ELSIF with an empty THEN
                tags = tuple(tag for statement in firing for tag in statement.element)
                body = [If(((taken, [Assign(taken, FALSE)]), (style.disabled(plan, t), fault_statements(plan, listeners))),
                           element=tags or None)]
    elif tr.kind == UNCONTROLLABLE and tr.edge == RISING:
        body = [if_else(style.enabled(plan, t), fired(t), fault_statements(plan, [t]),
                        negation=style.disabled(plan, t))]
    elif tr.kind == UNCONTROLLABLE:  # level
        sig = plan.sources[plan.signal_source[t]].expr
        body = [if_(f"{sig} AND {style.enabled(plan, t)}", fired(t))]
    else:  # controllable
        req = plan.requests[t]
        cond = style.enabled(plan, t)
        if t in plan.guard_source:
            cond = f"{plan.sources[plan.guard_source[t]].expr} AND {cond}"
        cond = " AND ".join([permission(plan), *pin_free(plan, t), cond])
        body = [Assign(req, FALSE), if_(cond, fired(t, extra=[Assign(req, TRUE), *pin_claims(plan, t)]))]
    return if_(cand, [Assign(cand, FALSE), *body], element=evaluate)


def pointer_bindings(plan: NetPlan, instances) -> list:
    """Pointer bindings as assignments at the top of every scan: the same value each
    time, so an online change that moves an instance cannot leave a pointer stale
    (an initialiser runs only once)."""
    statements = [Assign(f"{inst.name}.{pin}", value) for inst in instances for pin, value in inst.bindings
                  if pin in inst.pointers]
    if not statements:
        return []
    why = "portable compilers lack reference initialisers" if plan.pointers_in_body else \
        "an online change may move an instance"
    return [Comment(f"pointer bindings of the FB instances, every scan ({why})"), *statements]


def timer_element(k: int) -> str:
    return f"PN_TMR[{k}]"


def timer_array(plan: NetPlan) -> list:
    """One on-delay timer per timed transition, as an ARRAY OF TON."""
    return [iec.Variable("PN_TMR", iec.Array(((1, len(plan.timer_index)),), iec.Derived("TON")), None,
                         "one on-delay timer per timed transition")]


def flag_declarations(plan: NetPlan) -> list:
    """(name, size, initial) of the candidate machinery shared by both styles."""
    out = []
    for phase in ("U", "T", "C"):
        n = len(plan.groups(phase))
        if n:
            out.append((any_flag(phase), None, "TRUE"))
            out.append((f"PN_CG_{phase}", n, f"[{n}(TRUE)]" if n > 1 else "[TRUE]"))
    return out


def run_length(values) -> str:
    """``[1, 3(0), 2]``: IEC array initialiser with repetition factors."""
    items = []
    values = list(values)
    i = 0
    while i < len(values):
        j = i
        while j < len(values) and values[j] == values[i]:
            j += 1
        n = j - i
        items.append(f"{n}({values[i]})" if n > 1 else str(values[i]))
        i = j
    return "[" + ", ".join(items) + "]"


def mark_statements(plan: NetPlan, targets, flag) -> list:
    """Statements that set the candidate flags of ``targets`` plus their group and phase flags,
    on one line: the bookkeeping of a firing or an event does not take a line per flag."""
    statements = []
    groups, phases = [], []
    for t in dict.fromkeys(targets):
        statements.append(Assign(flag(t), TRUE))
        phase, g = plan.group_of[t]
        if (phase, g) not in groups:
            groups.append((phase, g))
        if phase not in phases:
            phases.append(phase)
    statements += [Assign(group_flag(p, g), TRUE) for p, g in groups]
    statements += [Assign(any_flag(p), TRUE) for p in phases]
    return [Inline(statements)] if len(statements) > 1 else statements


__all__ = ["Lines", "if_else", "negated", "fault_flag", "latched_flag", "permission", "raise_all_flags", "loop",
           "running_condition", "watched_sources", "scan_statements", "line_recorder", "pointer_bindings", "timer_array", "timer_element",
           "flag_declarations", "run_length", "mark_statements", "PHASE_NAMES"]
