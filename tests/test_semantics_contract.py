"""The reference engine against docs/SEMANTICS.md itself: every example trace of the
document is replayed through the engine (the document gives each its net), and a
second implementation of the contract, written here from the document alone,
agrees with the engine on random nets and inputs that include restarts, RESET,
ACK, ENABLE, running services, request handshakes and per-scan cycle times."""

from __future__ import annotations

import csv
import io
import re
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pn2plc.io.yaml_net import parse_net_yaml
from pn2plc.model import MONITOR
from pn2plc.semantics import CONTROL_INPUTS, ReferenceEngine, running_inputs
from pn2plc.trace import TraceColumns, control_columns, parse_inputs, scan_row
from strategies import nets

DOC = Path(__file__).resolve().parents[1] / "docs" / "SEMANTICS.md"
FENCE = re.compile(r"^```(\w*)\n(.*?)^```\n", re.S | re.M)


# --- the document's examples ---------------------------------------------------

def doc_examples() -> list[tuple[str, str, str]]:
    """(net yaml, input CSV, expected CSV) of every example: a trace block (two tables side by
    side) right after the yaml block of its net."""
    blocks = FENCE.findall(DOC.read_text(encoding="utf-8"))
    examples = []
    for k, (language, body) in enumerate(blocks):
        if language or not body.startswith("scan,"):
            continue
        before_language, net_text = blocks[k - 1] if k else ("", "")
        assert before_language == "yaml", f"the example trace {body.splitlines()[0]!r} has no net before it"
        halves = [line.split() for line in body.splitlines()]
        assert all(len(h) == 2 for h in halves), f"not two tables side by side: {body!r}"
        examples.append((net_text, "\n".join(h[0] for h in halves) + "\n", "\n".join(h[1] for h in halves) + "\n"))
    return examples


EXAMPLES = doc_examples()


def engine_options(net_text: str) -> dict:
    """``# engine: retain=markings reset_while_running=true`` in the net block."""
    options = {}
    for line in net_text.splitlines():
        if line.startswith("# engine:"):
            for word in line.split(":", 1)[1].split():
                key, value = word.split("=")
                options[key] = {"true": True, "false": False}.get(value, value)
    return options


def column_value(net, record, column: str) -> int:
    kind, _, name = column.partition(".")
    scalars = {"scan": record.scan, "t": record.time_ms, "FAULT_ACTIVE": record.fault_active,
               "FAULT_COUNT": record.fault_count, "RESET_REFUSED": record.reset_refused}
    if column in scalars:
        return int(scalars[column])
    if kind == "M":
        return record.marking[net.place_names.index(name)]
    if kind == "PIN":
        return int(record.pins[TraceColumns.for_net(net).pins.index(name)])
    requests = [t.name for t in net.transitions if t.kind == "controllable"]
    uncontrollable = [t.name for t in net.transitions if t.kind == "uncontrollable"]
    vectors = {"REQ": (record.requests, requests), "FAULT": (record.faults, uncontrollable),
               "LATCHED": (record.latched, uncontrollable)}
    values, names = vectors[kind]
    return int(values[names.index(name)])


def test_the_document_has_an_example_for_every_rule():
    shown = " ".join(inputs.splitlines()[0] + "," + expected.splitlines()[0] for _n, inputs, expected in EXAMPLES)
    for column in ("restart", "dt", "ENABLE", "RESET", "ACK", ".NSERVICES", "LATCHED.", "FAULT_ACTIVE",
                   "FAULT_COUNT", "RESET_REFUSED", "PIN.", ".Busy"):
        assert column in shown, f"no example shows {column}"
    assert len(EXAMPLES) >= 6


@pytest.mark.parametrize("net_text,inputs,expected", EXAMPLES,
                         ids=[re.search(r"^name: (\w+)", n, re.M).group(1) for n, _i, _e in EXAMPLES])
def test_document_example(net_text, inputs, expected):
    net = parse_net_yaml(net_text, "SEMANTICS.md")
    columns = [*net.input_names, *control_columns(net, net.instances)]
    rows = list(parse_inputs(inputs, columns, file="SEMANTICS.md"))
    engine = ReferenceEngine(net, **engine_options(net_text))
    records = [scan_row(engine, row) for row in rows]
    table = list(csv.reader(io.StringIO(expected)))
    header, body = table[0], table[1:]
    assert len(body) == len(records)
    for record, want in zip(records, body):
        got = [str(column_value(net, record, column)) for column in header]
        assert got == want, f"scan {record.scan}: {dict(zip(header, got))} instead of {dict(zip(header, want))}"


def test_the_hold_example_under_continue_fires_in_scan_2():
    (net_text, inputs, _expected), = [e for e in EXAMPLES if "name: hold" in e[0]]
    net = replace(parse_net_yaml(net_text, "SEMANTICS.md"), on_fault="continue")
    rows = list(parse_inputs(inputs, [*net.input_names, *CONTROL_INPUTS]))
    engine = ReferenceEngine(net)
    assert [scan_row(engine, row).requests for row in rows][:3] == [(False,), (False,), (True,)]


