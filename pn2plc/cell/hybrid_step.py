"""A resource instance of a cell stepped in time, as the plant of the closed loop.

:class:`CellResource` is the resource's own table (as :class:`pn2plc.cell.hybrid_run.HybridResource`
fires it) driven from outside: requests arrive at given instants, and
between them the instance says when its next own event happens and makes it
happen. Its own events are:

- a **continuous condition** becoming true (``x1 >= posDec``): located on the exact
  flow of the current mode by :func:`pn2plc.cell.hybrid.first_event`;
- a **completion that is not a comparison** (``drilling_completed``, the Human's
  ``at_final_position``): it occurs ``durations[event]`` seconds (default 0) after
  its part entered the row's source state;
- the end of a **timed row** (``after: T#5s``): the part waits in the row's delay
  state for the duration plus one scan period, as the program's on-delay, which
  starts timing in the scan after the request, does; so the resource never
  completes before the program's model lets it.

Events no rule produces (a condition without a definition, such as the
thesis' ``accelerate``) never occur. State tests of other resources
(``Human.in_cell``) are asked of the cell (``context.holds``: some instance of
the resource is in that state); an event that occurs without firing a row is
not offered again until some instance of the cell changes state.
"""

from __future__ import annotations

import numpy as np

from pn2plc.cell.blocks import delay_place_name
from pn2plc.cell.hybrid import first_event
from pn2plc.cell.hybrid_run import MAX_STEPS_PER_INSTANT, HybridResource

TIMING = "timing"
COMPLETION = "completion"
CONDITION = "condition"


