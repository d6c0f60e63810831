"""Online reconfiguration (figure 4.16): a broken resource instance replaced by a free one.

For every task holding the broken instance ``x`` of a resource, the tokens of
its influenced subnets that carry ``x`` are moved to the same phase carrying
``y`` instead (steps 1-3); the replacement takes over the broken instance's
discrete states, and the broken one is left in the replacement's former
(free) states, to be taken out of service. Step 4, setting the continuous
state of ``y`` to the restart state, belongs to the continuous simulation and
is only reported. The result is checked against the net's P-invariants and,
when the state space fits, for reachability.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

from pn2plc.analysis.budget import MemoryBudget
from pn2plc.analysis.invariants import p_invariants
from pn2plc.analysis.reachability import explore
from pn2plc.cell.build import BuiltCell
from pn2plc.errors import Pn2plcError
from pn2plc.io.yamldoc import load_yaml_file, read_text


@dataclass
class Replacement:
    marking: dict  # place -> tokens, every place of the net
    moved: list  # (from place, to place, tokens)
    invariants_hold: bool
    violated: list  # invariants y with y.M != y.M0, as {place: weight}
    invariants_complete: bool
    reachable: bool | None  # None: not checked, or the state space did not fit
    note: str
    violated_text: list = field(default_factory=list)  # each violated invariant in the cell's words

    def to_dict(self) -> dict:
        return {"marking": {p: n for p, n in self.marking.items() if n}, "moved": [list(m) for m in self.moved],
                "invariants_hold": self.invariants_hold, "violated_invariants": self.violated,
                "violated_text": self.violated_text,
                "invariants_complete": self.invariants_complete, "reachable": self.reachable, "note": self.note}


def invariant_text(y: dict, now: int, initial: int, places: dict) -> str:
    """``Watcher.wtc1: idle + moving = 2, initially 1``: the places grouped by block instance."""
    groups: dict[str, list] = {}
    for place, weight in sorted(y.items()):
        info = places.get(place)
        owner = f"{info['block']}.{info['instance']}" if info else ""
        short = place[len(owner) + 1:] if owner and place.startswith(owner + ".") else place
        groups.setdefault(owner, []).append(short if weight == 1 else f"{weight}*{short}")
    terms = "; ".join(f"{owner}: {' + '.join(t)}" if owner else " + ".join(t) for owner, t in groups.items())
    return f"{terms} = {now}, initially {initial}"


def check_complete(built: BuiltCell, marking: dict, source: str | None = None) -> None:
    """Every block instance has a token somewhere; else the marking file left places out."""
    marked = {(info["block"], info["instance"]) for p, info in built.unfolding.cell_map["places"].items()
              if marking.get(p)}
    initial = {p.name for p in built.net.places if p.marking}
    missing = []
    for block, instances in built.cell.instances.items():
        for instance in instances:
            if (block, instance) not in marked:
                missing += sorted(p for p, info in built.unfolding.cell_map["places"].items()
                                  if info["block"] == block and info["instance"] == instance and p in initial)
    if missing:
        raise Pn2plcError(f"incomplete marking: {', '.join(missing)} (no token in any place of "
                          f"{', '.join(dict.fromkeys(p.rsplit('.', 1)[0] for p in missing))})", file=source)


def read_marking(path, net) -> dict:
    """A marking file: a YAML/JSON mapping {place: tokens}, or a trace CSV (its last row's ``M.`` columns)."""
    path = Path(path)
    names = set(net.place_names)
    if path.suffix.lower() == ".csv":
        rows = list(csv.reader(io.StringIO(read_text(path, what="trace file"))))
        if len(rows) < 2:
            raise Pn2plcError("the trace has no rows", file=str(path))
        header, last = rows[0], rows[-1]
        values = {h[2:]: v for h, v in zip(header, last) if h.startswith("M.")}
        line = len(rows)
        marking = {}
        for place, value in values.items():
            if place not in names:
                raise Pn2plcError(f"place '{place}' is not a place of the cell's net", file=str(path), line=1)
            if not value.isdigit():
                raise Pn2plcError(f"M.{place}: {value!r} is not a marking", file=str(path), line=line)
            marking[place] = int(value)
    else:
        doc = load_yaml_file(path, what="marking file")
        if not isinstance(doc.data, dict):
            raise doc.error("a marking is a mapping {place: tokens}")
        marking = {}
        for place, value in doc.data.items():
            if place not in names:
                raise doc.error(f"'{place}' is not a place of the cell's net", (place,), key=True)
            if not isinstance(value, int) or isinstance(value, bool) or value < 0:
                raise doc.error(f"'{place}': a marking is a whole number of tokens, not {value!r}", (place,))
            marking[place] = value
    return {p: marking.get(p, 0) for p in net.place_names}


def replace_instance(built: BuiltCell, marking: dict, broken: str, replacement: str, *,
                     check_reachable: bool = True, max_states: int = 1_000_000,
                     budget: MemoryBudget | None = None, source: str | None = None) -> Replacement:
    """``source``: the marking file, named in an incomplete-marking error."""
    cell = built.cell
    owner = {i: block for block, names in cell.instances.items() for i in names}
    for name in (broken, replacement):
        if name not in owner or cell.block(owner[name]).is_task:
            raise Pn2plcError(f"'{name}' is not a resource instance of the cell")
    if owner[broken] != owner[replacement]:
        raise Pn2plcError(f"'{broken}' is a {owner[broken]} and '{replacement}' a {owner[replacement]}: "
                          f"a replacement must be of the same resource")
    if broken == replacement:
        raise Pn2plcError("the replacement is the broken instance itself")
    check_complete(built, marking, source)
    for place, tokens in marking.items():
        hearing = built.unfolding.cell_map["places"].get(place, {}).get("hearing")
        if tokens and hearing and any(i == broken for _, i in hearing["involved"]):
            raise Pn2plcError(f"'{place}' is part way through the completion '{hearing['event']}' heard from "
                              f"several instances, '{broken}' among them: replace it once the completion is heard")
    resource = cell.resource(owner[broken])
    order = {name: k for k, name in enumerate(cell.instances[resource.name])}
    places = built.unfolding.place_of  # (block, key, colour) -> name
    meaning = {name: key for key, name in places.items()}
    free = {places[(resource.name, s, (replacement,))] for s in resource.initial}
    busy = sorted(p for p, n in marking.items() if n and meaning[p][0] == resource.name
                  and meaning[p][2] == (replacement,) and p not in free)
    holders = sorted(p for p, n in marking.items() if n and len(meaning[p][2]) > 1
                     and replacement in dict(meaning[p][2][1]).get(resource.name, ()))
    if busy or holders or any(marking[p] != 1 for p in free):
        where = ", ".join(busy + holders) or "not in its initial states"
        raise Pn2plcError(f"the replacement '{replacement}' is not free ({where})")

    def swap_colour(colour):
        if len(colour) == 1:
            return ({broken: replacement, replacement: broken}.get(colour[0], colour[0]),)
        held = []
        for r, subset in colour[1]:
            if r == resource.name:
                subset = tuple(sorted((replacement if i == broken else i for i in subset), key=order.get))
            held.append((r, subset))
        return (colour[0], tuple(held))

    new = {p: 0 for p in marking}
    moved = []
    for place, tokens in marking.items():
        if not tokens:
            continue
        block, key, colour = meaning[place]
        target = places[(block, key, swap_colour(colour))] if (block == resource.name or len(colour) > 1) \
            else place
        new[target] += tokens
        if target != place:
            moved.append((place, target, tokens))
    invariants = p_invariants(built.net)
    m0 = {p.name: p.marking for p in built.net.places}
    violated, violated_text = [], []
    for y in invariants.vectors:
        now, then = sum(w * new[p] for p, w in y.items()), sum(w * m0[p] for p, w in y.items())
        if now != then:
            violated.append(dict(y))
            violated_text.append(invariant_text(y, now, then, built.unfolding.cell_map["places"]))
    reachable = None
    if check_reachable:
        result = explore(built.net, max_states=max_states, budget=budget, check_unbounded=False)
        index = result.index_of([new[p] for p in built.net.place_names])
        if index is not None:
            reachable = True
        elif result.complete:
            reachable = False
    note = (f"{replacement} takes over the states of {broken}; {broken} is left free and should be taken out "
            f"of service" + (f"; set the continuous state of {replacement} to the restart state (its "
                              f"continuous mode and x)" if resource.continuous is not None else ""))
    return Replacement(marking=new, moved=moved, invariants_hold=not violated, violated=violated,
                       invariants_complete=invariants.complete, reachable=reachable, note=note,
                       violated_text=violated_text)
