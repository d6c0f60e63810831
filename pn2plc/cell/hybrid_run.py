"""One hybrid resource instance in motion: its transition table and its continuous modes together.

The discrete part is the resource's own table (one current state per
concurrent part, :attr:`pn2plc.cell.model.Resource.components`): at an instant
the occurring events are the scripted requests of that instant or the
continuous conditions that have just become true; in every part the first row
(in table order) whose state is current, whose event occurs and whose state
tests and comparisons hold, fires. An event fires at most one row per part;
the rows of different parts fire together, as one transition of the unfolded
net synchronises them. Actions (``posDes:=destPos``) run on leaving their
state, before the next mode starts.

The continuous part: the mode is the one whose states include a current
state (none: the continuous state stands still), integrated exactly by
:mod:`pn2plc.cell.hybrid` up to the next request or the first watched
condition becoming true, whichever comes first. The watched conditions are the
events of the rows leaving the current states that the condition table (or
``definitions``, for completions such as ``at_final_position`` that the table
does not define) gives as a comparison of a continuous variable with data or
parameters. A watched condition that is already true when it becomes watched
occurs at once; one that occurs without firing a row is not offered again
until a row fires.

This module reads the description (conditions, thresholds, actions, modes,
which row fires); :class:`pn2plc.cell.hybrid_step.CellResource` steps it in
time, and :meth:`HybridResource.run` drives that with scripted requests (the
cell plant drives it with the program's).

``f(posDes, x2, vmax)`` in an action is :func:`deceleration_point`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from pn2plc.cell.expressions import ExpressionError, parse_expression
from pn2plc.cell.hybrid import LinearMode, Threshold
from pn2plc.cell.model import HYBRID, Resource
from pn2plc.errors import Pn2plcError

MAX_STEPS_PER_INSTANT = 64
_NUMBER = re.compile(r"^-?\d+(?:\.\d+)?$")
_ACTION = re.compile(r"^\s*([A-Za-z][A-Za-z0-9_]*)\s*:=\s*(.+?)\s*$")
_CALL = re.compile(r"^([A-Za-z][A-Za-z0-9_]*)\s*\((.*)\)$")


def deceleration_point(pos_des: float, x2: float, vmax: float, *, x1: float, a: float) -> float:
    """Where an arm at x1 moving at x2 (>= 0) must start braking at a constant ``a`` to stop at pos_des.

    It accelerates at ``a`` up to the peak speed v_p, then brakes at ``a``:
    v_p^2 = a (pos_des - x1) + x2^2 / 2 (the distances (v_p^2 - x2^2) / 2a and
    v_p^2 / 2a add up to pos_des - x1), capped at vmax, where it cruises;
    the braking point is pos_des - v_p^2 / (2 a). The arm is taken to cruise
    at vmax (the example's vDes = vmax). A destination behind the arm is the
    mirror image (x2 is then the speed towards it, taken as <= 0): the point is
    pos_des + v_p^2 / (2 a).
    """
    if a <= 0:
        raise ValueError(f"f(posDes, x2, vmax): the deceleration a must be positive, not {a}")
    if pos_des < x1:
        return -deceleration_point(-pos_des, -x2, vmax, x1=-x1, a=a)
    peak = min(vmax, math.sqrt(max(0.0, a * (pos_des - x1) + x2 * x2 / 2)))
    return pos_des - peak * peak / (2 * a)


class _Alone:
    """The context of a resource run alone: no other block (the constructor refuses rows that test one)."""

    def holds(self, block: str, state: str) -> bool:
        raise AssertionError(f"a resource run alone tested '{block}.{state}'")

    def is_resource(self, block: str) -> bool:
        return False


@dataclass(frozen=True)
class Request:
    time: float
    event: str
    data: dict = field(default_factory=dict)


@dataclass
class Run:
    """What happened: events in time order and the time spent per mode."""

    instance: str
    events: list  # what fired rows: {"t", "event", "source": request|condition|..., "rows", "states", "x", "data"}
    time_per_mode: dict
    final_states: tuple
    final_x: tuple
    segments: list  # (start, end, x at start, LinearMode or None, states): the flow between events

    def summary(self) -> dict:
        return {"instance": self.instance, "events": self.events,
                "time_per_mode": {k: round(v, 9) for k, v in sorted(self.time_per_mode.items())},
                "final_states": list(self.final_states), "final_x": [round(v, 9) for v in self.final_x]}


class HybridResource:
    """A hybrid resource instance, ready to run: its table, modes and the values of its parameters."""

    def __init__(self, resource: Resource, instance: str, parameters: dict, definitions: dict | None = None,
                 source: str | None = None):
        """``source`` is the cell file, named with the resource's line in the errors about its description."""
        if not self.discrete_allowed and (resource.kind != HYBRID or resource.continuous is None):
            raise Pn2plcError(f"resource '{resource.name}' is not hybrid: it has no continuous state to run")
        self.resource = resource
        self.instance = instance
        self.source = source
        self.parameters = {k: float(v) for k, v in parameters.items()}
        self.variables = resource.continuous.variables if resource.continuous else ()
        self.definitions = dict(resource.conditions)
        self.definitions.update(definitions or {})
        self.comparisons = {}
        for name, text in self.definitions.items():
            comparison = self._comparison_of(name, text)
            if comparison is not None:
                self.comparisons[name] = comparison
        for row in resource.rows:
            self._check_row(row)

    discrete_allowed = False  # a resource run alone moves a hybrid resource; the cell plant runs every kind

    def _check_row(self, row) -> None:
        """Refuse what a resource run alone cannot decide: other blocks' states, timed rows."""
        for alternative in row.alternatives:
            for block, _ in alternative.tests:
                if block != self.resource.name:
                    raise self._fail(f"row {row.index + 1} of '{self.resource.name}' tests '{block}': a resource "
                                      f"run alone cannot decide states of other blocks")
        if row.delay_ms:
            raise self._fail(f"row {row.index + 1} of '{self.resource.name}' has a duration; timed rows are not "
                              f"simulated by the resource run")

    def _fail(self, message: str) -> Pn2plcError:
        line, column = (tuple(self.resource.where) + (None, None))[:2]
        return Pn2plcError(message, file=self.source, line=line, column=column,
                           element=f"resource '{self.resource.name}' ({self.instance})")

    # ------------------------------------------------------------------ expressions
    def _comparison_of(self, name, text):
        """(left, op, right) if ``text`` is one comparison, None if it is a state test or an event."""
        try:
            tree = parse_expression(text)
        except ExpressionError as problem:
            raise self._fail(f"condition '{name}': {problem}") from None
        if tree[0] != "cmp":
            if tree[0] == "name":
                return None
            raise self._fail(f"condition '{name}': only one comparison can be a continuous event, not '{text}'")
        left, op, right = tree[1].split(" ")
        return self._operand(left), op, self._operand(right)

    def _operand(self, text: str) -> str:
        if "." in text:
            owner, member = text.split(".", 1)
            if owner != self.resource.name:
                raise self._fail(f"'{text}': the resource '{self.resource.name}' can only compare its own variables")
            return member
        return text

    def value(self, name: str, x, data: dict) -> float:
        if _NUMBER.match(name):
            return float(name)
        if name in self.variables:
            return float(x[self.variables.index(name)])
        if name in data:
            return float(data[name])
        if name in self.parameters:
            return self.parameters[name]
        raise self._fail(f"'{name}' of '{self.resource.name}' has no value: give it as a parameter or as data")

    def threshold(self, name: str, x, data: dict) -> Threshold:
        """The comparison ``name`` as c.x <op> level with the data and parameters of now."""
        left, op, right = self.comparisons[name]
        weights = np.zeros(len(self.variables))
        level = 0.0
        for side, sign in ((left, 1.0), (right, -1.0)):
            if side in self.variables:
                weights[self.variables.index(side)] += sign
            else:
                level -= sign * self.value(side, x, data)
        if not weights.any():
            raise self._fail(f"condition '{name}' compares no continuous variable of '{self.resource.name}'")
        return Threshold(name=name, weights=weights, op=op, level=level)

    def run_action(self, text: str, x, data: dict) -> None:
        for part in text.split(";"):
            match = _ACTION.match(part)
            if match is None:
                raise self._fail(f"action '{part.strip()}' of '{self.resource.name}': write name := expression")
            target, expression = match.groups()
            call = _CALL.match(expression)
            if call is None:
                data[target] = self.value(expression, x, data)
                continue
            function, args = call.group(1), [a.strip() for a in call.group(2).split(",")]
            if function != "f" or len(args) != 3:
                raise self._fail(f"action '{part.strip()}': the only function is f(posDes, x2, vmax)")
            pos_des, x2, vmax = (self.value(a, x, data) for a in args)
            data[target] = deceleration_point(pos_des, x2, vmax, x1=self.value(self.variables[0], x, data),
                                              a=self.value("a", x, data))

    # ------------------------------------------------------------------ modes
    def mode_of(self, states) -> LinearMode | None:
        if self.resource.continuous is None:
            return None
        modes = [m for m in self.resource.continuous.modes if set(m.states) & set(states)]
        if len(modes) > 1:
            raise self._fail(f"'{self.resource.name}' is in modes {', '.join(m.name for m in modes)} at once")
        if not modes:
            return None
        mode = modes[0]
        return LinearMode.of(mode.name, mode.A, mode.B, self._input(mode.u))

    def _input(self, u) -> float:
        if not isinstance(u, str):
            return float(u)
        text = u.strip()
        return -self.value(text[1:].strip(), (), {}) if text.startswith("-") and not _NUMBER.match(text) \
            else self.value(text, (), {})

    def watched(self, states) -> list[str]:
        names = []
        for row in self.resource.rows:
            if row.source not in states:
                continue
            for alternative in row.alternatives:
                for event in alternative.events:
                    if event in self.comparisons and event not in names:
                        names.append(event)
        return names

    # ------------------------------------------------------------------ the run
    def run(self, requests, until: float, x0=None) -> Run:
        """Run from the initial states until ``until`` seconds; ``x0`` replaces the continuous initial state."""
        requests = sorted(requests, key=lambda r: r.time)
        for request in requests:
            if request.event not in self.resource.requests:
                raise self._fail(f"'{request.event}' is not a request of '{self.resource.name}'")
            allowed = {d.data for d in self.resource.data if d.event == request.event}
            allowed |= {name for action in self.resource.actions for name in action.data}
            unknown = sorted(set(request.data) - allowed)
            if unknown:
                raise self._fail(f"request '{request.event}' of '{self.resource.name}' carries '{unknown[0]}', "
                                  f"which is neither its data nor the data of an action")
            if not 0 <= request.time <= until:
                raise self._fail(f"request '{request.event}' at {request.time} s is outside the run [0, {until}]")
        initial = self.resource.continuous.initial if x0 is None else x0
        if len(initial) != len(self.variables):
            raise self._fail(f"'{self.resource.name}' has {len(self.variables)} continuous variables, "
                              f"not {len(initial)}")
        from pn2plc.cell.hybrid_step import CellResource

        stepped = CellResource(self.resource, self.instance, self.parameters, self.definitions, context=_Alone(),
                               scan_s=0.0, until=until, source=self.source, x0=initial)
        pending = list(requests)
        while True:
            found = stepped.next_event()
            next_request = pending[0].time if pending else until
            if found is not None and found[0] <= next_request:  # a condition at a request's instant goes first
                stepped.advance_to(found[0])
                stepped.happen(found[1], found[2])
            elif pending:
                request = pending.pop(0)
                stepped.advance_to(request.time)
                stepped.request(request.event, request.data)
            else:
                break
        stepped.advance_to(until)
        stepped.close()
        return Run(instance=self.instance, events=stepped.log, time_per_mode=stepped.time_per_mode,
                   final_states=tuple(stepped.states), final_x=tuple(float(v) for v in stepped.x),
                   segments=stepped.segments)

    def _fire(self, event: str, states: list, x, data: dict) -> list[int]:
        """Fire, in each concurrent part, the first enabled row on ``event``; return their 1-based numbers."""
        chosen = []
        for part, current in enumerate(states):
            for row in self.resource.rows:
                if row.source != current or not any(self._enabled(alt, event, states, x, data)
                                                     for alt in row.alternatives):
                    continue
                chosen.append((part, row))
                break
        for part, row in chosen:
            for action in self.resource.actions:
                if action.source == row.source and action.target == row.target:
                    self.run_action(action.actions, x, data)
            self._enter(states, part, row)
        return [row.index + 1 for _, row in chosen]

    def _enter(self, states: list, part: int, row) -> None:
        """The part takes the row's next state (the cell plant times a row's duration first)."""
        states[part] = row.target

    def _enabled(self, alternative, event, states, x, data) -> bool:
        if event not in alternative.events:
            return False
        if not all(self._test_holds(block, state, states) for block, state in alternative.tests):
            return False
        own = self.comparisons.get(event)
        for text in alternative.comparisons:
            if own is not None and self._comparison_of(event, text) == own:
                continue  # the event is this comparison becoming true
            if not self._compare(text, x, data):
                return False
        return True

    def _test_holds(self, block: str, state: str, states) -> bool:
        """The state test ``block.state`` (only this resource's own states, checked by the constructor)."""
        return state in states

    def _compare(self, text: str, x, data) -> bool:
        left, op, right = (self._operand(p) for p in text.split(" "))
        lv, rv = self.value(left, x, data), self.value(right, x, data)
        band = 1e-9 * max(1.0, abs(rv))
        return {"=": abs(lv - rv) <= band, ">=": lv >= rv - band, ">": lv > rv + band, "<=": lv <= rv + band,
                "<": lv < rv - band, "!=": abs(lv - rv) > band}[op]
