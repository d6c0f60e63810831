"""The coordination program ``<NET>_COORDINATION``: interface + scan body, and
the mapping from net elements to its variables and body lines."""

from __future__ import annotations

from pn2plc import iec
from pn2plc.codegen.names import comment_text
from pn2plc.codegen.plan import NetPlan
from pn2plc.codegen.printer import Lines, StPrinter
from pn2plc.codegen.scan import fault_flag, line_recorder, pointer_bindings, scan_statements
from pn2plc.model import MONITOR, RISING

BOOL = iec.Elementary("BOOL")

# What a warm start keeps, by --retain (SEMANTICS.md, starts and restarts): the marking and the
# bound FB instances (a service FB that forgot its running service would lose or double a batch),
# and with "all" the latched faults and the fault count.
RETAIN_CHOICES = ("none", "markings", "all")
DEFAULT_RETAIN = "markings"


def _mapping_skeleton(plan: NetPlan, style) -> dict:
    net = plan.net
    places = {}
    for i, p in enumerate(net.places):
        entry = {"index": i + 1, "marking": style.place_path(plan, i), "kind": p.kind, "lines": []}
        if p.switch:
            entry["switch"] = plan.sources[plan.switch_source[i]].expr
        places[p.name] = entry
    transitions = {}
    for i, t in enumerate(net.resolved_transitions):
        entry = {"index": i + 1, "kind": t.kind, "priority": t.priority, "candidate": style.candidate(plan, i),
                 "lines": {}}
        if t.kind == "controllable":
            entry["request"] = plan.requests[i]
            entry["request_is_output"] = plan.request_is_output[i]
            entry["drives"] = [f"{inst}.{pin}" for inst, pin in plan.request_pins[i]]
            if i in plan.guard_source:
                src = plan.sources[plan.guard_source[i]]
                entry["guard"] = {"origin": src.origin, "path": src.expr}
        elif t.kind == "uncontrollable":
            src = plan.sources[plan.signal_source[i]]
            entry["edge"] = t.edge
            entry["fault"] = fault_flag(plan, i)
            entry["signal"] = {"origin": src.origin, "path": src.expr}
        else:
            entry["delay_ms"] = t.delay_ms
            entry["timer"] = style.timer(plan, plan.timer_index[i])
        transitions[t.name] = entry
    instances = {i.original: {"name": i.name, "type": i.type, "external": i.external, "call": i.call,
                              **({"nservices": f"{i.name}.NSERVICES"} if i.reports_services else {}),
                              **({"busy": i.busy} if i.busy and i.call != "never" else {}),
                              **({"handshake": i.handshake} if i.standard is None else {}),
                              "line": None} for i in plan.instances}
    # the separated request pins (SEMANTICS.md, request handshakes)
    pins = {pin.original: {"instance": pin.instance, "pin": pin.pin, "last": pin.last,
                           **({"waiting": pin.waiting} if pin.waiting else {}),
                           "drivers": [net.transitions[t].name for t in pin.drivers],
                           "releases": [plan.sources[s].expr for s in pin.releases]} for pin in plan.pins}
    watched = [s for s in range(len(plan.sources)) if plan.on_rise.get(s) or plan.on_fall.get(s)]
    return {"places": places, "transitions": transitions, "instances": instances, "pins": pins,
            "_mem": {s: k + 1 for k, s in enumerate(watched)}}


def watch_types(plan: NetPlan) -> tuple:
    """The STRUCTs of the ``Marking`` and ``Faults`` outputs (none for a net without places or
    without uncontrollable transitions: IEC has no empty STRUCT)."""
    net, watch = plan.net, plan.watch
    types = []
    if net.places:
        mtype = iec.Elementary(plan.marking_type)
        members = tuple(iec.Variable(member, mtype, str(p.marking) if p.marking else None,
                                     _member_comment(p.name, member, f"monitor of {p.constraint}"
                                                     if p.kind == MONITOR else None))
                        for p, member in zip(net.places, watch.places))
        types.append(iec.StructType(watch.marking_type, members,
                                    f"marking of each place of {comment_text(net.name)}, by name"))
    if plan.fault_index:
        members = []
        for t, member in watch.faults.items():
            tr = net.transitions[t]
            note = None if tr.edge == RISING else "a level event: never TRUE"
            members.append(iec.Variable(member, BOOL, None, _member_comment(tr.name, member, note)))
        types.append(iec.StructType(watch.faults_type, tuple(members),
                                    "one flag per uncontrollable transition: TRUE for one scan when its "
                                    "rising event found it disabled"))
    return tuple(types)


