"""A test bench PROGRAM around one service FB, emitted and loaded like any project.

``bench(type_name, form)`` returns a Runtime running ``BENCH``: it owns the
device FB the service FB points to (``S``) and the service FB (``F``). Its
inputs drive everything a coordination program or an HMI could: the request
inputs (same names as the FB's), the device's sensor inputs (``S_<port>``),
data inputs (``D_<name>``), and ``SUSPEND``/``RESET`` which call the
SUSPEND_AND_RESET methods. ``F`` is called event-based, as the coordination
program calls it (``always=True``: in every scan).
"""

from __future__ import annotations

from pn2plc import iec
from pn2plc.services.build import parse_type
from pn2plc.services.library import Library

BOOL = iec.Elementary("BOOL")
_LIB = None


def library() -> Library:
    global _LIB
    if _LIB is None:
        _LIB = Library()
    return _LIB


def bench_project(type_name: str, form: str, *, always: bool = False, spec=None,
                  device: str | None = None) -> iec.Project:
    lib = library()
    custom = spec is not None  # a spec built in the test, not from the library
    spec = spec or lib.spec(type_name)
    device = device or spec.dfb.type
    interfaces, pous = lib.units([device, "SUSPEND_AND_RESET"] + ([] if custom else [spec.name]), form=form)
    if custom:
        from pn2plc.services.build import build_pou

        pous = pous + (build_pou(spec, form),)
    sensor_in, _outs = lib.field_io(device)
    inputs = [iec.Variable(s.request, BOOL) for s in spec.services]
    inputs += [iec.Variable(f"S_{name}", parse_type(t)) for name, t in sensor_in]
    inputs += [iec.Variable(f"D_{v.name}", parse_type(v.type), v.initial) for v in spec.data]
    inputs += [iec.Variable("SUSPEND", BOOL), iec.Variable("RESET", BOOL)]
    local = [iec.Variable("S", iec.Derived(device)),
             iec.Variable("F", iec.Derived(spec.name), f"({spec.dfb.name} := ADR(S))"),
             iec.Variable("SUSPEND_DONE", BOOL), iec.Variable("RESET_DONE", BOOL)]
    lines = [f"S.{name} := S_{name};" for name, _t in sensor_in]
    lines += [f"F.{v.name} := D_{v.name};" for v in spec.data]
    lines += ["SUSPEND_DONE := FALSE;", "RESET_DONE := FALSE;",
              "IF SUSPEND THEN", "  SUSPEND_DONE := F.Suspend();", "END_IF;",
              "IF RESET THEN", "  RESET_DONE := F.Reset();", "END_IF;"]
    args = ", ".join(f"{s.request} := {s.request}" for s in spec.services)
    if always:
        lines.append(f"F({args});")
    else:
        cond = " OR ".join([s.request for s in spec.services] + ["F.NSERVICES > 0"])
        lines += [f"IF {cond} THEN", f"  F({args});", "END_IF;"]
    program = iec.Pou("BENCH", "program", (iec.VarList("VAR_INPUT", tuple(inputs)),
                                           iec.VarList("VAR", tuple(local))), iec.StBody("\n".join(lines)))
    return iec.Project("bench", (), tuple(pous) + (program,), tuple(interfaces))


def emit_files(project: iec.Project, form: str) -> dict:
    if form == "st":
        from pn2plc.codegen.emit_st import emit

        return {k: v.encode("utf-8") for k, v in emit(project).items()}
    from pn2plc.codegen.emit_xml import emit

    return {"bench.xml": emit(project, vendor=True, creation="2000-01-01T00:00:00")}


def bench(type_name: str, form: str, **options):
    from pn2plc.st import Runtime, load_project_text
    from pn2plc.st.ast import Project

    files = emit_files(bench_project(type_name, form, **options), form)
    merged = Project()
    for name in sorted(files):
        merged.merge(load_project_text(files[name].decode("utf-8"), name))
    return Runtime(merged, program="BENCH", dt_ms=10)


def observed(spec, device_outputs) -> list[str]:
    """The paths a trace records: FB outputs, flags and the device's actuators."""
    paths = [f"F.{s.completion}" for s in spec.services] + ["F.NSERVICES", "F.SERVICE", "F.SUSPENDED",
                                                            "SUSPEND_DONE", "RESET_DONE"]
    paths += [f"S.{name}" for name, _t in device_outputs]
    return paths
