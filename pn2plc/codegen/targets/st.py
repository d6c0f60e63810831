"""``--target st``: one .st file per POU, data type and interface (CODESYS-flavoured ST)."""

from __future__ import annotations

from pn2plc.codegen.targets.base import Target, register


@register
class St(Target):
    name = "st"
    help = "one .st file per POU (CODESYS-flavoured ST, service FBs lowered to ST)"

    @classmethod
    def emit(cls, project, plan, options):
        from pn2plc.codegen.emit_st import body_offset, emit

        files = {k: v.encode("utf-8") for k, v in emit(project).items()}
        return files, f"{plan.program}.st", body_offset(project.pou(plan.program), project.header)
