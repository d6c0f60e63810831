"""``--target iec``: one plain IEC 61131-3 .st file that a standard compiler takes as it is.

The flat style in ed. 2 plus only the ed. 3 pieces matiec (the compiler of
Beremiz and OpenPLC) accepts, in this order (the README describes it):

1. the project header comment;
2. enumerated types the external FB types' parameters need, then one ed. 2
   stand-in per external FB type (:mod:`pn2plc.codegen.stand_ins`), each
   after the line ``(* pn2plc stand-in: ... *)``; mapping.json lists them in
   ``stand_ins`` so a build can put the real FB types in their place;
3. the program ``<NET>_COORDINATION``;
4. ``CONFIGURATION PN_CONFIGURATION``, ``RESOURCE PN_RESOURCE ON PLC``,
   ``TASK PN_TASK(INTERVAL := <--dt>, PRIORITY := 0)`` and the program instance
   ``PN_PROGRAM`` (matiec names it ``PN_RESOURCE__PN_PROGRAM`` in C).

Standard FBs (TON, CTU ...) are the compiler's own; statements print as on the
other targets. Pointer bindings are refused:
ed. 2 has no pointers, and matiec's C generator (checked with the 2024-10
snapshot, 6bb2c33) crashes on ``REF()`` of an FB instance and on an FB instance
passed as a VAR_IN_OUT alike, so neither binding form (``bindings``) compiles there.
"""

from __future__ import annotations

from dataclasses import replace

from pn2plc.codegen.targets.base import configuration_of, register
from pn2plc.codegen.targets.plcopen import Plcopen
from pn2plc.errors import ModelError


@register
class Iec(Plcopen):
    """The plcopen target's dialect (ed. 2, REF_TO, one TON per timer, a configuration), as one .st file."""

    name = "iec"
    help = "one plain IEC 61131-3 .st file with its configuration (flat style only; matiec compiles it)"
    container = "st-file"
    identifier_limit = None  # matiec documents none

    @classmethod
    def check_plan(cls, plan) -> None:
        for inst in plan.instances:
            if inst.pointers:
                pin, target = next(iter(inst.pointers.items()))
                raise ModelError(f"the iec target cannot bind pointer pin {pin} of instance {inst.original} to "
                                 f"{target}: IEC 61131-3 ed. 2 has no pointers, and matiec's iec2c crashes both on "
                                 f"REF() of an FB instance and on an FB instance passed as VAR_IN_OUT; use --target "
                                 f"plcopen or st",
                                 element=f"instance '{inst.original}'")

    @classmethod
    def stand_ins(cls, plan) -> dict:
        from pn2plc.codegen.stand_ins import stand_in_texts

        return stand_in_texts(plan, cls.name)

    @classmethod
    def emit(cls, project, plan, options):
        from pn2plc.codegen.emit_st import header_block, pou_text
        from pn2plc.codegen.names import file_stem
        from pn2plc.codegen.render import datatype_view, pou_view, render

        parts = [header_block(project.header)] if project.header else []
        parts += [render("st/datatype.st.j2", dt=datatype_view(dt), header="") for dt in project.data_types]
        parts += list(cls.stand_ins(plan).values())
        program = None
        for pou in project.pous:
            if pou.name == plan.program:
                program = replace(pou, comment=None)  # the header is the file's, said once at the top
                continue
            parts.append(pou_text(pou).rstrip("\n"))
        before = "\n".join(parts + [""])
        marked = render("st/pou.st.j2", p=pou_view(program, body="\0"), header="")
        first_line = before.count("\n") + marked[:marked.index("\0")].count("\n") + 1
        parts.append(pou_text(program).rstrip("\n"))
        parts.append(configuration_text(configuration_of(plan, options)))
        name = f"{file_stem(project.name)}.st"
        return {name: ("\n".join(parts) + "\n").encode("utf-8")}, name, first_line

    @classmethod
    def warnings(cls, plan) -> tuple:
        from pn2plc.codegen.stand_ins import MARK as STAND_IN_MARK
        from pn2plc.native.matiec_limits import zero_delay_warning

        late = zero_delay_warning(plan.net)
        return (() if late is None else (late,)) + tuple(
            f"FB type {name} is an interface-only stand-in in the iec file (it drives no output): "
            f"put the real FB type in its place before the program runs a machine"
            for name, text in cls.stand_ins(plan).items() if text.startswith(STAND_IN_MARK))

    @classmethod
    def mapping_extra(cls, plan, options) -> dict:
        return {**super().mapping_extra(plan, options), "stand_ins": list(cls.stand_ins(plan))}


def configuration_text(c: dict) -> str:
    return "\n".join([f"CONFIGURATION {c['configuration']}",
                      f"    RESOURCE {c['resource']} ON PLC",
                      f"        TASK {c['task']}(INTERVAL := {c['interval']}, PRIORITY := 0);",
                      f"        PROGRAM {c['instance']} WITH {c['task']} : {c['program']};",
                      "    END_RESOURCE",
                      "END_CONFIGURATION"])
