"""The scan of the coordination program, shared by both code styles.

One function builds the five steps of the scan contract (SEMANTICS.md) as
statements (:mod:`pn2plc.codegen.statements`; the target's printer writes them);
a *style* object says how to read the marking, test enabling, fire and flag a
transition (flat: a marking array and inline updates; oop: PN_PLACE and
PN_TRANSITION instances). Work per scan follows change: a transition is
evaluated only while its candidate flag is set, and flags are grouped
(``GROUP_SIZE`` per group, one flag per phase on top) so a quiescent scan tests
a handful of flags plus the change detection of the inputs.
"""

from __future__ import annotations

import re

from pn2plc import iec
from pn2plc.codegen.plan import GROUP_SIZE, NetPlan
from pn2plc.codegen.printer import Lines
from pn2plc.codegen.standard_fbs import standard_call
from pn2plc.codegen.statements import Assign, Call, Comment, For, Here, Inline, if_
from pn2plc.model import RISING, TIMED, UNCONTROLLABLE, format_duration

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


def scan_statements(plan: NetPlan, style, mapping: dict):
    """The body of the coordination program after the style's own preamble, as statements."""
    net = plan.net

    def fired(t: int, extra=()):
        """Fire t, then the statements that follow a successful firing."""
        return style.fire(plan, t, list(extra) + style.after_fire(plan, t))

    # --- 0. pulses of the previous scan ----------------------------------------
    if plan.fault_index:
        yield Comment("0. Faults are TRUE for one scan only")
        yield if_("PN_FAULT_PENDING", [Assign("PN_FAULT_PENDING", FALSE), Assign("Faults", "PN_NO_FAULTS")])

    # --- 1. events: change detection of every BOOL the net reads -----------------
    watched = [s for s in range(len(plan.sources)) if plan.on_rise.get(s) or plan.on_fall.get(s)]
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
        yield Comment("5. FB calls: a service FB runs when one of its requests is TRUE or a service is running")
    for inst in calls:
        tag = (("instance", inst.original),)
        if inst.standard is not None:
            yield from standard_call(inst, tag)
            continue
        pins: dict[str, list] = {}
        for pin, req in inst.requests:
            pins.setdefault(pin, []).append(req)
        # a VAR_IN_OUT (an in_out binding) is passed at every call, as IEC 61131-3 requires
        call = Call(inst.name, [(pin, " OR ".join(reqs)) for pin, reqs in pins.items()] + list(inst.in_outs.items()),
                    element=tag)
        if inst.call == "always" or not inst.requests:
            yield call
            continue
        terms = list(dict.fromkeys(r for _p, r in inst.requests))
        if inst.has_nservices:
            terms.append(f"({inst.name}.NSERVICES > 0)")
        yield if_(" OR ".join(terms), [call])


def _event_changes(plan: NetPlan, style, mapping: dict, chunk):
    for s in chunk:
        src = plan.sources[s]
        mem = f"PN_MEM[{mapping['_mem'][s]}]"
        body = [Assign(mem, src.expr)]
        for condition, targets in ((src.expr, plan.on_rise.get(s)), (f"NOT {src.expr}", plan.on_fall.get(s))):
            if targets:  # the transitions this edge may fire or release
                body.append(if_(condition, style.mark(plan, targets)))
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
    if tr.kind == UNCONTROLLABLE and tr.edge == RISING:
        body = [if_else(style.enabled(plan, t), fired(t), [
            Assign(fault_flag(plan, t), TRUE, element=(("fault", t),)),
            Assign("FAULT_COUNT", "FAULT_COUNT + 1"),
            Assign("PN_FAULT_PENDING", TRUE)], negation=style.disabled(plan, t))]
    elif tr.kind == UNCONTROLLABLE:  # level
        sig = plan.sources[plan.signal_source[t]].expr
        body = [if_(f"{sig} AND {style.enabled(plan, t)}", fired(t))]
    else:  # controllable
        req = plan.requests[t]
        cond = style.enabled(plan, t)
        if t in plan.guard_source:
            cond = f"{plan.sources[plan.guard_source[t]].expr} AND {cond}"
        body = [Assign(req, FALSE), if_(cond, fired(t, extra=[Assign(req, TRUE)]))]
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


__all__ = ["Lines", "if_else", "negated", "fault_flag", "scan_statements", "line_recorder", "pointer_bindings", "timer_array", "timer_element",
           "flag_declarations", "run_length", "mark_statements", "PHASE_NAMES"]
