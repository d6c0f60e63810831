"""Library-level checks: dependencies between specs, net instance parameters, the DFBs at run time."""


import pytest

from pn2plc import iec
from pn2plc.errors import Pn2plcError
from pn2plc.services.library import Library, bind_instances, codegen_catalog, default_folders

SERVICE = """\
name: {name}
{extra}
services:
  - name: GO
    steps: [{{name: {name}_RUN}}]
    transitions: [{{from: {name}_RUN, to: DONE}}]
"""


def folder_with(tmp_path, **files) -> Library:
    for name, text in files.items():
        (tmp_path / f"{name}.yaml").write_text(text)
    return Library([tmp_path] + default_folders())


def test_a_project_folder_overrides_and_extends_the_shipped_library(tmp_path):
    lib = folder_with(tmp_path, PUMPING=SERVICE.format(name="PUMPING", extra="dfb: {name: PTDEV, type: SILO}"))
    assert "PUMPING" in lib.names() and "SILO" in lib.names()
    assert [s.name for s in lib.closure(["PUMPING"])] == ["SUSPEND_AND_RESET", "SILO", "PUMPING"]


def test_file_must_be_named_after_its_type(tmp_path):
    lib = folder_with(tmp_path, WRONG=SERVICE.format(name="PUMPING", extra=""))
    with pytest.raises(Pn2plcError, match=r"named after its type \(PUMPING.yaml\)"):
        lib.spec("WRONG")


def test_unknown_dependency_is_located(tmp_path):
    lib = folder_with(tmp_path, PUMPING=SERVICE.format(name="PUMPING", extra="dfb: {name: PTDEV, type: PUMP_DEV}"))
    with pytest.raises(Pn2plcError) as info:
        lib.closure(["PUMPING"])
    assert "unknown function block type 'PUMP_DEV' (needed by PUMPING)" in str(info.value)
    assert str(info.value).startswith(str(tmp_path / "PUMPING.yaml") + ":1:1: function block 'PUMPING'")


def test_service_fb_cannot_extend_a_service_fb(tmp_path):
    lib = folder_with(tmp_path, MORE=SERVICE.format(name="MORE", extra="extends: FILLING"))
    with pytest.raises(Pn2plcError, match="cannot extend the service FB FILLING"):
        lib.closure(["MORE"])


def test_implemented_interfaces_need_their_methods(tmp_path):
    lib = folder_with(tmp_path,
                      I_PING=("name: I_PING\nkind: interface\nmethods:\n  - {name: Ping, return: BOOL}\n"),
                      DEV=("name: DEV\nimplements: [I_PING]\nbody: ''\n"),
                      DEV2=("name: DEV2\nimplements: [SILO]\nbody: ''\n"),
                      DEV3=("name: DEV3\nimplements: [I_PING]\nmethods:\n"
                            "  - {name: Ping, return: BOOL, body: 'Ping := TRUE;'}\nbody: ''\n"))
    with pytest.raises(Pn2plcError, match="implements I_PING but has no method Ping"):
        lib.closure(["DEV"])
    with pytest.raises(Pn2plcError, match="SILO is not an interface"):
        lib.closure(["DEV2"])
    interfaces, pous = lib.units(["DEV3"])
    assert [i.name for i in interfaces] == ["I_PING"] and [p.name for p in pous] == ["DEV3"]


def test_bind_instances_of_the_silo_net():
    lib = Library()
    bound = {b.name: b for b in bind_instances(lib, {
        "S1": {"type": "SILO"}, "S4": {"type": "SILO_WITH_MIXER_AND_HEATER"},
        "FIL4": {"type": "FILLING", "silo": "S4"}, "HEA4": {"type": "HEATING", "silo": "S4", "T_HEAT": 60.0},
        "MIX4": {"type": "MIXING", "silo": "S4", "T_MIX": "T#15s"}})}
    assert bound["FIL4"].assignments == (("PTSILO", "ADR(S4)"),)  # a derived silo is a SILO
    assert bound["HEA4"].assignments == (("PTSILO", "ADR(S4)"), ("T_HEAT", "60.0"))
    assert bound["MIX4"].assignments == (("PTSILO", "ADR(S4)"), ("T_MIX", "T#15s"))