# --- a second implementation, from the document ----------------------------------

class Contract:
    """SEMANTICS.md written out again, by names, independently of pn2plc.semantics."""

    def __init__(self, net, retain, reset_while_running, dt):
        self.net, self.retain, self.rwr, self.dt = net, retain, reset_while_running, dt
        order = sorted(range(len(net.transitions)),
                       key=lambda i: (i if net.transitions[i].priority is None else net.transitions[i].priority, i))
        self.order = [net.transitions[i] for i in order]
        self.monitor_switch = {p.name: p.switch for p in net.places if p.kind == MONITOR and p.switch}
        self._request_pins()
        self.clock = None
        self.last = {pin: False for pin in self.handshake}
        self.start("cold")

    STANDARD = {"TON", "TOF", "TP", "CTU", "CTD", "CTUD", "R_TRIG", "F_TRIG", "SR", "RS"}

    def _request_pins(self):
        """Request handshakes: every FB input a request drives, but a standard FB's, by (instance,
        PIN); under execute the signals (the instance's done and error outputs) that end a command."""
        self.handshake, self.ends, self.pins_of = {}, {}, {}
        for t in self.net.transitions:
            for text in t.requests if t.kind == "controllable" else ():
                inst, pin = text.split(".")
                spec = self.net.instances.get(inst)
                if spec is None or spec["type"].upper() in self.STANDARD:
                    continue
                key = (inst, pin.upper())
                self.pins_of.setdefault(t.name, []).append(key)
                mode = spec.get("handshake", "pulse")
                self.handshake.setdefault(key, mode)
                if mode == "execute":
                    outputs = {spec.get("done", "Done").upper()}
                    for end, default in (("error", "Error"), ("aborted", "CommandAborted")):
                        if spec.get(end, default) != "none":
                            outputs.add(spec.get(end, default).upper())
                    self.ends[key] = {u.input_signal for u in self.net.transitions if u.kind == "uncontrollable"
                                      and u.input_signal.split(".")[0] == inst
                                      and u.input_signal.split(".")[-1].upper() in outputs}
        self.drivers = {key: [t for t, keys in self.pins_of.items() if key in keys] for key in self.handshake}

    def running(self, value):
        """A command or service runs: a busy output (or else NSERVICES) says so, or an execute waits."""
        for name, spec in self.net.instances.items():
            default = "Busy" if spec.get("handshake") == "execute" else "none"
            busy = spec.get("busy", default)
            if value.get(f"{name}.NSERVICES" if busy == "none" else f"{name}.{busy}", False):
                return True
        return any(self.waiting.values())

    def start(self, kind):
        if kind == "cold" or self.retain == "none":
            self.m = {p.name: p.marking for p in self.net.places}
        if kind == "cold" or self.retain != "all":
            self.latched, self.count = set(), 0
        if kind == "cold" or self.retain == "none":  # the FBs start afresh: they saw nothing yet
            self.last = {pin: False for pin in self.handshake}
            self.waiting = {pin: False for pin in self.handshake}
        self.first, self.timer_start = True, {}

    def enabled(self, t, row):
        return all(self.m[p] >= w or (p in self.monitor_switch and not row.get(self.monitor_switch[p], False))
                   for p, w in t.pre.items())

    def fire(self, t, fired):
        for p, w in t.pre.items():
            self.m[p] -= w
        for p, w in t.post.items():
            self.m[p] += w
        fired.append(t.name)

    def step(self, row, dt):
        self.clock = 0 if self.clock is None else self.clock + (dt or self.dt)
        value = {name: bool(v) for name, v in row.items() if not isinstance(v, str)}
        rising_signals = {t.input_signal for t in self.net.transitions
                          if t.kind == "uncontrollable" and t.edge == "rising"}
        if self.first:
            self.before = {s: value.get(s, False) for s in rising_signals | {"ACK", "RESET"}}
            self.timer_start, self.first = {}, False
            for pin, ends in self.ends.items():  # a kept command's end may have come before the stop
                if self.waiting[pin]:
                    self.before.update(dict.fromkeys(ends, False))

        def edge(s):
            hit = value.get(s, False) and not self.before[s]
            self.before[s] = value.get(s, False)
            return hit

        refused = False
        if edge("RESET"):
            if not self.rwr and self.running(value):
                refused = True
            else:
                self.m = {p.name: p.marking for p in self.net.places}
                self.latched, self.count, self.timer_start = set(), 0, {}
                self.waiting = {pin: False for pin in self.handshake}
                self.before = {s: value.get(s, False) for s in self.before}
        if edge("ACK"):
            self.latched = set()
        edges = {s for s in rising_signals if edge(s)}
        for pin, ends in self.ends.items():
            if ends & edges:
                self.waiting[pin] = False
        fired, faults = [], set()
        for t in self.order:
            if t.kind != "uncontrollable":
                continue
            s = t.input_signal
            if t.edge == "level":
                if value.get(s, False) and self.enabled(t, value):
                    self.fire(t, fired)
            elif s in edges:
                if self.enabled(t, value):
                    self.fire(t, fired)
                    edges.discard(s)
                elif t is [u for u in self.order if u.kind == "uncontrollable" and u.edge == "rising"
                           and u.input_signal == s][-1]:
                    edges.discard(s)
                    everyone = {u.name for u in self.net.transitions if u.kind == "uncontrollable"
                                and u.edge == "rising" and u.input_signal == s}
                    faults |= everyone
                    self.latched |= everyone
                    self.count += 1
        for t in self.order:
            if t.kind != "timed":
                continue
            if not self.enabled(t, value):
                self.timer_start.pop(t.name, None)
                continue
            begun = self.timer_start.setdefault(t.name, self.clock)
            if self.clock - begun >= t.delay_ms:
                self.fire(t, fired)
                del self.timer_start[t.name]
        requests, asked = set(), set()
        if value.get("ENABLE", True) and not (self.net.on_fault == "hold" and self.latched):
            for t in self.order:
                pins = self.pins_of.get(t.name, [])
                if any(self.last[pin] or pin in asked for pin in pins):
                    continue
                if t.kind == "controllable" and (t.guard is None or value.get(t.guard, False)) \
                        and self.enabled(t, value):
                    self.fire(t, fired)
                    requests.add(t.name)
                    asked.update(pins)
                    for pin in pins:
                        self.waiting[pin] = self.handshake[pin] == "execute"
        for pin, mode in self.handshake.items():
            self.last[pin] = self.waiting[pin] if mode == "execute" else \
                any(t in requests for t in self.drivers[pin])
        return {
            "time": self.clock,
            "marking": tuple(self.m[p.name] for p in self.net.places),
            "requests": tuple(t.name in requests for t in self.net.transitions if t.kind == "controllable"),
            "faults": tuple(t.name in faults for t in self.net.transitions if t.kind == "uncontrollable"),
            "latched": tuple(t.name in self.latched for t in self.net.transitions if t.kind == "uncontrollable"),
            "fault_active": bool(self.latched), "fault_count": self.count, "reset_refused": refused,
            "fired": fired, "pins": tuple(self.last[pin] for pin, mode in self.handshake.items() if mode == "execute"),
        }


