"""The coloured model unfolded into an ordinary net, with a map back to the cell.

One place per (coloured place, colour) and one transition per occurrence.
Names say where each comes from: ``Watcher.wtc1.idle`` (resource instance and
state), ``Drilling.drl1.wtc_moving`` (task instance and phase; when a task
could hold one of several instances of a resource the instances follow:
``Drilling.drl1.wtc_moving.wtc2``), ``Drilling.drl1.wtc_go_to_pos`` (task
instance and event). An occurrence that tests states (a read arc, e.g. a part
of the resource that stays where it is) says so: ``...wtc_go_to_pos.if_moving``.
A name that would still be shared gets the phase (state) it leaves, then the
resource states it leaves, then a number.

A completion heard from several instances (:mod:`pn2plc.cell.merge`) has a
place per set of instances heard so far, ``Job.j1.working.done.heard_m1``
(followed by ``.of_m1+m2`` when the instances were chosen at the completion,
then the instances held), and a transition per instance heard, ending in
``.hear_m2`` (``.hear_m2.after_m1`` once m1 was heard).

Bindings: a task's service request is a controllable transition driving the
request inputs of the instances it involves (``wtc1.go_to_pos``); a service
completion is uncontrollable and listens to the completion output of the
instance it involves (of the one it hears, when it involves several); a resource's internal event is uncontrollable on
that instance's output of the same name; a row with a duration ends with a
timed transition. Comparisons of continuous states or data, which the net
cannot decide, become a guard (controllable) or the signal (uncontrollable)
``<instance>_<condition>`` in a task: a BOOL the program receives; in a
resource the condition is an output of the resource's FB, which owns the
continuous state (``wtc1.at_home_position``).
"""

from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, replace

from pn2plc.cell.merge import COMPLETION, DELAY, REQUEST, RESOURCE_INTERNAL, TASK_INTERNAL, ColouredModel
from pn2plc.model import CONTROLLABLE, TIMED, UNCONTROLLABLE, PetriNet, Place, Transition

_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
MAP_SCHEMA = 1


@dataclass
class Unfolding:
    net: PetriNet
    place_of: dict  # (block, key, colour) -> place name
    transition_of: list  # per merged transition: [transition name per occurrence]
    cell_map: dict  # the JSON map back to the cell


def unfold(model: ColouredModel) -> Unfolding:
    cell = model.cell
    counts = {name: len(cell.instances.get(name, ())) for name in (b.name for b in cell.blocks)}

    def ambiguous(resource: str, subset) -> bool:
        return math.comb(counts[resource], len(subset)) > 1

    def held_suffix(held) -> str:
        return "".join(f".{'&'.join(subset)}" for resource, subset in held if ambiguous(resource, subset))

    place_of, places, place_info = {}, [], {}
    for (block, key), cp in model.places.items():
        for colour in cp.colours:
            if cp.kind == "phase":
                name = f"{block}.{colour[0]}.{key}{held_suffix(colour[1])}"
                info = {"block": block, "instance": colour[0], "kind": "phase", "phase": key,
                        "holds": {r: list(s) for r, s in colour[1]}}
            elif cp.kind == "hearing":  # still in the phase it leaves, for whoever reads the map
                name = f"{block}.{colour[0]}.{key}{held_suffix(colour[1])}"
                hearing = cp.hearing
                info = {"block": block, "instance": colour[0], "kind": "phase", "phase": hearing["phase"],
                        "holds": {r: list(s) for r, s in colour[1]},
                        "hearing": {"row": hearing["row"] + 1, "event": hearing["event"],
                                    "involved": [list(x) for x in hearing["involved"][colour]],
                                    "heard": [list(x) for x in hearing["heard"]]}}
            else:
                name = f"{block}.{colour[0]}.{key}"
                info = {"block": block, "instance": colour[0], "kind": cp.kind,
                        ("state" if cp.kind == "state" else "row_delay"): key}
            place_of[(block, key, colour)] = name
            places.append(Place(name=name, marking=model.initial.get((block, key, colour), 0)))
            place_info[name] = info

    drafts = []  # (merged index, occurrence, [name candidates], transition fields, info)
    for m, merged in enumerate(model.transitions):
        for occurrence in merged.occurrences:
            instance = occurrence.colour[0]
            label = merged.condition if _IDENT.match(merged.condition) else (merged.event or f"r{merged.row + 1}")
            if merged.kind == DELAY:
                label = f"{merged.source}_{merged.target}.r{merged.row + 1}.elapsed"
            base = f"{merged.block}.{instance}.{label}"
            if len(occurrence.colour) > 1:
                # held and newly involved instances in one order, by resource name, as in place names
                held = dict(occurrence.colour[1])
                involved = held | {r: subset for r, subset in occurrence.instances.items()
                                   if r not in held and ambiguous(r, subset)}
                base += held_suffix(sorted(involved.items()))
            if occurrence.hears:
                base += f".hear_{occurrence.hears[1]}"
                if occurrence.heard:
                    base += ".after_" + "+".join(i for _, i in occurrence.heard)
            via = "_".join(cell.resource(mv.resource).rows[mv.row].source for mv in occurrence.moves)
            tests = "_".join(place_of[p].rsplit(".", 1)[-1] for p in occurrence.reads)
            tested = f".if_{tests}" if tests else ""
            phase = f"{base}.from_{merged.source}"
            candidates = [base + tested, phase + tested, phase + (f".via_{via}" if via else "") + tested]
            fields = _binding(merged, occurrence, instance, label)
            info = {"block": merged.block, "instance": instance, "kind": merged.kind, "event": merged.event,
                    "row": merged.row + 1, "from": merged.source, "to": merged.target,
                    "condition": merged.condition,
                    "resources": {r: list(s) for r, s in occurrence.instances.items()},
                    "rows": [{"resource": mv.resource, "instance": mv.instance, "row": mv.row + 1,
                              "from": cell.resource(mv.resource).rows[mv.row].source,
                              "to": cell.resource(mv.resource).rows[mv.row].target} for mv in occurrence.moves],
                    "reads": [place_of[p] for p in occurrence.reads]}
            if merged.comparisons:
                info["comparisons"] = list(merged.comparisons)
            if len(occurrence.colour) > 1:
                info["holds"] = {r: list(s) for r, s in occurrence.colour[1]}
            if occurrence.hears:
                info["hears"] = list(occurrence.hears)
                info["heard"] = [list(x) for x in occurrence.heard]
            drafts.append((m, occurrence, candidates, fields, info))

    names = _unique([d[2] for d in drafts], reserved={p.name for p in places})
    transitions, transition_of, transition_info = [], [[] for _ in model.transitions], {}
    for (m, occurrence, _, fields, info), name in zip(drafts, names):
        pre = {place_of[k]: w for k, w in occurrence.pre.items()}
        post = {place_of[k]: w for k, w in occurrence.post.items()}
        transitions.append(Transition(name=name, pre=pre, post=post, **fields))
        transition_of[m].append(name)
        transition_info[name] = info
    transitions = _task_priorities(cell, transitions, transition_info)
    instances = {i: {"type": r.name} for r in cell.resources for i in cell.instances.get(r.name, ())}
    net = PetriNet(name=cell.name, places=places, transitions=transitions, instances=instances)
    cell_map = {"schema": MAP_SCHEMA, "cell": cell.name, "places": place_info, "transitions": transition_info,
                "unused_rows": [{"resource": r, "row": i + 1, "event": e} for r, i, e in model.unused_rows],
                "continuous": _continuous(cell, place_of)}
    return Unfolding(net=net, place_of=place_of, transition_of=transition_of, cell_map=cell_map)


