"""Writing net.yaml is lossless and deterministic; the shipped schema is valid and documented."""

from __future__ import annotations

import re
from pathlib import Path

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from strategies import nets as shared_nets

from pn2plc.io import dump_net_yaml, load_net, net_schema, parse_net_yaml, save_net
from pn2plc.io.yamldoc import load_yaml_text
from pn2plc.model import (
    CONTROLLABLE,
    MONITOR,
    TIMED,
    UNCONTROLLABLE,
    Constraint,
    PetriNet,
    Place,
    Transition,
    parse_constraint_text,
)

# Names people should be able to use, and names that attack the writer: YAML
# indicators, words YAML 1.1 reads as booleans/null/numbers, comment closers,
# quotes, line breaks YAML folds (NEL, LS, PS), a BOM, control characters.
TRICKY = ["a b", "it's", '"q"', "*)", "(*", "yes", "No", "on", "~", "null", "1", "0x1F", "1:30", "1e3", ".inf",
          "- x", "? k", ": v", "#c", "a #c", "&a", "*a", "!t", "%d", "@x", "`b", "{x}", "[y]", "a,b", "<<",
          "=", "  lead", "trail ", "\t", "line\nbreak", "\x85", "\u2028", "\u2029", "\ufeff", "\x07", "\x7f",
          "é", "名前", "🙂", "Ä_1", "2001-01-01", "---", "...", "\\", "'", '"']
names = st.one_of(st.sampled_from(TRICKY), st.text(min_size=1, max_size=10),
                  st.from_regex(r"[A-Za-z_][A-Za-z0-9_.]{0,8}", fullmatch=True))
# Constraint text is split on blanks and + - * < > = ( ): such names cannot appear in it.
_CONSTRAINT_NAME = re.compile(r"[^\s+\-*<>=()]+\Z")
labels = st.none() | st.text(max_size=8) | st.sampled_from(TRICKY)
scalars = (st.none() | st.booleans() | st.integers(-10**12, 10**12)
           | st.floats(allow_nan=False, allow_infinity=True) | st.text(max_size=8) | st.sampled_from(TRICKY))
free_form = st.recursive(scalars, lambda inner: st.lists(inner, max_size=3)
                         | st.dictionaries(st.text(max_size=6) | st.sampled_from(TRICKY), inner, max_size=3),
                         max_leaves=8)


def _in_constraint_text(name: str) -> bool:
    if not _CONSTRAINT_NAME.match(name) or re.fullmatch(r"\d+(\.\d*)?", name):
        return False
    try:
        return parse_constraint_text(f"{name} <= 1") == ({name: 1}, 1)
    except ValueError:
        return False


@st.composite
def nets(draw):
    all_names = draw(st.lists(names, min_size=1, max_size=9, unique=True))
    split = draw(st.integers(1, len(all_names)))
    place_names, transition_names = all_names[:split], all_names[split:]
    constraint_names = draw(st.lists(names, max_size=2, unique=True))
    places = []
    for name in place_names:
        kind = draw(st.sampled_from(["plant", "plant", MONITOR]))
        if kind == MONITOR:
            switch = draw(st.none() | names)
            low = -5 if switch else 0
            places.append(Place(name, draw(st.integers(low, 5)), MONITOR, switch,
                                draw(st.none() | st.sampled_from(constraint_names or ["c"])), draw(labels)))
        else:
            places.append(Place(name, draw(st.integers(0, 10**9)), label=draw(labels)))
    arcs = st.dictionaries(st.sampled_from(place_names), st.integers(1, 10**6), max_size=3)
    transitions = []
    for index, name in enumerate(transition_names):
        kind = draw(st.sampled_from([CONTROLLABLE, UNCONTROLLABLE, TIMED]))
        fields = dict(name=name, kind=kind, pre=draw(arcs), post=draw(arcs), label=draw(labels),
                      priority=draw(st.none() | st.just(index) | st.integers(-3, 20)),
                      observable=draw(st.booleans()))
        if kind == CONTROLLABLE:
            request = draw(st.none() | names | st.lists(names, min_size=2, max_size=3, unique=True))
            fields.update(guard=draw(st.none() | names), request=request)
        elif kind == UNCONTROLLABLE:
            event = draw(st.none() | names)
            signal = draw(st.none() | st.just(event) | names) if event is None else draw(st.none() | st.just(event))
            fields.update(event=event, signal=signal, edge=draw(st.sampled_from(["rising", "level"])))
        else:
            fields.update(delay_ms=draw(st.integers(0, 2**32 - 1)))
        transitions.append(Transition(**fields))
    usable = [p for p in place_names if _in_constraint_text(p)]
    constraints = []
    for name in constraint_names:
        if not usable:
            break
        coeffs = draw(st.dictionaries(st.sampled_from(usable), st.integers(-4, 4).filter(bool), min_size=1,
                                      max_size=3))
        c = Constraint(name, coeffs, draw(st.integers(-5, 5)), draw(st.none() | names))
        constraints.append(Constraint(c.name, c.coeffs, c.bound, c.switch, text=c.describe()))
    # a monitor of a declared constraint is switched like it (the model checks that)
    switch_of = {c.name: c.switch for c in constraints}
    places = [Place(p.name, p.marking if (p.marking >= 0 or switch_of[p.constraint]) else 0, p.kind,
                    switch_of[p.constraint], p.constraint, p.label) if p.constraint in switch_of else p
              for p in places]
    instances = draw(st.dictionaries(names, st.dictionaries(names, free_form, max_size=3), max_size=3))
    return PetriNet(name=draw(names), places=places, transitions=transitions, constraints=constraints,
                    instances=instances)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets())