def _member_comment(name: str, member: str, note: str | None) -> str | None:
    parts = [name] if name != member else []
    parts += [note] if note else []
    return comment_text(": ".join(parts)) if parts else None


def declaration_order(instances) -> list:
    """Instances in net order, except that an instance is declared after the
    instances its pointer bindings name (some compilers resolve initialisers in
    declaration order). Instances that point at each other (a cycle) keep the
    net order among themselves, after everything the cycle points at."""
    import networkx as nx

    position = {inst.name: k for k, inst in enumerate(instances)}
    graph = nx.DiGraph()
    graph.add_nodes_from(position)
    graph.add_edges_from((target, inst.name) for inst in instances for target in inst.pointers.values()
                         if target in position)
    cycles = nx.condensation(graph)
    first = {c: min(position[n] for n in cycles.nodes[c]["members"]) for c in cycles}
    order = nx.lexicographical_topological_sort(cycles, key=first.__getitem__)
    by_cycle = {c: sorted(cycles.nodes[c]["members"], key=position.__getitem__) for c in cycles}
    named = {inst.name: inst for inst in instances}
    return [named[name] for c in order for name in by_cycle[c]]


def build_program(plan: NetPlan, style, header: str, printer=StPrinter, retain: str = DEFAULT_RETAIN,
                  reset_while_running: bool = False) -> tuple[iec.Pou, dict]:
    """The coordination POU and its mapping (line numbers are body lines, 1-based, as
    ``printer``, the target's, prints the statements). ``retain``: what a warm start keeps
    (none | markings | all); ``reset_while_running``: RESET is taken while a service runs."""
    net = plan.net
    mapping = _mapping_skeleton(plan, style)
    out = Lines()
    print_statements = printer(out, line_recorder(plan, mapping)).print
    print_statements(pointer_bindings(plan, declaration_order(plan.instances)))
    print_statements(style.preamble(plan))
    print_statements(scan_statements(plan, style, mapping, reset_while_running))
    body = out.text()

    keeps_marking, keeps_faults = retain in ("markings", "all"), retain == "all"
    inputs = [iec.Variable("ENABLE", BOOL, "TRUE", "FALSE: no request fires (TRUE when not connected)"),
              iec.Variable("RESET", BOOL, None, "rising edge: the coordination starts again from the initial marking"),
              iec.Variable("ACK", BOOL, None, "rising edge: clears the latched faults")]
    inputs += [iec.Variable(name, BOOL, None, comment_text(original) if original != name else None)
               for name, original in plan.inputs]
    svars = style.variables(plan)
    kept, outputs = [], []  # the outputs a warm start keeps, and the others
    if net.places:
        (kept if keeps_marking else outputs).append(
            iec.Variable("Marking", iec.Derived(plan.watch.marking_type), None, "the marking, one member per place"))
    n_u = len(plan.fault_index)
    if n_u:
        (kept if keeps_faults else outputs).append(
            iec.Variable("FaultsLatched", iec.Derived(plan.watch.faults_type), None,
                         "TRUE from a fault until a rising edge of ACK"))
    (kept if keeps_faults else outputs).append(iec.Variable("FAULT_ACTIVE", BOOL, None, "some fault is latched"))
    (kept if keeps_faults else outputs).append(
        iec.Variable("FAULT_COUNT", iec.Elementary("UDINT"), None, "faults since the last cold start or RESET"))
    outputs += svars.get("VAR_OUTPUT", [])
    local, bound = [], []  # standard FBs restart, as the net's own timers do; the bound FBs are kept
    for inst in declaration_order(plan.instances):
        (local if inst.standard is not None or not keeps_marking else bound).append(
            iec.Variable(inst.name, iec.Derived(inst.type), inst.initial,
                         comment_text(inst.original) if inst.original != inst.name else None))
    if plan.pins:  # kept with the bound FBs: an FB kept by a warm start remembers what it was given
        (bound if keeps_marking else local).append(
            iec.Variable("PN_REQ_LAST", iec.Array(((1, len(plan.pins)),), BOOL), None,
                         "each request pin's value at the FB's last call: TRUE holds its next request back"))
    shared = [pin for pin in plan.pins if pin.requested]
    if shared:
        local.append(iec.Variable("PN_REQ_NOW", iec.Array(((1, len(shared)),), BOOL), None,
                                  "a pin of several requests: one of them fired in this scan"))
    waiting = [pin for pin in plan.pins if pin.waiting]
    if waiting:
        (bound if keeps_marking else local).append(
            iec.Variable("PN_EXECUTE", iec.Array(((1, len(waiting)),), BOOL), None,
                         "handshake execute: the command is held until the FB's done or error rises"))
    for t, name in plan.requests.items():
        comment = comment_text(f"request of {net.transitions[t].name}")
        (outputs if plan.request_is_output[t] else local).append(iec.Variable(name, BOOL, None, comment))
    if n_u:
        outputs.append(iec.Variable("Faults", iec.Derived(plan.watch.faults_type), None,
                                    "TRUE for one scan: a rising event found its transition disabled"))
    outputs.append(iec.Variable("RESET_REFUSED", BOOL, None, "TRUE for one scan: RESET came while a service ran"))
    outputs.append(iec.Variable("OVERFLOW", BOOL, None, "latched: a firing was refused, a marking would overflow"))
    local.append(iec.Variable("PN_STARTED", BOOL, None, "FALSE in the first scan after a start (not retained)"))
    local.append(iec.Variable("PN_PULSED", BOOL, None, "a one-scan output is TRUE: end it in the next scan"))
    local.append(iec.Variable("PN_MEM_RESET", BOOL, None, "value of RESET in the previous scan"))
    if n_u:
        local.append(iec.Variable("PN_MEM_ACK", BOOL, None, "value of ACK in the previous scan"))
    local.append(iec.Variable("PN_MEM_ENABLE", BOOL, "TRUE", "value of ENABLE in the previous scan"))
    if net.places:
        local.append(iec.Variable("PN_M0", iec.Derived(plan.watch.marking_type), None,
                                  "the initial marking (its members' initial values): what RESET restores"))
    if plan.shared_events:
        local.append(iec.Variable("PN_TAKEN", iec.Array(((1, len(plan.shared_events)),), BOOL), None,
                                  "a signal heard by several rising transitions: its edge was taken in this scan"))
    local.extend(svars.get("VAR", []))
    n_mem = len(mapping["_mem"])
    if n_mem:
        local.append(iec.Variable("PN_MEM", iec.Array(((1, n_mem),), BOOL), None,
                                  "value of each watched input in the previous scan"))
    n_timed = len(plan.timer_index)
    if n_timed:
        local.extend(style.timer_variables(plan))
        local.append(iec.Variable("PN_TIMING", iec.Array(((1, n_timed),), BOOL), None, "timer running"))
    if plan.hold_count:
        local.append(iec.Variable("PN_HOLD", iec.Array(((1, plan.hold_count),), BOOL), None,
                                  "request pins of standard FBs held until the output the net reads"))
    if n_u:
        local.append(iec.Variable("PN_NO_FAULTS", iec.Derived(plan.watch.faults_type), None,
                                  "all FALSE: ends the pulses of Faults, and clears the latches, in one assignment"))
    local.append(iec.Variable("PN_K", iec.Elementary("DINT")))
    lists = [iec.VarList("VAR_INPUT", tuple(inputs))]
    if kept:
        lists.append(iec.VarList("VAR_OUTPUT", tuple(kept), retain=True))
    lists.append(iec.VarList("VAR_OUTPUT", tuple(outputs)))
    lists.append(iec.VarList("VAR", tuple(local)))
    if bound:
        lists.append(iec.VarList("VAR", tuple(bound), retain=True))
    for kind, variables in svars.items():
        if kind not in ("VAR_OUTPUT", "VAR") and variables:
            lists.append(iec.VarList(kind.split(" ")[0], tuple(variables), constant=kind.endswith("CONSTANT")))
    pou = iec.Pou(plan.program, "program", tuple(lists), iec.StBody(body), comment=header)
    mapping.pop("_mem")
    return pou, mapping
