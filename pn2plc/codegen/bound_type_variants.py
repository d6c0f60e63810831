"""One FB type per bound type, for targets whose bindings are VAR_IN_OUTs and that have no EXTENDS.

A VAR_IN_OUT has exactly one type, and without inheritance (SCL, IEC 61131-3 ed. 2) no other
type passes for it: TIA Portal wants a parameter instance of exactly the FB type the block
declares. When instances of one FB type bind instances of different types (the silo example's
FILLING works on a SILO in FIL1 and on a SILO_WITH_MIXER_AND_HEATER in FIL2..FIL4), the program
declares them with one FB type per bound type, as an S7 programmer writes it by hand: the
instances are grouped by the types of the instances they bind (per VAR_IN_OUT pin, in net
order), the first group keeps the FB type's name and every other group gets a variant,
``<FBTYPE>_<BOUNDTYPE>`` (the bound types of the pins that differ from the first group's,
joined), the same FB contract with its VAR_IN_OUT typed as that group's bound type.

A bound instance may itself be declared with a variant (a chain of bindings), so the grouping
refines until it is stable and names the groups afterwards.
"""

from __future__ import annotations

from pn2plc.codegen.names import Namer


def split_by_bound_type(instances: list, namer: Namer, limit: int | None, taken=()) -> dict:
    """Declare each group of ``instances`` (``InstancePlan``, in net order) with its own FB type.

    Rewrites ``type`` of the instances of every group but the first of their FB type to the
    variant's name and sets their ``variant_of`` to the FB type the net names. Variant names come
    from ``namer`` (unique against every name of the program's scope, and against ``taken``, e.g.
    enumerated types) and are at most ``limit`` characters. Returns {variant: its FB type}."""
    by_name = {inst.name.upper(): inst for inst in instances}
    pins = _pins_by_type(instances)
    bound = {inst.name.upper(): _bound_instances(inst, pins.get(inst.type.upper(), ()), by_name)
             for inst in instances}
    # Moore-style refinement: an instance's group is its FB type, then split by the groups of the
    # instances it binds, until no group splits (each round keeps the previous group in the key).
    group = {name: inst.type.upper() for name, inst in by_name.items()}
    while True:
        ids: dict = {}
        refined = {name: ids.setdefault((group[name], *(group[b] for b in bound[name])), len(ids))
                   for name in by_name}
        stable = len(ids) == len(set(group.values()))
        group = refined
        if stable:
            break
    groups: dict[int, list] = {}  # group id -> its instances, both in net order
    for name, inst in by_name.items():
        groups.setdefault(group[name], []).append(inst)
    first_of_type: dict[str, int] = {}
    for gid, members in groups.items():
        first_of_type.setdefault(members[0].type.upper(), gid)
    done = set(first_of_type.values())
    pending = [gid for gid in groups if gid not in done]
    variants: dict[str, str] = {}
    while pending:
        # name a group after the groups it binds are named (a chain), the first one left on a cycle
        gid = next((g for g in pending if all(group[b] in done for b in bound[groups[g][0].name.upper()])),
                   pending[0])
        pending.remove(gid)
        done.add(gid)
        head = groups[gid][0]
        first = groups[first_of_type[head.type.upper()]][0]
        mine = [by_name[b].type for b in bound[head.name.upper()]]
        theirs = [by_name[b].type for b in bound[first.name.upper()]]
        name = variant_name(head.type, [t for t, f in zip(mine, theirs) if t.upper() != f.upper()], namer,
                            limit, taken)
        variants[name] = head.type
        for inst in groups[gid]:
            inst.variant_of, inst.type = inst.type, name
    return variants


def variant_name(fb_type: str, bound_types: list, namer: Namer, limit: int | None, taken=()) -> str:
    """``FILLING`` bound to ``SILO_WITH_MIXER_AND_HEATER`` -> ``FILLING_SILO_WITH_MIXER_AND_HEATER``:
    a valid IEC identifier, unique in ``namer``'s scope and against ``taken``, cut to ``limit``
    characters (a numbered suffix when the cut or the name is taken), and reserved in ``namer``."""
    return namer.unique("_".join([fb_type, *dict.fromkeys(bound_types)]), "FB", limit=limit, avoid=taken)


def _pins_by_type(instances: list) -> dict:
    """FB type (upper case) -> its VAR_IN_OUT pins (upper case), in order of first binding."""
    pins: dict[str, dict] = {}
    for inst in instances:
        for pin in inst.in_outs:
            pins.setdefault(inst.type.upper(), {}).setdefault(pin.upper(), None)
    return {fb_type: list(found) for fb_type, found in pins.items()}


def _bound_instances(inst, pins, by_name: dict) -> tuple:
    """The instances (upper-case IEC names) ``inst`` binds, one per pin of its FB type. An instance
    the program never calls may leave a pin unbound: there it stands with the type's first binder
    (its declaration needs some type, and any one would do)."""
    own = {pin.upper(): bound.upper() for pin, bound in inst.in_outs.items()}
    out = []
    for pin in pins:
        if pin not in own:
            first = next(other for other in by_name.values() if other.type.upper() == inst.type.upper()
                         and pin in {p.upper() for p in other.in_outs})
            own[pin] = next(b.upper() for p, b in first.in_outs.items() if p.upper() == pin)
        out.append(own[pin])
    return tuple(out)


__all__ = ["split_by_bound_type", "variant_name"]
