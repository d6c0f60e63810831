"""An IEC project using every construct the codesys emitter can write
(interfaces with EXTENDS, FB with EXTENDS and IMPLEMENTS, methods with access
modifiers, a property with GET and SET, POINTER TO, an action, an SFC program
with a divergence, a jump and timed actions)."""

from pn2plc import iec

BOOL, INT, DINT = iec.Elementary("BOOL"), iec.Elementary("INT"), iec.Elementary("DINT")


def sample_project() -> iec.Project:
    i_base = iec.Interface("I_BASE", methods=(iec.Method("reset"),))
    i_service = iec.Interface(
        "I_SERVICE", extends=("I_BASE",),
        methods=(iec.Method("start", (iec.VarList("VAR_INPUT", (iec.Variable("speed", INT),)),), None, BOOL),),
        properties=(iec.Property("Busy", BOOL),))
    base = iec.Pou("BASE_FB", "functionBlock",
                   (iec.VarList("VAR_OUTPUT", (iec.Variable("DONE", BOOL),)),), iec.StBody(""),
                   implements=("I_BASE",),
                   methods=(iec.Method("reset", body=iec.StBody("DONE := FALSE;")),))
    svc = iec.Pou(
        "SERVICE_FB", "functionBlock",
        (iec.VarList("VAR_INPUT", (iec.Variable("PTDATA", iec.Pointer(iec.Derived("BASE_FB"))),
                                   iec.Variable("REQ", BOOL))),
         iec.VarList("VAR", (iec.Variable("running", BOOL), iec.Variable("level", INT, "3", "set point")))),
        iec.StBody("IF REQ THEN\n    running := start(speed := level);\nEND_IF;"),
        extends="BASE_FB", implements=("I_SERVICE", "I_OTHER"),
        methods=(iec.Method("start", (iec.VarList("VAR_INPUT", (iec.Variable("speed", INT),)),),
                            iec.StBody("start := speed > 0;\nPTDATA^.reset();"), BOOL),
                 iec.Method("helper", (), iec.StBody("level := level + 1;"), None, access="PRIVATE")),
        properties=(iec.Property("Busy", BOOL, get_body=iec.StBody("Busy := running;"),
                                 set_body=iec.StBody("running := Busy;"), has_set=True),),
        actions=(iec.Action("A_Stop", iec.StBody("running := FALSE;")),))
    itf_user = iec.Interface("I_OTHER")
    sfc = iec.Pou(
        "SEQUENCE", "program",
        (iec.VarList("VAR", (iec.Variable("go", BOOL), iec.Variable("stop", BOOL),
                             iec.Variable("lamp", BOOL), iec.Variable("horn", BOOL))),),
        iec.SfcBody(
            steps=(iec.SfcStep("Init", initial=True),
                   iec.SfcStep("Run", actions=(iec.SfcAction("lamp"), iec.SfcAction("horn", "L", "T#2s"))),
                   iec.SfcStep("Halt", actions=(iec.SfcAction("A_Off"),))),
            transitions=(iec.SfcTransition("Init", "Run", "go"),
                         iec.SfcTransition("Run", "Halt", "stop AND NOT go"),
                         iec.SfcTransition("Run", "Init", "NOT go"),
                         iec.SfcTransition("Halt", "Init", "TRUE"))),
        actions=(iec.Action("A_Off", iec.StBody("lamp := FALSE;")),))
    alias = iec.AliasType("LEVEL_T", DINT)
    record = iec.StructType("RECORD_T", (iec.Variable("a", INT, "1"), iec.Variable("p", iec.Pointer(INT))))
    return iec.Project("sample", (alias, record), (base, svc, sfc), (i_base, i_service, itf_user), "sample header")