def test_dump_then_load_gives_the_same_net(net):
    text = dump_net_yaml(net)
    again = parse_net_yaml(text, "net.yaml")
    assert again == net
    assert dump_net_yaml(again) == text  # canonical: a second pass changes nothing


@settings(max_examples=100, deadline=None)
@given(shared_nets())
def test_the_nets_of_the_scan_tests_round_trip(net):
    assert parse_net_yaml(dump_net_yaml(net)) == net


@settings(max_examples=60, deadline=None)
@given(nets())
def test_the_written_file_passes_the_published_schema(net):
    data = load_yaml_text(dump_net_yaml(net), lenient_under=("instances",)).data
    jsonschema.Draft202012Validator(net_schema()).validate(data)


def test_save_and_load_through_files(tmp_path):
    net = parse_net_yaml("""\
name: cell
places:
  - {name: a, marking: 2, label: p1}
  - {name: mon, marking: 0, kind: monitor, constraint: c, switch: EN}
transitions:
  - {name: t1, pre: {a: 1}, post: {mon: 1}, priority: 7}
  - {name: t2, kind: timed, delay: T#250ms, pre: {mon: 1}, post: {a: 1}}
constraints:
  - {name: c, expr: "2*a - mon >= -3", switch: EN}
instances:
  FB: {type: X}
""")
    path = tmp_path / "out" / "net.yaml"
    save_net(net, path)
    assert load_net(path) == net
    text = path.read_text(encoding="utf-8")
    assert "delay: T#250ms" in text
    assert "priority: 7" in text
    assert "2*a - mon >= -3" in text  # the constraint keeps the author's text
    assert sorted(p.name for p in path.parent.iterdir()) == ["net.yaml"]
    first = path.read_bytes()
    save_net(load_net(path), path)
    assert path.read_bytes() == first


def test_priorities_are_written_only_where_they_differ_from_the_index():
    net = PetriNet("n", [Place("a")], [Transition("t0", priority=0), Transition("t1", priority=5),
                                      Transition("t2")])
    text = dump_net_yaml(net)
    assert text.count("priority") == 1 and "priority: 5" in text


def test_the_canonical_layout():
    net = PetriNet("silo", [Place("S1_idle", 1, label="p1"), Place("S1_busy")],
                   [Transition("REQ", pre={"S1_idle": 1}, post={"S1_busy": 1}, request="FIL1.REQ_FILL"),
                    Transition("END", kind=UNCONTROLLABLE, pre={"S1_busy": 1}, post={"S1_idle": 1},
                               event="FIL1.FILLOK")],
                   instances={"FIL1": {"type": "FILLING"}})
    assert dump_net_yaml(net) == """\
name: silo
places:
  - {name: S1_idle, marking: 1, label: p1}
  - {name: S1_busy, marking: 0}
transitions:
  - name: REQ
    kind: controllable
    pre: {S1_idle: 1}
    post: {S1_busy: 1}
    request: FIL1.REQ_FILL
  - name: END
    kind: uncontrollable
    pre: {S1_busy: 1}
    post: {S1_idle: 1}
    event: FIL1.FILLOK
instances:
  FIL1: {type: FILLING}
"""


def test_a_constraint_whose_text_disagrees_is_written_from_its_coefficients():
    net = PetriNet("n", [Place("a"), Place("b")], [],
                   constraints=[Constraint("c", {"a": 1, "b": 2}, 3, text="stale text")])
    again = parse_net_yaml(dump_net_yaml(net))
    assert dict(again.constraints[0].coeffs) == {"a": 1, "b": 2} and again.constraints[0].bound == 3
    assert again.constraints[0].text == "a + 2*b <= 3"


def test_long_names_round_trip():
    name = "x" * 300 + " y"
    net = PetriNet("n", [Place(name, 1)], [Transition("t", pre={name: 1})])
    assert parse_net_yaml(dump_net_yaml(net)) == net


def test_the_schema_is_a_valid_documented_draft_2020_12_schema():
    schema = net_schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)

    def walk(node, path):
        if isinstance(node, dict):
            if node.get("type") == "object" and "properties" in node:
                assert "additionalProperties" in node, path  # unknown keys are decided, never open by accident
                for key, sub in node["properties"].items():
                    target = schema["$defs"][sub["$ref"].split("/")[-1]] if "$ref" in sub else {}
                    assert "description" in sub or "description" in target, f"{path}/{key} has no description"
            for key, sub in node.items():
                walk(sub, f"{path}/{key}")
        elif isinstance(node, list):
            for i, sub in enumerate(node):
                walk(sub, f"{path}/{i}")

    walk(schema, "#")
    assert schema["description"]


@pytest.mark.parametrize("text", [
    "places: [{name: a}]\ntransitions: []\n",
    "places: [a]\ntransitions: []\npre: [[]]\npost: [[]]\n",
])
def test_the_schema_accepts_both_styles(text):
    jsonschema.Draft202012Validator(net_schema()).validate(load_yaml_text(text).data)


# The examples' nets (their cells and layouts are read by tests/cell and tests/warehouse).
EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("**/net.yaml"))
assert len(EXAMPLES) >= 2, EXAMPLES


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.parent.name + "/" + p.name for p in EXAMPLES])
def test_the_shipped_examples_load_and_round_trip(path):
    net = load_net(path)
    assert parse_net_yaml(dump_net_yaml(net)) == net