@st.composite
def runs(draw):
    net = draw(nets(instances=True, max_places=5, max_transitions=6))
    net = replace(net, on_fault=draw(st.sampled_from(["hold", "continue"])))
    running = running_inputs(net)
    rows = []
    for _ in range(draw(st.integers(5, 50))):
        row = {name: draw(st.booleans()) for name in net.input_names}
        row["ENABLE"] = draw(st.sampled_from([True, True, True, False]))
        row["RESET"], row["ACK"] = draw(st.booleans()), draw(st.booleans())
        for name in running:
            row[name] = draw(st.booleans())
        restart = draw(st.sampled_from([None] * 8 + ["warm", "cold"]))
        if restart:
            row["restart"] = restart
        dt = draw(st.sampled_from([None, None, 1, 7, 10, 33]))
        if dt:
            row["dt"] = dt
        for _held in range(draw(st.integers(1, 3))):
            rows.append(row)
    options = {"retain": draw(st.sampled_from(["none", "markings", "all"])),
               "reset_while_running": draw(st.booleans())}
    return net, rows, options


@settings(max_examples=150)
@given(runs())
def test_the_engine_agrees_with_the_contract_written_again(case):
    net, rows, options = case
    engine = ReferenceEngine(net, dt_ms=10, **options)
    oracle = Contract(net, options["retain"], options["reset_while_running"], dt=10)
    for k, row in enumerate(rows):
        if row.get("restart"):
            oracle.start(row["restart"])
        want = oracle.step(row, row.get("dt"))
        got = scan_row(engine, row)
        assert [net.transitions[t].name for t in got.fired] == want["fired"], f"scan {k}"
        assert (got.time_ms, got.marking, got.requests, got.faults, got.latched, got.fault_active,
                got.fault_count, got.reset_refused, got.pins) == (
            want["time"], want["marking"], want["requests"], want["faults"], want["latched"],
            want["fault_active"], want["fault_count"], want["reset_refused"], want["pins"]), f"scan {k}"


@settings(max_examples=60)
@given(runs())
def test_state_and_set_state_hold_everything_a_scan_depends_on(case):
    """Branching from a saved state gives the scans that running on gives."""
    net, rows, options = case
    engine = ReferenceEngine(net, **options)
    half = len(rows) // 2
    for row in rows[:half]:
        scan_row(engine, row)
    saved = engine.state()
    straight = [scan_row(engine, row) for row in rows[half:]]
    other = ReferenceEngine(net, **options)
    for row in reversed(rows):  # a different history
        scan_row(other, row)
    other.set_state(saved)
    assert [scan_row(other, row) for row in rows[half:]] == straight
