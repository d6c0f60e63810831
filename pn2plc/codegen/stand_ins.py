"""Plain IEC 61131-3 ed. 2 stand-ins for the external FB types of a plan.

A stand-in declares exactly the pins the program's header promises (the FB
contract of :mod:`pn2plc.codegen.fb_interface`), each with one concrete type, so
that a compiler without the user's FB library accepts the program. Its body only
counts its calls: it drives no output, a harness or the real FB type does."""

from __future__ import annotations

from pn2plc.codegen.fb_interface import enumerated_types, external_interfaces, sections, stand_in_bases
from pn2plc.codegen.plan import NetPlan
from pn2plc.errors import Pn2plcError

MARK = "(* pn2plc stand-in: interface only, replace with the real FB type *)"
CALLS = "PN_CALLS"  # the stand-in's one statement counts its calls (an ed. 2 FB needs a body)


def stand_in_texts(plan: NetPlan, target: str, *, extends: bool = False) -> dict[str, str]:
    """{type name: ST text} of the enumerated types, then the FB types, in name order.

    ``extends``: a pin bound to instances of several types gets their common base as a
    stand-in that the others EXTEND (ed. 3, for the embedded runtime); without it (ed. 2)
    such a pin is refused, and each stand-in's body counts its calls (an ed. 2 FB needs one)."""
    interfaces = external_interfaces(plan)
    bases = stand_in_bases(interfaces)
    if bases and not extends:
        pin = next(p for fb in interfaces for p in fb.inputs.values() if len(p.pointees) > 1)
        raise Pn2plcError(f"the {target} target cannot write stand-ins for pin {pin.name} bound to "
                          f"instances of different types ({', '.join(pin.pointees)}): IEC 61131-3 ed. 2 "
                          f"has no EXTENDS")
    by_type = {fb.type.upper(): fb for fb in interfaces}

    def inherited(name: str) -> set:
        """Pins a stand-in's base chain declares already (a derived FB may not redeclare them)."""
        out: set = set()
        base = bases.get(name.upper())
        while base is not None:
            fb = by_type.get(base.upper())
            if fb is not None:
                out |= set(fb.inputs) | set(fb.outputs)
            base = bases.get(base.upper())
        return out

    texts = {name: f"TYPE\n    {name} : ({', '.join(values)});\nEND_TYPE"
             for name, values in sorted(enumerated_types(interfaces).items())}
    for fb in declaration_order(interfaces, bases):
        base = bases.get(fb.type.upper())
        lines = [MARK, f"FUNCTION_BLOCK {fb.type}" + (f" EXTENDS {base}" if base else "")]
        have = inherited(fb.type)
        for section, pins in sections(fb):  # a VAR_IN_OUT of an FB type: the bound instance itself
            own = [pin for key, pin in pins.items() if key not in have]
            if own:
                lines.append(section)
                lines += [f"    {pin.name} : {pin.concrete_type};" for pin in own]
                lines.append("END_VAR")
        if not extends:
            calls, taken = CALLS, set(fb.inputs) | set(fb.outputs)  # pin keys are upper case
            while calls in taken:
                calls += "_"
            lines += ["VAR", f"    {calls} : UDINT;", "END_VAR", f"{calls} := {calls} + 1;"]
        lines.append("END_FUNCTION_BLOCK")
        texts[fb.type] = "\n".join(lines)
    return texts


def declaration_order(interfaces, bases: dict) -> list:
    """The stand-ins in name order, except that a type comes after its base and after the types
    its pointer and in_out pins name: matiec reads declarations in order (``VAR_IN_OUT SILO : TANK``
    before TANK is a syntax error there). Types that name each other keep name order among themselves."""
    import networkx as nx

    by_type = {fb.type.upper(): fb for fb in interfaces}
    graph = nx.DiGraph()
    graph.add_nodes_from(by_type)
    for fb in interfaces:
        named = [t.upper() for pin in fb.inputs.values() for t in pin.pointees]
        named += [bases[fb.type.upper()].upper()] if fb.type.upper() in bases else []
        graph.add_edges_from((t, fb.type.upper()) for t in named if t in by_type and t != fb.type.upper())
    cycles = nx.condensation(graph)
    first = {c: min(cycles.nodes[c]["members"]) for c in cycles}
    order = nx.lexicographical_topological_sort(cycles, key=first.__getitem__)
    return [by_type[name] for c in order for name in sorted(cycles.nodes[c]["members"])]
