"""Deadlock prevention for a cell: monitor places, proven on the state space.

Two methods. ``siphons`` is siphon-based control in the manner of Ezpeleta,
Colom and Martínez (1995, for S3PR nets): a siphon that empties can never be
marked again, so every transition fed only by it is dead; a monitor place
enforcing ``M(S) >= 1`` (a linear marking constraint, turned into a monitor
place by pn2plc's supervisor synthesis, which also takes care of the
uncontrollable transitions) keeps it marked. Instead of enumerating every
strict minimal siphon of the net, the siphons are taken from the reachable
deadlocks: the unmarked places of a dead marking contain a siphon, a minimal
initially marked one of those is controlled, and the search is repeated on the
supervised net (monitor places can form new siphons: their constraints are
rewritten over plant places by the monitor's place invariant) until no
deadlock is reachable. Given ``owners`` (e.g. a cell's task instances), partial
deadlocks count too (some owners blocked forever while the rest goes on,
:func:`pn2plc.supervisor.liveness.blocked_forever`): the places empty in every
state of such a terminal component contain a siphon as a dead marking's do,
and it is controlled the same way; the final proof checks that none remains,
for both methods. ``covering`` is the maximally permissive supervisor of
:mod:`pn2plc.supervisor.covering`, when linear constraints can express it.

Limits, said plainly: both need complete state spaces (a memory budget ends
them with ``complete: false``); siphon control is not maximally permissive in
general (its permissiveness is counted against the maximally permissive
live supervisor of :func:`pn2plc.supervisor.liveness.live_states`, which avoids
the partial deadlocks of the ``owners`` too, computed on the same state space;
the figure of the one that avoids dead states only is given beside it), and
``covering`` builds that same live supervisor;

A dead marking that marks none of the ``unfinished`` places (for a cell: every
task instance has finished, :func:`pn2plc.cell.deadlocks.unfinished_phase_places`)
is a legal final state, not a deadlock, for both methods as for ``cell
analyze``: siphon control never keeps marked a siphon that such a state
empties, and the permissiveness counts it among the legal states.
 both guarantee deadlock freedom, not liveness of every
transition (the unfolded cell has occurrences that no reachable marking
enables); and they fail when a constraint has no admissible form with respect
to uncontrollable transitions, when rounds stop adding siphons, or when no
linear constraint separates a bad marking (all reported, never hidden).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pn2plc.analysis.budget import BudgetExceeded, MemoryBudget
from pn2plc.analysis.reachability import explore
from pn2plc.analysis.siphons import minimal_siphon_within
from pn2plc.model import MONITOR, Constraint, PetriNet, with_places_and_transitions
from pn2plc.supervisor import SupervisorError, decide, synthesize
from pn2plc.supervisor.covering import NotSeparable, linear_text, separating_constraints
from pn2plc.supervisor.liveness import blocked_forever, deadlock_avoiding_states, live_states

MAX_ROUNDS = 12
SIPHONS = "siphons"
COVERING = "covering"


@dataclass
class Prevention:
    supervised: PetriNet | None
    constraints: list  # the siphon constraints, over plant places
    siphons: list  # the siphons they keep marked (place names, monitor places included)
    rounds: int
    deadlock_free: bool | None  # None: a search stopped at a limit
    reason: str | None = None  # why it stopped without a proof
    plant_states: int | None = None
    live_states: int | None = None  # plant states the maximally permissive live supervisor admits
    deadlock_avoiding_states: int | None = None  # ... the one that avoids dead states only (partial ones may stay)
    admitted_states: int | None = None  # plant markings the siphon supervisor lets the cell reach
    admitted_are_live: bool | None = None  # every admitted marking is one of the live ones
    supervised_states: int | None = None
    terminal_states: int | None = None  # legal final states among the admitted ones
    complete: bool = True  # False: a search stopped at the state limit or the memory budget
    method: str = SIPHONS
    history: list = field(default_factory=list)
    partial_checked: bool = False  # the proof covers partial deadlocks too (owners were given)
    memory_limit: int | None = None  # the one budget all the searches shared, in bytes
    memory_peak: int | None = None  # the most of it they held at once

    def to_dict(self) -> dict:
        return {"complete": self.complete, "method": _METHOD_TEXT[self.method],
                "deadlock_free": self.deadlock_free, "partial_deadlocks_checked": self.partial_checked,
                "reason": self.reason, "rounds": self.rounds,
                "constraints": [{"name": c.name, "expr": c.text} for c in self.constraints],
                "siphons": [sorted(s) for s in self.siphons],
                "permissiveness": {"plant_states": self.plant_states, "live_states": self.live_states,
                                   "live_states_are": _LIVE_TEXT if self.partial_checked else _DEAD_ONLY_TEXT,
                                   "deadlock_avoiding_states": self.deadlock_avoiding_states,
                                   "admitted_states": self.admitted_states,
                                   "admitted_are_live": self.admitted_are_live,
                                   "terminal_states": self.terminal_states,
                                   "terminal_states_are": _TERMINAL_TEXT,
                                   "maximally_permissive": self.maximally_permissive},
                "memory": {"limit_bytes": self.memory_limit, "peak_bytes": self.memory_peak},
                "history": self.history}

    @property
    def maximally_permissive(self) -> bool | None:
        """Admits every live state and no other (None: not counted)."""
        if self.admitted_states is None or self.live_states is None:
            return None
        return self.admitted_are_live and self.admitted_states == self.live_states

    def render(self) -> str:
        lines = [f"deadlock prevention: {_METHOD_TEXT[self.method]}"]
        for c, s in zip(self.constraints, self.siphons):
            lines.append(f"  {c.name}: keeps the siphon {{{', '.join(sorted(s))}}} marked: {c.text}")
        if self.method == COVERING:
            lines.extend(f"  {c.name}: {c.text}" for c in self.constraints)
        if self.deadlock_free:
            kinds = "no reachable deadlock, total or partial" if self.partial_checked else "no reachable deadlock"
            lines.append(f"  proven on the state space: {kinds} ({self.supervised_states} states, "
                         f"{self.rounds} round(s))")
        else:
            lines.append(f"  not proven: {self.reason}")
        if self.live_states is not None:
            kind = "live (no total or partial deadlock)" if self.partial_checked else "deadlock-avoiding"
            lines.append(f"  permissiveness: {self.admitted_states} of the {self.live_states} plant states the "
                         f"maximally permissive {kind} supervisor admits "
                         f"(plant: {self.plant_states} reachable states"
                         + (f"; avoiding dead states only: {self.deadlock_avoiding_states})"
                            if self.partial_checked else ")")
                         + (": maximally permissive" if self.maximally_permissive else ""))
            if self.terminal_states:
                lines.append(f"  {self.terminal_states} of the admitted states terminal (every task has finished): "
                             "legal final states, not deadlocks, counted in both figures")
        return "\n".join(lines) + "\n"


_METHOD_TEXT = {SIPHONS: "siphon-based control (Ezpeleta, Colom, Martinez 1995), siphons from reachable deadlocks, "
                         "iterated",
                COVERING: "maximally permissive: legal and first-met bad markings separated by linear constraints "
                          "(the vector-covering idea of Chen and Li)"}


_LIVE_TEXT = ("the states the maximally permissive supervisor admits when it avoids partial deadlocks (task "
              "instances blocked forever) as well as dead states")
_DEAD_ONLY_TEXT = "the states the maximally permissive supervisor admits when it avoids dead states only"
_TERMINAL_TEXT = ("terminal states where every task has finished, legal final states (not deadlocks), "
                  "counted among the live and the admitted states")


def _terminal(explored, unfinished) -> np.ndarray:
    """Mask of the dead states of ``explored`` that mark none of the ``unfinished`` places."""
    mask = np.zeros(explored.states, dtype=bool)
    if unfinished is None or not explored.deadlock_states.size:
        return mask
    columns = [explored.net.place_index[p] for p in sorted(unfinished) if p in explored.net.place_index]
    dead = explored.deadlock_states
    mask[dead] = ~explored.markings[dead][:, columns].any(axis=1) if columns else True
    return mask


def _monitor_invariants(net: PetriNet, supervised: PetriNet) -> dict:
    """monitor place -> (coeffs, bound): M(monitor) = bound - sum(coeffs * M) over plant places."""
    forms = {d.constraint.name: d.form for d in decide(net, 0)}
    out = {}
    for place in supervised.places:
        if place.kind == MONITOR and place.constraint in forms:
            form = forms[place.constraint]
            out[place.name] = (dict(form.coeffs), int(form.bound))
    return out


def siphon_constraint(name: str, siphon, invariants: dict) -> Constraint:
    """``M(S) >= 1`` over plant places (a monitor in S replaced by its invariant)."""
    coeffs: dict[str, int] = {}
    constant = 0
    for p in sorted(siphon):
        if p in invariants:
            l, b = invariants[p]
            constant += b
            for q, c in l.items():
                coeffs[q] = coeffs.get(q, 0) - c
        else:
            coeffs[p] = coeffs.get(p, 0) + 1
    coeffs = {p: c for p, c in coeffs.items() if c}
    # sum(coeffs * M) + constant >= 1  <=>  -sum(coeffs * M) <= constant - 1
    negated = {p: -c for p, c in coeffs.items()}
    return Constraint(name=name, coeffs=negated, bound=constant - 1, text=f"{linear_text(coeffs)} >= {1 - constant}")


def prevent_deadlocks(plant: PetriNet, *, method: str = SIPHONS, max_states: int = 1_000_000,
                      budget_bytes: int | None = None, budget: MemoryBudget | None = None,
                      max_rounds: int = MAX_ROUNDS, unfinished=None, owners=None) -> Prevention:
    """A supervised net without reachable deadlocks, by ``method`` (SIPHONS or COVERING), and its proof;
    a dead marking that marks none of the ``unfinished`` places is a legal final state (default: none is).
    ``owners``: label -> (transitions, {unfinished place: words}) whose partial deadlocks count as well.

    Every search shares one memory budget (``budget``, or a new one of ``budget_bytes``): the plant's state
    space is held to the end (the permissiveness is counted on it), a round's supervised state space until
    the next round, the final one to the end, and the graph of the partial-deadlock search while it runs;
    ``memory_peak`` says how much of it was used at most."""
    if budget is None:
        budget = MemoryBudget(budget_bytes) if budget_bytes else MemoryBudget()
    plant_result = explore(plant, max_states=max_states, budget=budget, check_unbounded=False)
    try:
        result = _prevent(plant, plant_result, method, max_states, budget, max_rounds, unfinished, owners)
    finally:
        budget.release(plant_result.nbytes)
    result.memory_limit, result.memory_peak = budget.limit, budget.peak
    return result


def _prevent(plant, plant_result, method, max_states, budget, max_rounds, unfinished, owners) -> Prevention:
    if method == COVERING:
        result = _covering(plant, plant_result, unfinished, owners)
    else:
        result = _siphons(plant, plant_result, max_states, budget, max_rounds, unfinished, owners)
    if result.deadlock_free is None and result.reason is None:
        final = explore(result.supervised, max_states=max_states, budget=budget, check_unbounded=False)
        try:
            _prove(result, plant, plant_result, final, budget, unfinished, owners)
        finally:
            budget.release(final.nbytes)
    return result


def _prove(result, plant, plant_result, final, budget, unfinished, owners) -> None:
    """Check the supervised state space ``final``: no deadlock, total or (for ``owners``) partial."""
    final_terminal = _terminal(final, unfinished)
    deadlocks = int(final.deadlock_states.size - final_terminal.sum())
    result.history.append({"round": result.rounds, "states": final.states, "deadlocks": deadlocks,
                           "terminal": int(final_terminal.sum()), "complete": final.complete})
    if deadlocks:
        result.deadlock_free = False
        result.reason = f"{deadlocks} deadlock(s) remain"
    elif not final.complete:
        result.complete = False
        result.reason = f"the search stopped before the end: {final.reason}"
    elif not _partial_remains(result, final, owners, budget):
        result.deadlock_free = True
        result.partial_checked = bool(owners)
        result.supervised_states = final.states
    if result.deadlock_free and plant_result.complete:
        _permissiveness(result, plant, plant_result, final, _terminal(plant_result, unfinished), owners)


def _partial_deadlocks(result, explored, owners, budget):
    """The partial deadlocks of ``explored``, or None with ``result`` marked incomplete when the
    memory budget stops the search."""
    try:
        return blocked_forever(explored, owners, budget=budget)
    except BudgetExceeded as stop:
        result.complete = False
        result.reason = f"partial deadlocks not searched: {stop}"
        return None


def _partial_remains(result, final, owners, budget) -> bool:
    """Record in ``result`` why the supervised state space ``final`` is not proven for ``owners``."""
    if not owners:
        return False
    partial = _partial_deadlocks(result, final, owners, budget)
    if partial is None:
        return True
    if not partial:
        return False
    result.deadlock_free = False
    result.reason = f"a partial deadlock remains ({_partial_text(partial[0], final, owners)})"
    if len(partial) > 1:
        result.reason += f", and {len(partial) - 1} more"
    return True


def _partial_text(found, explored, owners) -> str:
    marking = explored.markings[found.state]
    index = explored.net.place_index
    blocked = [f"{label} in " + ", ".join(words for place, words in sorted(owners[label][1].items())
                                         if marking[index[place]] > 0)
               for label in found.blocked]
    return (", ".join(blocked) + " blocked forever while the rest goes on, "
            f"{len(explored.sequence_to(found.state))} firing(s) from the initial marking")


def _covering(plant, plant_result, unfinished, owners) -> Prevention:
    result = Prevention(supervised=None, constraints=[], siphons=[], rounds=1, deadlock_free=None,
                        method=COVERING)
    if not plant_result.complete:
        result.complete = False
        result.reason = f"the plant's state space is incomplete: {plant_result.reason}"
        return result
    _, reached = _live(plant_result, _terminal(plant_result, unfinished), owners)
    if not reached.any():
        result.deadlock_free = False
        result.reason = "every behaviour of the plant can be forced into a deadlock by uncontrollable events"
        return result
    try:
        constraints = separating_constraints(plant_result, reached)
    except NotSeparable as problem:
        result.deadlock_free = False
        result.reason = f"{problem}: {problem.marking}"
        return result
    result.constraints.extend(constraints)
    try:
        result.supervised = synthesize(with_places_and_transitions(plant, constraints=tuple(constraints)),
                                       max_states=0) if constraints else plant
    except SupervisorError as problem:
        result.deadlock_free = False
        result.reason = f"a covering constraint cannot be enforced: {problem}"
    return result


def _siphons(plant, plant_result, max_states, budget, max_rounds, unfinished, owners) -> Prevention:
    constraints: list[Constraint] = []
    siphons: list = []
    result = Prevention(supervised=None, constraints=constraints, siphons=siphons, rounds=0, deadlock_free=None)
    for round_number in range(1, max_rounds + 1):
        result.rounds = round_number
        net = with_places_and_transitions(plant, constraints=tuple(constraints))
        try:
            supervised = synthesize(net, max_states=0) if constraints else plant
        except SupervisorError as problem:
            result.deadlock_free = False
            result.reason = f"the constraint of a siphon cannot be enforced: {problem}"
            return result
        explored = plant_result if round_number == 1 else explore(supervised, max_states=max_states,
                                                                 budget=budget, check_unbounded=False)
        try:
            if _siphon_round(result, explored, net, supervised, constraints, siphons, unfinished, owners, budget):
                return result
        finally:
            if explored is not plant_result:  # the next round searches the next supervised net
                budget.release(explored.nbytes)
    result.deadlock_free = False
    result.reason = f"still deadlocked after {max_rounds} rounds"
    return result


def _siphon_round(result, explored, net, supervised, constraints, siphons, unfinished, owners, budget) -> bool:
    """One round of siphon control on the state space ``explored`` of ``supervised``: new siphon constraints
    added to ``constraints``, or True when the round ends the method (no deadlock left, or a failure)."""
    terminal = _terminal(explored, unfinished)
    dead = explored.deadlock_states[~terminal[explored.deadlock_states]]
    result.history.append({"round": result.rounds, "states": explored.states, "deadlocks": int(dead.size),
                           "terminal": int(terminal.sum()), "complete": explored.complete})
    names = supervised.place_names
    # the places a bad behaviour keeps empty: a dead marking's, or those empty all through a terminal
    # component where some owner is blocked forever
    empties = [[names[i] for i in np.flatnonzero(explored.markings[state] == 0)] for state in dead]
    if not empties and owners and explored.complete:
        partial = _partial_deadlocks(result, explored, owners, budget)
        if partial is None:
            return True
        for found in partial:
            ever = explored.markings[list(found.members)].any(axis=0)
            empties.append([names[i] for i in np.flatnonzero(~ever)])
        result.history[-1]["partial_deadlocks"] = len(partial)
    if not empties:
        result.supervised = supervised  # proven by the final search in prevent_deadlocks
        result.history.pop()
        return True
    invariants = _monitor_invariants(net, supervised) if constraints else {}
    # a siphon that a legal final state empties is emptied by finishing, not by a deadlock
    finished = tuple(frozenset(names[i] for i in np.flatnonzero(explored.markings[s]))
                     for s in np.flatnonzero(terminal))
    added = 0
    for empty in empties:
        siphon = minimal_siphon_within(supervised, empty, initially_marked=True, meets=finished)
        if not siphon or siphon in siphons:
            continue
        constraint = siphon_constraint(f"siphon_{len(constraints) + 1}", siphon, invariants)
        if any(c.coeffs == constraint.coeffs and c.bound == constraint.bound for c in constraints):
            continue
        constraints.append(constraint)
        siphons.append(siphon)
        added += 1
    if not added:
        result.deadlock_free = False
        result.reason = ("a reachable deadlock empties no new siphon: siphon control cannot remove it"
                         if dead.size else
                         "a partial deadlock keeps no new siphon empty: siphon control cannot remove it")
        result.supervised = supervised
        return True
    return False


def _live(plant_result, terminal, owners):
    """The maximally permissive supervisor the methods are measured against (and covering builds): live in
    the sense the final proof checks, so without partial deadlocks when ``owners`` are given."""
    return live_states(plant_result, owners, terminal) if owners else deadlock_avoiding_states(plant_result, terminal)


def _permissiveness(result, plant, plant_result, final, terminal, owners) -> None:
    _, reached = _live(plant_result, terminal, result.partial_checked and owners)
    result.plant_states = plant_result.states
    result.live_states = int(reached.sum())
    result.deadlock_avoiding_states = int(deadlock_avoiding_states(plant_result, terminal)[1].sum())
    plant_columns = [result.supervised.place_index[p] for p in plant.place_names]
    projected = {row.tobytes() for row in np.ascontiguousarray(
        final.markings[:, plant_columns].astype(plant_result.markings.dtype))}
    result.admitted_states = len(projected)
    indices = [plant_result.index_of(np.frombuffer(key, dtype=plant_result.markings.dtype)) for key in projected]
    result.admitted_are_live = all(i is not None and bool(reached[i]) for i in indices)
    result.terminal_states = sum(1 for i in indices if i is not None and terminal[i])
