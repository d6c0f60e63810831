"""Code people read on a machine: no IF with an empty THEN, the project header said once,
the marking and the faults by name.

The emitted files are read back with pn2plc.st's own parser (an independent reader of
the text, not the printer that wrote it)."""

from __future__ import annotations

import dataclasses
import html

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pn2plc.codegen import generate
from pn2plc.model import PetriNet, Place, Transition
from pn2plc.st import ast as A
from pn2plc.st.loader import load_project_text
from tests.codegen.regen_golden import VARIANTS, cases
from tests.strategies import nets

ROUTES = (("codesys", "oop", "static"), ("plcopen", "flat", "static"), ("st", "flat", "static"),
          ("st", "oop", "static"), ("st", "oop", "dynamic"), ("iec", "flat", "static"))


def nodes(value):
    """Every syntax-tree node below ``value`` (dataclasses, lists, tuples, dicts)."""
    stack = [value]
    while stack:
        item = stack.pop()
        if dataclasses.is_dataclass(item) and not isinstance(item, type):
            yield item
            stack.extend(getattr(item, f.name) for f in dataclasses.fields(item))
        elif isinstance(item, (list, tuple)):
            stack.extend(item)
        elif isinstance(item, dict):
            stack.extend(item.values())


def empty_thens(files: dict) -> list:
    """(file, line) of every IF or ELSIF branch with no statement, over the emitted ST and XML."""
    found = []
    for name, data in files.items():
        if not name.endswith((".st", ".xml")):
            continue
        project = load_project_text(data.decode("utf-8"), name)
        for node in nodes(project):
            if isinstance(node, A.If):
                found += [(name, node.pos) for _condition, body in node.branches if not body]
    return found


def emitted(net, target, style, alloc="static", bounds=None):
    return generate(net, target=target, style=style, alloc=alloc, bounds=bounds,
                    creation_datetime="2000-01-01T00:00:00").files


# --- 1. no empty THEN -------------------------------------------------------------------------

def self_loop_net():
    """A rising-edge event whose firing changes no marking: its test has nothing after THEN."""
    return PetriNet("selfloop", [Place("p0", 1), Place("p1")], [
        Transition("t0", "uncontrollable", pre={"p0": 1}, post={"p0": 1}),
        Transition("t1", "uncontrollable", pre={"p0": 1}, post={"p1": 1}),
        Transition("t2", "controllable", pre={"p1": 1}, post={"p0": 1}),
    ])


def test_the_parser_sees_an_empty_then():
    """The check can fail: an empty THEN written by hand is found."""
    text = "PROGRAM P\nVAR x : BOOL; END_VAR\nIF x THEN\nELSE\n    x := TRUE;\nEND_IF;\nEND_PROGRAM\n"
    assert empty_thens({"P.st": text.encode()}) == [("P.st", (3, 1))]


def test_no_empty_then_in_the_goldens_nets():
    for _name, net, bounds in cases():
        for target, style, alloc in VARIANTS:
            assert empty_thens(emitted(net, target, style, alloc, bounds)) == [], (target, style, alloc)


def test_a_firing_that_changes_no_marking_is_a_negated_test():
    for target, style, alloc in ROUTES:
        files = emitted(self_loop_net(), target, style, alloc)
        assert empty_thens(files) == [], (target, style, alloc)
        text = html.unescape(b"".join(files.values()).decode())
        if style == "flat":  # the positive form of "disabled", not NOT (...)
            assert "IF (M[1] < 1) THEN" in text, target
        else:
            assert "IF NOT PN_TRANSITIONS[1].fire() THEN" in text


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(nets(max_places=4, max_transitions=5), st.sampled_from(ROUTES))
def test_no_empty_then_over_random_nets(net, route):
    target, style, alloc = route
    assert empty_thens(emitted(net, target, style, alloc)) == []

