"""Siphons of a P/T net: place sets that, once empty, stay empty.

A set S is a siphon when every transition that puts a token into S also takes
one from S (•S ⊆ S•). In an ordinary net a dead marking always leaves a
siphon empty (when every transition has an input place), which is why
siphon-based deadlock prevention keeps siphons marked.
"""

from __future__ import annotations

from pn2plc.model import PetriNet


def _inputs(net: PetriNet) -> dict[str, list[set]]:
    """place -> the pre-sets of the transitions that put tokens into it."""
    out: dict[str, list[set]] = {p.name: [] for p in net.places}
    for t in net.transitions:
        pre = set(t.pre)
        for p in t.post:
            if t.post[p] > t.pre.get(p, 0) or p not in t.pre:
                out[p].append(pre)
    return out


def is_siphon(net: PetriNet, places) -> bool:
    places = set(places)
    inputs = _inputs(net)
    return all(pre & places for p in places for pre in inputs[p])


def maximal_siphon_within(net: PetriNet, places, *, _inputs_cache=None) -> frozenset:
    """The largest siphon contained in ``places`` (possibly empty): remove every place that a
    transition can mark without taking from the set, until none is left to remove."""
    inputs = _inputs_cache if _inputs_cache is not None else _inputs(net)
    current = set(places)
    changed = True
    while changed:
        changed = False
        for p in sorted(current):
            if any(not (pre & current) for pre in inputs[p]):
                current.discard(p)
                changed = True
    return frozenset(current)


def minimal_siphon_within(net: PetriNet, places, *, initially_marked: bool = False,
                          meets: tuple = ()) -> frozenset:
    """A minimal non-empty siphon inside the largest siphon of ``places`` (empty if none).

    Greedy: drop one place at a time (in name order) whenever a siphon remains
    without it; the result has no smaller siphon inside it that the greedy order
    could find. With ``initially_marked`` only siphons holding a token at the
    initial marking count (a siphon empty from the start is no deadlock's doing); a siphon must also share a
    place with every set in ``meets`` (e.g. the places marked at a legal final state: a siphon that a run
    ending well empties must not be kept marked)."""
    inputs = _inputs(net)
    start = {p.name for p in net.places if p.marking > 0}

    def fits(siphon) -> bool:
        return (bool(siphon) and (not initially_marked or bool(siphon & start))
                and all(not siphon.isdisjoint(m) for m in meets))

    current = maximal_siphon_within(net, places, _inputs_cache=inputs)
    if not fits(current):
        return frozenset()
    for p in sorted(current):
        if p not in current:
            continue
        smaller = maximal_siphon_within(net, current - {p}, _inputs_cache=inputs)
        if fits(smaller):
            current = smaller
    return current
