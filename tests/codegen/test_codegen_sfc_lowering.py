"""SFC -> ST lowering (the st target): the lowered chart runs exactly like the
runtime's SFC engine runs the same chart from the PLCopen XML."""

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from tests.codegen.codegen_oop_sample import sample_project
from tests.codegen.codegen_tscheck import problems
from pn2plc import iec
from pn2plc.codegen.emit_st import pou_text
from pn2plc.codegen.emit_xml import emit
from pn2plc.errors import Pn2plcError

BOOL, INT = iec.Elementary("BOOL"), iec.Elementary("INT")
INPUTS = ("i1", "i2", "i3")
OUTPUTS = ("o1", "o2", "o3")


@st.composite
def charts(draw):
    n = draw(st.integers(2, 4))
    names = [f"S{k}" for k in range(n)]
    conds = st.sampled_from(["i1", "i2", "NOT i1", "i1 AND i3", "i2 OR i3", "TRUE", "NOT i2 AND NOT i3",
                             "o1", "S0.X"])
    quals = st.sampled_from(["N", "N", "S", "R", "P", "P0", "L", "D"])
    targets = st.sampled_from(list(OUTPUTS) + ["A1", "A2"])
    steps = []
    for k, name in enumerate(names):
        acts = []
        for _ in range(draw(st.integers(0, 3))):
            q = draw(quals)
            acts.append(iec.SfcAction(draw(targets), q, draw(st.sampled_from(["T#20ms", "T#50ms"]))
                                      if q in ("L", "D") else None))
        steps.append(iec.SfcStep(name, initial=k == 0, actions=tuple(acts)))
    transitions = []
    for k, name in enumerate(names):
        chain = names[(k + 1) % n]
        outs = [chain] + [draw(st.sampled_from(names)) for _ in range(draw(st.integers(0, 1)))]
        for target in outs:
            transitions.append(iec.SfcTransition(name, target, draw(conds)))
    variables = tuple(iec.Variable(v, BOOL) for v in INPUTS + OUTPUTS) + (
        iec.Variable("c1", INT), iec.Variable("c2", INT))
    actions = (iec.Action("A1", iec.StBody("c1 := c1 + 1;")), iec.Action("A2", iec.StBody("c2 := c2 + 2;")))
    pou = iec.Pou("CHART", "program", (iec.VarList("VAR", variables),),
                  iec.SfcBody(tuple(steps), tuple(transitions)), actions=actions)
    rows = draw(st.lists(st.tuples(*[st.booleans()] * 3), min_size=1, max_size=40))
    return pou, rows


def _run(text_or_xml, pou, rows):
    from pn2plc.st import Runtime, load_project_text

    rt = Runtime(load_project_text(text_or_xml), program="CHART", dt_ms=10)
    trace = []
    for row in rows:
        for name, value in zip(INPUTS, row):
            rt.write(name, value)
        rt.scan({})
        trace.append(tuple(rt.read(v) for v in OUTPUTS + ("c1", "c2")))
    return trace


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(charts())
def test_lowered_sfc_runs_like_the_sfc_engine(case):
    pou, rows = case
    xml = emit(iec.Project("c", (), (pou,)), vendor=False, creation="2000-01-01T00:00:00").decode()
    text = pou_text(pou)
    if "\nACTION " not in text:  # an action no step uses stays an ACTION block, which the grammar lacks
        assert problems(text) == []
    assert _run(text, pou, rows) == _run(xml, pou, rows)


def test_sample_sfc_lowers_and_parses():
    text = pou_text(sample_project().pou("SEQUENCE"))
    assert problems(text) == []
    assert "SFC_X_Init : BOOL := TRUE;" in text and "END_ACTION" not in text


def test_unsupported_qualifier_is_refused():
    body = iec.SfcBody((iec.SfcStep("A", initial=True, actions=(iec.SfcAction("x", "SD", "T#1s"),)),), ())
    pou = iec.Pou("P", "program", (iec.VarList("VAR", (iec.Variable("x", BOOL),)),), body)
    with pytest.raises(Pn2plcError, match="SD has no ST lowering"):
        pou_text(pou)
