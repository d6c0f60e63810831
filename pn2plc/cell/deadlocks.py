"""Deadlocks of a cell, explained for people who do not read nets (section 4.2).

For each reachable dead marking of the unfolded net: every task instance with
its phase, what it holds and what it waits for (the events of its phase that
cannot occur, and for each the resource instances it needs with their states
and holders), every resource instance with its states and holder, the circular
wait among tasks if there is one, and the shortest sequence of events that
leads there. A dead marking in which every task instance sits in a phase
without outgoing rows is a termination, not a deadlock, and is listed apart.

Partial deadlocks are reported too: in a reachable marking m, a set of task
instances is deadlocked when none of their transitions can fire in any marking
reachable from m while they are in a non-final phase (a phase with outgoing
rows), even if the rest of the cell goes on. They are found on the complete
reachability graph: a task instance in a non-final phase none of whose
transitions fires inside a terminal strongly connected component is blocked
forever (:func:`pn2plc.supervisor.liveness.blocked_forever`); the marking
explained is the component's first in breadth-first order, so the sequence is
a shortest one into it. A dead marking is the total case.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pn2plc.analysis.budget import BudgetExceeded, MemoryBudget
from pn2plc.analysis.reachability import explore
from pn2plc.cell.build import BuiltCell
from pn2plc.cell.merge import COMPLETION, REQUEST
from pn2plc.supervisor.liveness import blocked_forever


@dataclass
class TaskView:
    task: str
    instance: str
    phase: str
    holds: dict  # resource -> [instances]
    waits: list  # [{"event", "condition", "needs": [{"resource", "count", "role", "candidates": [...]}]}]

    @property
    def label(self) -> str:
        return f"{self.task}.{self.instance}"


@dataclass
class ResourceView:
    resource: str
    instance: str
    states: list
    held_by: str | None


@dataclass
class Deadlock:
    state: int
    tasks: list
    resources: list
    involved: list  # labels of task and resource instances involved
    blocked_events: list
    circular_wait: list
    sequence: list  # every event, in cell terms
    service_events: list  # the task-synchronised ones only
    partial: bool = False  # other task instances go on forever: only ``tasks`` are blocked

    def to_dict(self) -> dict:
        return {"kind": "partial" if self.partial else "total", "tasks": [t.__dict__ | {"label": t.label} for t in self.tasks],
                "resources": [r.__dict__ for r in self.resources], "involved": self.involved,
                "events_that_cannot_occur": self.blocked_events, "circular_wait": self.circular_wait,
                "sequence": self.sequence, "service_events": self.service_events}


@dataclass
class DeadlockReport:
    cell: str
    states: int
    complete: bool
    reason: str | None
    deadlocks: list = field(default_factory=list)
    terminations: int = 0

    def to_dict(self) -> dict:
        return {"cell": self.cell, "states": self.states, "complete": self.complete, "reason": self.reason,
                "deadlock_free": (not self.deadlocks) if self.complete else (False if self.deadlocks else None),
                "deadlocks": [d.to_dict() for d in self.deadlocks], "terminations": self.terminations}

    def render(self) -> str:
        lines = [f"cell {self.cell}: {self.states} reachable states"
                 + ("" if self.complete else f" (incomplete: {self.reason})")]
        if self.terminations:
            lines.append(f"{self.terminations} terminal state(s) where every task has finished (not deadlocks)")
        if not self.deadlocks:
            lines.append("no reachable deadlock" if self.complete
                         else "no deadlock among the states explored; the search did not finish")
            return "\n".join(lines) + "\n"
        lines.append(f"{len(self.deadlocks)} reachable deadlock(s)")
        for number, d in enumerate(self.deadlocks, 1):
            lines.append(f"deadlock {number}{' (partial: the rest of the cell goes on)' if d.partial else ''}: "
                         f"{', '.join(d.involved)}")
            for t in d.tasks:
                holds = "; ".join(f"{r} {', '.join(i)}" for r, i in t.holds.items()) or "nothing"
                lines.append(f"  task {t.label} is blocked in phase '{t.phase}', holding {holds}")
                for wait in t.waits:
                    lines.append(f"    waits for '{wait['event']}'" + "".join(
                        f"; needs {need['count']} {need['resource']}: " + ", ".join(
                            f"{c['instance']} is {'/'.join(c['states'])}"
                            + (f" (held by {c['held_by']})" if c["held_by"] else "") for c in need["candidates"])
                        for need in wait["needs"]))
            for r in d.resources:
                lines.append(f"  resource {r.resource}.{r.instance} is {'/'.join(r.states)}"
                             + (f", held by {r.held_by}" if r.held_by else ", free"))
            if d.circular_wait:
                lines.append("  circular wait: " + " -> ".join(d.circular_wait))
            lines.append("  events that cannot occur: " + ", ".join(d.blocked_events))
            lines.append(f"  shortest sequence of service events ({len(d.service_events)})"
                         + (" to the first state of the blocked behaviour:" if d.partial else ":"))
            lines.extend(f"    {i}. {e}" for i, e in enumerate(d.service_events, 1))
        return "\n".join(lines) + "\n"


def unfinished_phase_places(built: BuiltCell) -> frozenset:
    """The task phase places with outgoing rows: a dead marking that marks none of them is a termination
    (every task instance has finished), the one notion of a legal final state for analysis and prevention."""
    cell = built.cell
    out = set()
    for name, info in built.unfolding.cell_map["places"].items():
        if info["kind"] == "phase" and any(row.source == info["phase"] for row in cell.block(info["block"]).rows):
            out.add(name)
    return frozenset(out)


def find_deadlocks(built: BuiltCell, *, max_states: int = 1_000_000, budget: MemoryBudget | None = None,
                   net=None) -> DeadlockReport:
    """Explore ``net`` (default: the cell's unfolded net; a supervised one may be given) and explain its deadlocks."""
    net = net if net is not None else built.net
    result = explore(net, max_states=max_states, budget=budget, check_unbounded=False)
    explain = _Explainer(built)
    report = DeadlockReport(cell=built.cell.name, states=result.states, complete=result.complete,
                            reason=result.reason)
    names = net.place_names
    unfinished = unfinished_phase_places(built)
    for state in result.deadlock_states:
        marked = [names[i] for i in range(len(names)) if result.markings[state][i] > 0]
        if unfinished.isdisjoint(marked):
            report.terminations += 1
        else:
            report.deadlocks.append(explain.deadlock(int(state), marked, result.sequence_to(int(state))))
    if not result.complete:
        return report
    try:
        partial = blocked_forever(result, task_owners(built), budget=budget)
    except BudgetExceeded as stop:
        report.complete = False
        report.reason = f"partial deadlocks not searched: {stop}"
        return report
    for found in partial:
        marked = [names[i] for i in range(len(names)) if result.markings[found.state][i] > 0]
        report.deadlocks.append(explain.deadlock(found.state, marked, result.sequence_to(found.state),
                                                 only=found.blocked))
    return report


def task_owners(built: BuiltCell) -> dict:
    """Task instance label -> (its transitions, {its phase place with outgoing rows: "phase 'name'"}) in the
    unfolded net: the owners of :func:`pn2plc.supervisor.liveness.blocked_forever`."""
    unfinished = unfinished_phase_places(built)
    owners: dict = {}
    tasks = {task.name for task in built.cell.tasks}
    for name, info in built.unfolding.cell_map["transitions"].items():
        if info["block"] in tasks:
            owners.setdefault(f"{info['block']}.{info['instance']}", (set(), {}))[0].add(name)
    for name in unfinished:
        info = built.unfolding.cell_map["places"][name]
        owners.setdefault(f"{info['block']}.{info['instance']}", (set(), {}))[1][name] = f"phase '{info['phase']}'"
    return {label: owners[label] for label in sorted(owners)}


def explain_marking(built: BuiltCell, marked: list) -> Deadlock:
    """A stalled marking (the names of its marked places) in the cell's words, without a sequence to it:
    what a closed-loop run reports when its cell stops."""
    return _Explainer(built).deadlock(-1, marked, [])


class _Explainer:
    def __init__(self, built: BuiltCell):
        self.built = built
        self.cell = built.cell
        self.places = built.unfolding.cell_map["places"]
        self.transitions = built.unfolding.cell_map["transitions"]

    def describe(self, name: str) -> str | None:
        """A transition in cell terms; None for a place of the supervisor."""
        info = self.transitions.get(name)
        if info is None:
            return name
        who = f"{info['block']}.{info['instance']}"
        what = info["event"] or info["condition"]
        if info["kind"] == "delay":
            what = f"{info['from']} -> {info['to']} after its duration"
        used = "; ".join(f"{r} {', '.join(i)}" for r, i in info["resources"].items()
                         if r != info["block"])
        return f"{who}: {what}" + (f" ({used})" if used else "")

    def deadlock(self, state: int, marked: list, sequence: list, only=None) -> Deadlock:
        """The dead marking explained; ``only``: the labels of the blocked task instances of a partial one."""
        tasks, resource_states, holders = [], {}, {}
        for name in marked:
            info = self.places.get(name)
            if info is None:  # a monitor place
                continue
            if info["kind"] == "phase":
                tasks.append((info, name))
                for resource, instances in info["holds"].items():
                    for instance in instances:
                        holders[(resource, instance)] = f"{info['block']}.{info['instance']}"
            else:
                key = info.get("state") or f"timing ({info['row_delay']})"
                resource_states.setdefault((info["block"], info["instance"]), []).append(key)
        views, blocked_events, waiting_on = [], [], {}
        for info, _ in tasks:
            if only is not None and f"{info['block']}.{info['instance']}" not in only:
                continue
            task = self.cell.block(info["block"])
            hearing = info.get("hearing")  # part way through a completion heard from several instances
            rows = [task.rows[hearing["row"] - 1]] if hearing else [row for row in task.rows
                                                                    if row.source == info["phase"]]
            waits = []
            for row in rows:
                for alt in row.alternatives:
                    event = alt.events[0] if alt.events else row.condition
                    if hearing and event != hearing["event"]:
                        continue
                    needs = []
                    for link in task.links_of(event):
                        held = info["holds"].get(link.resource)
                        instances = held if held else list(self.cell.instances.get(link.resource, ()))
                        if hearing:  # the instances it has not heard yet
                            instances = [i for r, i in hearing["involved"]
                                         if r == link.resource and [r, i] not in hearing["heard"]]
                        candidates = [{"instance": i, "states": resource_states.get((link.resource, i), []),
                                       "held_by": holders.get((link.resource, i))} for i in instances]
                        needs.append({"resource": link.resource, "count": link.count, "role": link.role,
                                      "candidates": candidates})
                        for c in candidates:
                            if c["held_by"] and c["held_by"] != f"{info['block']}.{info['instance']}":
                                waiting_on.setdefault(f"{info['block']}.{info['instance']}", []).append(
                                    (c["held_by"], f"{link.resource}.{c['instance']}"))
                    waits.append({"event": event, "condition": row.condition, "next_phase": row.target,
                                  "needs": needs})
                    blocked_events.append(f"{info['block']}.{info['instance']}: {event}")
            views.append(TaskView(task=info["block"], instance=info["instance"], phase=info["phase"],
                                  holds=info["holds"], waits=waits))
        blocked = [v for v in views if v.waits]
        involved_resources = []
        for v in blocked:
            for resource, instances in v.holds.items():
                involved_resources += [(resource, i) for i in instances]
            for wait in v.waits:
                for need in wait["needs"]:
                    involved_resources += [(need["resource"], c["instance"]) for c in need["candidates"]]
        involved_resources = list(dict.fromkeys(involved_resources))
        resources = [ResourceView(resource=r, instance=i, states=resource_states.get((r, i), []),
                                  held_by=holders.get((r, i))) for r, i in involved_resources]
        involved = [v.label for v in blocked] + [f"{r}.{i}" for r, i in involved_resources]
        steps = [self.describe(name) for name in sequence]
        service = [self.describe(name) for name in sequence
                   if self.transitions.get(name, {}).get("kind") in (REQUEST, COMPLETION)]
        return Deadlock(state=state, tasks=blocked, resources=resources, involved=involved,
                        blocked_events=blocked_events, circular_wait=_cycle(waiting_on), sequence=steps,
                        service_events=service, partial=only is not None)


def _cycle(waiting_on: dict) -> list:
    """A circular wait among task instances, spelled task -(resource)-> task ..., or []."""
    for start in sorted(waiting_on):
        path, seen, node = [start], {start}, start
        while node in waiting_on:
            holder, resource = waiting_on[node][0]
            path += [f"({resource})", holder]
            if holder == start:
                return path
            if holder in seen:
                break
            seen.add(holder)
            node = holder
    return []