@pytest.mark.parametrize("instances,message", [
    ({"H": {"type": "HEATING", "silo": "S1"}, "S1": {"type": "SILO"}},
     "silo: 'S1' is a SILO, but HEATING works on a SILO_WITH_MIXER_AND_HEATER"),
    ({"H": {"type": "HEATING"}}, "HEATING needs 'silo: <SILO_WITH_MIXER_AND_HEATER instance>'"),
    ({"H": {"type": "HEATING", "silo": "S9"}}, "silo: 'S9' is not an instance of this net"),
    ({"H": {"type": "HEATING", "silo": "S4", "T_MIX": 3}, "S4": {"type": "SILO_WITH_MIXER_AND_HEATER"}},
     "unknown parameter 'T_MIX' for HEATING; allowed: silo, T_HEAT"),
    ({"H": {"type": "BOILING"}}, "unknown function block type 'BOILING'"),
])
def test_bind_instances_errors(instances, message):
    with pytest.raises(Pn2plcError) as info:
        bind_instances(Library(), instances, file="net.yaml")
    assert message in str(info.value)
    assert str(info.value).startswith("net.yaml: instance 'H': ")


def test_codegen_catalog():
    catalog = codegen_catalog()
    assert catalog["MIXING"]["bindings"] == {"silo": "PTSILO"}
    assert catalog["MIXING"]["inputs"] == ["PTSILO", "INIT", "REQ_MIX", "T_MIX"]
    assert "NSERVICES" in catalog["FILLING"]["outputs"] and "SUSPEND_AND_RESET" not in catalog
    assert catalog["SILO_WITH_MIXER_AND_HEATER"]["inputs"] == ["EMPTY_LEVEL", "FULL_LEVEL", "INIT", "THERMOMETER"]


def test_device_fbs_at_run_time():
    from pn2plc.codegen.emit_st import emit
    from pn2plc.st import Runtime, load_project_text
    from pn2plc.st.ast import Project

    lib = Library()
    interfaces, pous = lib.units(["SILO_WITH_MIXER_AND_HEATER"], "st")
    B, R = iec.Elementary("BOOL"), iec.Elementary("REAL")
    prog = iec.Pou("DEV_BENCH", "program", (
        iec.VarList("VAR_INPUT", (iec.Variable("INIT", B), iec.Variable("THERMO", R), iec.Variable("WET", B))),
        iec.VarList("VAR", (iec.Variable("S", iec.Derived("SILO_WITH_MIXER_AND_HEATER")),
                            iec.Variable("C", R), iec.Variable("DRY", B)))),
        iec.StBody("S(INIT := INIT, THERMOMETER := THERMO, EMPTY_LEVEL := WET);\n"
                   "C := S.TEMPERATURE;\nDRY := S.END_EMPTY;"))
    files = emit(iec.Project("dev", (), pous + (prog,), interfaces))
    merged = Project()
    for name in sorted(files):
        merged.merge(load_project_text(files[name], name))
    rt = Runtime(merged, program="DEV_BENCH")
    rt.scan({"THERMO": 140.0, "WET": True})
    assert rt.read("C") == pytest.approx(60.0) and rt.read("DRY") is False
    rt.read("S.Set_Res(VALUE := TRUE)")
    rt.read("S.Set_In(VALUE := TRUE)")
    rt.scan({"WET": False})
    assert rt.read("S.NSERVICES") == 2 and rt.read("DRY") is True
    rt.scan({"INIT": True})
    assert rt.read("S.INITOK") is True and rt.read("S.RES") is False and rt.read("S.IN") is False
    assert rt.read("S.NSERVICES") == 0
    rt.scan({"INIT": False})
    assert rt.read("S.INITOK") is False