class CellResource(HybridResource):
    """One instance in the cell plant; ``context`` answers ``holds(block, state)`` and ``is_resource(block)``."""

    discrete_allowed = True

    def __init__(self, resource, instance: str, parameters: dict, definitions: dict | None = None, *,
                 context, scan_s: float, until: float, durations: dict | None = None,
                 outputs: dict | None = None, source: str | None = None, x0=None):
        """``durations`` None: completions that are not comparisons never occur by themselves (a resource
        run alone, driven by its requests); ``x0`` replaces the continuous initial state."""
        self.context = context
        super().__init__(resource, instance, parameters, definitions, source)
        self.scan_s = float(scan_s)
        self.until = float(until)
        self.durations = None if durations is None else {k: float(v) for k, v in durations.items()}
        self.outputs = {k: list(v) for k, v in (outputs or {}).items()}
        self._turn = {}  # completion -> how many of its outputs were used
        timed_conditions = sorted(set(self.durations or ()) & set(self.comparisons))
        if timed_conditions:
            event = timed_conditions[0]
            raise self._fail(f"'{event}' of '{resource.name}' is a condition on its continuous state "
                              f"({self.definitions[event]}): it happens when that becomes true, it has no duration")
        parts = len(resource.initial)
        initial = (resource.continuous.initial if resource.continuous else ()) if x0 is None else x0
        x0 = np.array([self.value(str(v), (), {}) for v in initial], dtype=float)
        self.states = list(resource.initial)
        self.entered = [0.0] * parts
        self.timing = {}  # part -> (row, end instant)
        self.data: dict = {}
        self.t = 0.0
        self._origin = (0.0, x0)
        self.mode = self.mode_of(self.states)
        self.spent: set = set()
        self._next = None  # the cached next own event, valid until the instance changes
        self.segments = []  # (start, end, x at start, mode or None, states)
        self.time_per_mode: dict = {}
        self.time_per_state: dict = {}
        self.log = []  # what happened: {"t", "event", "source", "rows", "states", "x"}
        self.ignored_requests = 0

    # ------------------------------------------------------------------ the description
    def _check_row(self, row) -> None:
        for alternative in row.alternatives:
            for block, _ in alternative.tests:
                if block != self.resource.name and not self.context.is_resource(block):
                    raise self._fail(f"row {row.index + 1} of '{self.resource.name}' tests '{block}': the cell "
                                      f"plant decides the states of resources, not the phases of tasks")

    def _test_holds(self, block: str, state: str, states) -> bool:
        if block == self.resource.name:
            return state in states
        return self.context.holds(block, state)

    def _enter(self, states: list, part: int, row) -> None:
        if row.delay_ms:
            states[part] = delay_place_name(row)
            self.timing[part] = (row, self.t + self.scan_s + row.delay_ms / 1000.0)
        else:
            states[part] = row.target
        self.entered[part] = self.t

    # ------------------------------------------------------------------ time
    @property
    def x(self) -> np.ndarray:
        start, x0 = self._origin
        if self.mode is None or self.t == start:
            return x0
        return self.mode.state_at(x0, self.t - start)

    def advance_to(self, t: float) -> None:
        """Let time pass to ``t`` (never past the next own event: the cell plant sees to that)."""
        self.t = max(self.t, float(t))

    def close(self) -> None:
        """End the current stretch of flow at now (before a change, and at the end of the run)."""
        start, x0 = self._origin
        if self.t > start:
            self.segments.append((start, self.t, tuple(float(v) for v in x0), self.mode, tuple(self.states)))
            key = self.mode.name if self.mode else "none"
            self.time_per_mode[key] = self.time_per_mode.get(key, 0.0) + (self.t - start)
            for state in self.states:
                self.time_per_state[state] = self.time_per_state.get(state, 0.0) + (self.t - start)
        self._origin = (self.t, np.array(self.x, dtype=float))

    def reconsider(self) -> None:
        """Another instance changed state: events that found no row may find one now."""
        if self.spent:
            self.spent.clear()
            self._next = None

    @property
    def busy(self) -> bool:
        """Whether something of its own is still to come (a timer, a completion, a crossing)."""
        return self.next_event() is not None

    # ------------------------------------------------------------------ its own events
    def next_event(self):
        """(instant, kind, what) of the next own event before the end of the run, or None."""
        if self._next is None:
            self._next = (self._find_next(),)
        return self._next[0]

    def _find_next(self):
        found = []
        for part, (row, end) in sorted(self.timing.items()):
            found.append((end, 0, TIMING, part))
        for part, state in enumerate(self.states):
            if part in self.timing or self.durations is None:
                continue
            for row in self.resource.rows:
                if row.source != state:
                    continue
                for alternative in row.alternatives:
                    for event in alternative.events:
                        if event in self.resource.completions and event not in self.comparisons \
                                and event not in self.spent:
                            due = max(self.t, self.entered[part] + self.durations.get(event, 0.0))
                            found.append((due, 1, COMPLETION, event))
        watched = [self.threshold(n, self.x, self.data) for n in self.watched(self.states) if n not in self.spent]
        if watched:
            if self.mode is None:
                hit = next(((0.0, (th.name,)) for th in watched if th.holds(self.x)), None)
            else:
                hit = first_event(self.mode, self.x, watched, self.until - self.t)
            if hit is not None:
                found.append((self.t + hit[0], 2, CONDITION, hit[1][0]))
        found = [f for f in found if f[0] <= self.until]
        if not found:
            return None
        instant, _, kind, what = min(found, key=lambda f: (f[0], f[1]))
        return instant, kind, what

    def happen(self, kind: str, what) -> dict | None:
        """Make the next own event happen now; the log entry if it changed the instance, else None."""
        self.close()
        self._next = None
        if kind == TIMING:
            row, _ = self.timing.pop(what)
            self.states[what] = row.target
            self.entered[what] = self.t
            return self._changed(f"{row.source} -> {row.target} after its duration", "duration",
                                 [row.index + 1], {})
        values = self._output_of(what) if what in self.resource.completions else {}
        self.data.update(values)
        fired = self._fire(what, self.states, self.x, self.data)
        if not fired:
            self.spent.add(what)
            return None
        return self._changed(what, kind, fired, values)

    def request(self, event: str, values: dict) -> dict | None:
        """A request of the program, now; the log entry, or None when no row takes it (counted)."""
        self.close()
        self._next = None
        self.data.update(values)
        fired = self._fire(event, self.states, self.x, self.data)
        if not fired:
            self.ignored_requests += 1
            return None
        return self._changed(event, "request", fired, values)

    def _output_of(self, event: str) -> dict:
        """The data the completion carries this time (the scenario's list, in turn)."""
        options = self.outputs.get(event)
        if not options:
            return {}
        turn = self._turn.get(event, 0)
        self._turn[event] = turn + 1
        return dict(options[turn % len(options)])

    def _changed(self, event, source, rows, values) -> dict:
        self.spent.clear()
        self.mode = self.mode_of(self.states)
        entry = {"t": round(self.t, 12), "event": event, "source": source, "rows": rows,
                 "states": list(self.states), "x": [round(float(v), 12) for v in self.x], "data": dict(values)}
        self.log.append(entry)
        recent = self.log[-MAX_STEPS_PER_INSTANT:]
        if len(recent) == MAX_STEPS_PER_INSTANT and all(e["t"] == entry["t"] for e in recent):
            raise self._fail(f"'{self.instance}': its rows keep firing at t = {self.t:.9g} s")
        return entry