def _binding(merged, occurrence, instance: str, label: str) -> dict:
    condition = merged.condition if _IDENT.match(merged.condition) else f"r{merged.row + 1}"
    program_input = f"{instance}_{condition}"
    if merged.kind == DELAY:
        return {"kind": TIMED, "delay_ms": merged.delay_ms}
    if merged.kind in (REQUEST, TASK_INTERNAL):
        request = tuple(f"{i}.{link.resource_event}" for link in merged.links
                        for i in occurrence.instances[link.resource]) if merged.kind == REQUEST else ()
        return {"kind": CONTROLLABLE, "request": request or None,
                "guard": program_input if merged.comparisons else None}
    if merged.kind == COMPLETION:
        if merged.comparisons:
            return {"kind": UNCONTROLLABLE, "signal": program_input}
        if occurrence.hears:  # one of several instances: its own completion output
            resource, heard = occurrence.hears
            link = next(link for link in merged.links if link.resource == resource)
        else:
            link = merged.links[0]
            heard = occurrence.instances[link.resource][0]  # the one instance involved
        return {"kind": UNCONTROLLABLE, "event": f"{heard}.{link.resource_event}"}
    assert merged.kind == RESOURCE_INTERNAL  # the resource's FB computes its own conditions
    return {"kind": UNCONTROLLABLE, "event": f"{instance}.{merged.event or condition}"}


def _unique(candidate_lists, reserved) -> list[str]:
    """The first candidate of each list that no other list shares, else a numbered last candidate."""
    chosen = [c[0] for c in candidate_lists]
    for level in range(1, max(len(c) for c in candidate_lists) + 1):
        counts = Counter(chosen)
        clash = [i for i, name in enumerate(chosen) if counts[name] > 1 or name in reserved]
        if not clash:
            return chosen
        for i in clash:
            options = candidate_lists[i]
            chosen[i] = options[min(level, len(options) - 1)]
    counts = Counter(chosen)
    seen = Counter()
    out = []
    for name in chosen:
        if counts[name] > 1 or name in reserved:
            seen[name] += 1
            name = f"{name}.{seen[name]}"
        out.append(name)
    return out


def _continuous(cell, place_of) -> dict:
    """Per hybrid resource instance, its continuous part as the net carries it: not fired, for the simulation."""
    out = {}
    for resource in cell.resources:
        spec = resource.continuous
        if spec is None:
            continue
        for instance in cell.instances.get(resource.name, ()):
            out[instance] = {
                "resource": resource.name, "variables": list(spec.variables), "initial": list(spec.initial),
                "modes": [{"name": m.name, "A": [list(r) for r in m.A], "B": [list(r) for r in m.B], "u": m.u,
                           "places": [place_of[(resource.name, s, (instance,))] for s in m.states]}
                          for m in spec.modes]}
    return out


def _task_priorities(cell, transitions: list, info: dict) -> list:
    """Scan priorities from the tasks' ``priority`` (smaller first; resources count 0; ties keep the
    declaration order), so that a cell can say whose requests win a conflict in the generated code."""
    tasks = {t.name: t.priority for t in cell.tasks}
    if not any(tasks.values()):
        return transitions
    order = sorted(range(len(transitions)), key=lambda i: (tasks.get(info[transitions[i].name]["block"], 0), i))
    rank = {i: k for k, i in enumerate(order)}
    return [replace(t, priority=rank[i]) for i, t in enumerate(transitions)]
