"""The coloured model as JSON, and pictures of the blocks and of the merged cell.

The coloured model is written as documented JSON (format
``pn2plc-coloured-cell``, version 1; the README describes it) rather than as a
PNML symmetric net: its colours are choices of instance subsets per resource
type held along a task, which a symmetric net can only spell as products of
enumerations with guards, so the thesis' structure (occurrence colours of a
merged transition, the instances each binds) would be lost in translation.
Every place lists its colours and initial tokens, every merged transition its
occurrence colours with the (place, colour) arcs of each, so a reader can
rebuild the net and its unfolding.
"""

from __future__ import annotations

import json
from dataclasses import replace

from pn2plc.cell.blocks import block_net
from pn2plc.cell.merge import COMPLETION, DELAY, RESOURCE_INTERNAL, ColouredModel
from pn2plc.model import CONTROLLABLE, TIMED, UNCONTROLLABLE, PetriNet, Place, Transition

FORMAT = "pn2plc-coloured-cell"
VERSION = 1


def colour_text(colour) -> str:
    """``wtc1`` for a resource colour, ``drl1[Watcher=wtc1]`` for a task colour holding instances."""
    if len(colour) == 1:
        return colour[0]
    held = ",".join(f"{r}={'&'.join(s)}" for r, s in colour[1])
    return f"{colour[0]}[{held}]" if held else colour[0]


def merged_name(merged) -> str:
    label = merged.event or ("elapsed" if merged.kind == DELAY else f"r{merged.row + 1}")
    return f"{merged.block}.r{merged.row + 1}.{label}" + (f".{merged.conjunct + 1}" if merged.conjunct else "")


def coloured_json(model: ColouredModel) -> str:
    cell = model.cell
    places = []
    for (block, key), cp in model.places.items():
        places.append({"name": f"{block}.{key}", "block": block, "kind": cp.kind, "key": key,
                       "colours": [colour_text(c) for c in cp.colours],
                       "initial": {colour_text(c): n for (b, k, c), n in model.initial.items()
                                   if (b, k) == (block, key)}})
    transitions = []
    for merged in model.transitions:
        transitions.append({
            "name": merged_name(merged), "block": merged.block, "row": merged.row + 1, "kind": merged.kind,
            "event": merged.event, "from": merged.source, "to": merged.target, "condition": merged.condition,
            "links": [{"resource": l.resource, "count": l.count, "role": l.role, "event": l.resource_event}
                      for l in merged.links],
            "comparisons": list(merged.comparisons), "delay_ms": merged.delay_ms,
            "occurrence_colours": merged.colour_count,
            "occurrences": [{"colour": colour_text(o.colour), "instances": {r: list(s) for r, s in o.instances.items()},
                             "pre": [[f"{b}.{k}", colour_text(c), w] for (b, k, c), w in o.pre.items()],
                             "post": [[f"{b}.{k}", colour_text(c), w] for (b, k, c), w in o.post.items()]}
                            for o in merged.occurrences]})
    continuous = {}
    for resource in cell.resources:
        if resource.continuous is not None:
            spec = resource.continuous
            continuous[resource.name] = {
                "place": f"{resource.name}.pc", "variables": list(spec.variables), "initial": list(spec.initial),
                "modes": [{"name": m.name, "states": list(m.states), "A": [list(r) for r in m.A],
                           "B": [list(r) for r in m.B], "u": m.u} for m in spec.modes]}
    document = {"format": FORMAT, "version": VERSION, "cell": cell.name,
                "colour_sets": {b.name: list(cell.instances.get(b.name, ())) for b in cell.blocks},
                "places": places, "transitions": transitions, "continuous": continuous}
    return json.dumps(document, indent=2) + "\n"


def block_picture_net(block) -> PetriNet:
    """The block's net with its continuous part drawn as ordinary nodes (self-loops, not fired)."""
    bn = block_net(block)
    # the caption of a transition is its name: show the row's condition there
    transitions = [replace(t, name=f"{t.name}: {t.label}", label=None) if t.label else t for t in bn.net.transitions]
    places = list(bn.net.places)
    part = bn.continuous
    if part is None:
        return PetriNet(name=block.name, places=places, transitions=transitions)
    places.append(Place(name=part.place, label=f"continuous x = <{', '.join(part.variables)}>"))
    for mode, states, law in part.transitions:
        loop = {part.place: 1, **{s: 1 for s in states}}
        transitions.append(Transition(name=f"t_{mode}", kind=UNCONTROLLABLE, pre=loop, post=dict(loop),
                                      label=f"continuous: {law}"))
    return PetriNet(name=block.name, places=places, transitions=transitions)


def merged_picture_net(model: ColouredModel) -> PetriNet:
    """The merged cell folded: one node per coloured place and per merged transition."""
    places = []
    for (block, key), cp in model.places.items():
        tokens = sum(n for (b, k, _), n in model.initial.items() if (b, k) == (block, key))
        places.append(Place(name=f"{block}.{key}", marking=tokens, label=f"{len(cp.colours)} colours"))
    transitions = []
    for merged in model.transitions:
        pre, post = {}, {}
        for o in merged.occurrences:
            for (b, k, _), w in o.pre.items():
                pre[f"{b}.{k}"] = max(pre.get(f"{b}.{k}", 0), w)
            for (b, k, _), w in o.post.items():
                post[f"{b}.{k}"] = max(post.get(f"{b}.{k}", 0), w)
        kind = TIMED if merged.kind == DELAY else (
            UNCONTROLLABLE if merged.kind in (COMPLETION, RESOURCE_INTERNAL) else CONTROLLABLE)
        transitions.append(Transition(name=f"{merged_name(merged)} ({merged.colour_count} colours)", kind=kind,
                                      pre=pre, post=post, delay_ms=merged.delay_ms if kind == TIMED else None))
    return PetriNet(name=model.cell.name, places=places, transitions=transitions)
