"""``--target plcopen``: plain PLCopen TC6 v2.01 XML, no vendor data, no OOP.

What IEC 61131-3 ed. 2 compilers such as matiec (Beremiz, OpenPLC) accept: ed. 3
references (``REF``, ``REF_TO``) that the program assigns every scan (matiec has
no reference initialisers), one TON per timed transition (no arrays of FB
instances), standard FB pins spelled the standard's way. ``instances`` holds one
configuration (a resource, a task of interval ``--dt``, the program instance), so
that Beremiz's generator emits a complete program from the XML alone.

Bindings stay references (``bindings = "pointer"``), not VAR_IN_OUT: matiec's
iec2c (6bb2c33) crashes on an FB instance passed as VAR_IN_OUT as it does on
``REF()``, so the in_out form would not compile on Beremiz's route either, and a
VAR_IN_OUT has one type, while a ``REF_TO SILO`` pin takes the silo net's
SILO and SILO_WITH_MIXER_AND_HEATER alike where the importer has EXTENDS."""

from __future__ import annotations

from pn2plc.codegen.targets.base import CONFIGURATION_NAMES, Target, configuration_of, register


@register
class Plcopen(Target):
    name = "plcopen"
    help = "portable PLCopen TC6 XML (flat style only; Beremiz, OpenPLC, other TC6 importers)"
    oop = False
    pointer_operator = "REF"
    pointer_type = "REF_TO"
    pointer_initialisers = False
    fb_arrays = False
    vendor_pins = False
    service_form = None
    container = "xml"
    configuration = True  # Beremiz's generator emits a complete program only with one
    reserved = tuple(CONFIGURATION_NAMES.values())
    # Siemens TIA Portal's limit for a block name with its namespace (SIMATIC AX "AX2TIA" manual,
    # "Maximum name length for namespace and blocks"; TIA Portal tag names allow 128), the smallest
    # documented by a current vendor; pn2plc has no source for older tools' smaller limits.
    identifier_limit = 125

    @classmethod
    def emit(cls, project, plan, options):
        from pn2plc.codegen.emit_xml import emit
        from pn2plc.codegen.generate import creation_datetime
        from pn2plc.codegen.names import file_stem

        data = emit(project, vendor=False, creation=creation_datetime(options),
                    product_version=options.product_version, configuration=configuration_of(plan, options))
        name = f"{file_stem(project.name)}.xml"
        return {name: data}, name, 1
