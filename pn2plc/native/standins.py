"""Stand-ins for the FB types a net declares but pn2plc does not ship, in plain IEC 61131-3 ed. 2.

Built from the same contract the program's header states and ``verify``'s embedded
stand-ins use (:func:`pn2plc.codegen.fb_interface.external_interfaces`): each FB declares
the pins the program reads and writes and does nothing; completion events are written
into their outputs before each scan by the native driver. matiec needs what the
standard leaves open here: at least one variable and one statement per FB, and no
``EXTENDS`` (so a pointer pin bound to instances of different types cannot be written).
"""

from __future__ import annotations

from pn2plc.errors import Pn2plcError

HEADER = "(* Stand-in for an FB type the net uses but pn2plc does not ship: its pins, no behaviour. *)\n"


def standin_source(plan) -> str:
    """The ST text of every stand-in the program needs (enumerated types first)."""
    from pn2plc.codegen.fb_interface import enumerated_types, external_interfaces

    interfaces = external_interfaces(plan)
    parts = [f"TYPE\n    {name} : ({', '.join(values)});\nEND_TYPE\n"
             for name, values in sorted(enumerated_types(interfaces).items())]
    for fb in sorted(interfaces, key=lambda fb: fb.type.upper()):
        lines = [HEADER + f"FUNCTION_BLOCK {fb.type}"]
        for section, pins in (("VAR_INPUT", fb.inputs), ("VAR_OUTPUT", fb.outputs)):
            if pins:
                lines.append(section)
                lines += [f"    {_declaration(fb, pin)};" for pin in pins.values()]
                lines.append("END_VAR")
        # matiec refuses an FB without variables or statements; this one is private and inert
        idle = _unused_name(fb, "PN_IDLE")
        lines += ["VAR", f"    {idle} : BOOL;", "END_VAR", f"{idle} := FALSE;", "END_FUNCTION_BLOCK\n"]
        parts.append("\n".join(lines))
    return "\n".join(parts)


def _declaration(fb, pin) -> str:
    if len(pin.pointees) > 1:
        raise Pn2plcError(f"FB type {fb.type}: pin {pin.name} is bound to instances of {' and '.join(pin.pointees)}; "
                          f"its stand-in would need a base type they all EXTEND, and IEC 61131-3 ed. 2 (matiec) "
                          f"has no inheritance: run this net with the embedded executor")
    return f"{pin.name} : {pin.concrete_type}"


def _unused_name(fb, name: str) -> str:
    taken = {key.upper() for key in (*fb.inputs, *fb.outputs)}
    candidate, n = name, 1
    while candidate.upper() in taken:
        n += 1
        candidate = f"{name}_{n}"
    return candidate
