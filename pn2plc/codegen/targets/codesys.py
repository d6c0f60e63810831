"""``--target codesys``: one PLCopen XML file as CODESYS writes it (tc6_0200, 3S vendor data)."""

from __future__ import annotations

from pn2plc.codegen.targets.base import Target, register


@register
class Codesys(Target):
    name = "codesys"
    help = "CODESYS PLCopen XML (OOP extensions, SFC service FBs)"
    service_form = "sfc"
    container = "xml"
    # identifier_limit None: CODESYS Development System help, "Identifier Designation": "The length
    # of an identifier is unlimited" (Beckhoff TwinCAT 3 PLC, "Identifier", says the same).

    @classmethod
    def emit(cls, project, plan, options):
        from pn2plc.codegen.emit_xml import emit
        from pn2plc.codegen.generate import creation_datetime
        from pn2plc.codegen.names import file_stem

        data = emit(project, vendor=True, creation=creation_datetime(options),
                    product_version=options.product_version)
        name = f"{file_stem(project.name)}.xml"
        return {name: data}, name, 1
