"""The SFC body (codesys target) and its ST translation (st target) of every
service FB in the library give identical traces on random scan sequences."""

from functools import lru_cache

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.services.harness import bench_project, emit_files, library, observed

SERVICE_TYPES = [n for n in library().names() if library().spec(n).kind == "service"]


@lru_cache(maxsize=None)
def compiled(type_name, form, always):
    from pn2plc.st import load_project_text
    from pn2plc.st.ast import Project
    from pn2plc.st.runtime import CompiledProject

    files = emit_files(bench_project(type_name, form, always=always), form)
    merged = Project()
    for name in sorted(files):
        merged.merge(load_project_text(files[name].decode("utf-8"), name))
    return CompiledProject(merged)


def scan_inputs(type_name):
    spec = library().spec(type_name)
    sensors, _outs = library().field_io(spec.dfb.type)
    rare = st.sampled_from([False] * 7 + [True])
    fields = {s.request: rare for s in spec.services}
    fields["SUSPEND"] = st.sampled_from([False] * 11 + [True])
    fields["RESET"] = st.sampled_from([False] * 5 + [True])
    for name, type_text in sensors:
        if type_text == "BOOL":
            fields[f"S_{name}"] = st.booleans()
        else:
            fields[f"S_{name}"] = st.sampled_from([50.0, 68.0, 139.0, 140.0, 141.0, 212.0])  # around 60 C
    return st.fixed_dictionaries(fields)


def run(type_name, form, always, sequence, data):
    from pn2plc.st import Runtime

    rt = Runtime(compiled(type_name, form, always), program="BENCH")
    for name, value in data.items():
        rt.write(name, value)
    spec = library().spec(type_name)
    paths = observed(spec, library().field_io(spec.dfb.type)[1])
    trace = []
    for inputs in sequence:
        rt.scan(inputs)
        trace.append(tuple(rt.read(p) for p in paths))
    return trace


@pytest.mark.parametrize("type_name", SERVICE_TYPES)
@settings(max_examples=25)
@given(data=st.data())
def test_sfc_and_st_forms_give_identical_traces(type_name, data):
    sequence = data.draw(st.lists(scan_inputs(type_name), min_size=1, max_size=80))
    always = data.draw(st.booleans())
    params = {"D_T_MIX": data.draw(st.sampled_from([0, 10, 50, 120]))} if type_name == "MIXING" else {}
    assert run(type_name, "sfc", always, sequence, params) == run(type_name, "st", always, sequence, params)


def test_service_types_cover_the_shipped_libraries():
    assert SERVICE_TYPES == ["EMPTYING", "FILLING", "HEATING", "MIXING", "WH_CONVEYOR", "WH_DIVERTER",
                             "WH_ELEVATOR", "WH_INPUT", "WH_STORAGE"]




SAFE_WHILE_SUSPENDED = {"FILLING": "S.IN", "EMPTYING": "S.OUT", "HEATING": "S.RES", "MIXING": "S.MIX"}


@pytest.mark.parametrize("type_name", sorted(SAFE_WHILE_SUSPENDED))
@settings(max_examples=25)
@given(data=st.data())
def test_ecsfc_invariants_on_random_traces(type_name, data):
    sequence = data.draw(st.lists(scan_inputs(type_name), min_size=1, max_size=80))
    params = {"D_T_MIX": 50} if type_name == "MIXING" else {}
    spec = library().spec(type_name)
    paths = observed(spec, library().field_io(spec.dfb.type)[1])
    trace = [dict(zip(paths, row)) for row in run(type_name, "st", False, sequence, params)]
    oks = [f"F.{s.completion}" for s in spec.services]
    safe = SAFE_WHILE_SUSPENDED[type_name]
    for k, row in enumerate(trace):
        assert row["F.NSERVICES"] in (0, 1)
        assert row["F.NSERVICES"] == (1 if row["F.SERVICE"] else 0)
        assert sum(row[o] for o in oks) <= 1
        for o in oks:
            if row[o]:
                assert k + 1 == len(trace) or not trace[k + 1][o], "a completion lasts one scan"
                assert row["F.NSERVICES"] == 1  # the FB is called once more to end the pulse
        if row["F.SUSPENDED"]:
            assert row[safe] is False, "suspended: the field output is safe"
        if row["SUSPEND_DONE"]:
            assert row[safe] is False, "safe in the very scan of the suspension"


@pytest.mark.parametrize("type_name", SERVICE_TYPES[:1])
@settings(max_examples=10)
@given(data=st.data())
def test_generic_sfc_lowering_agrees_with_the_ecsfc_translation(type_name, data):
    """A third form: the SFC body lowered to ST by the st emitter."""
    from pn2plc.st import Runtime, load_project_text
    from pn2plc.st.ast import Project

    files = emit_files(bench_project(type_name, "sfc"), "st")  # SFC body, st target: generic lowering
    merged = Project()
    for name in sorted(files):
        merged.merge(load_project_text(files[name].decode("utf-8"), name))
    sequence = data.draw(st.lists(scan_inputs(type_name), min_size=1, max_size=60))
    spec = library().spec(type_name)
    paths = observed(spec, library().field_io(spec.dfb.type)[1])
    rt = Runtime(merged, program="BENCH")
    lowered = []
    for inputs in sequence:
        rt.scan(inputs)
        lowered.append(tuple(rt.read(p) for p in paths))
    assert lowered == run(type_name, "st", False, sequence, {})
