"""The maximally permissive deadlock-avoiding supervisor, computed on the plant's state space.

A state is *good* when it is not dead, every uncontrollable firing from it
stays good (no supervisor can stop those) and at least one firing stays
good, or when it is a legal final state (``terminal``: a dead marking where
the work is done, e.g. every task of a cell has finished); the good set is
the greatest such set (a fixpoint, removing states until none fails). The maximally permissive supervisor admits the good
states reachable from the initial marking through good states: the
yardstick for any deadlock-prevention supervisor, which must admit a subset.
It avoids dead states only; :func:`live_states` avoids partial deadlocks too
(some owners blocked forever in a terminal component while others go on),
the property :func:`blocked_forever` checks and siphon control enforces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pn2plc.analysis.budget import MemoryBudget
from pn2plc.analysis.reachability import ReachabilityResult
from pn2plc.supervisor.linear import is_controllable


def deadlock_avoiding_states(plant: ReachabilityResult,
                             terminal: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(good, reached) masks over the plant's states; needs the complete state space. ``terminal``: a mask
    of dead states that are legal final states, not deadlocks (default: none)."""
    graph = _Graph(plant, terminal)
    good = graph.closed((plant.out_degree > 0) | graph.final)
    return good, graph.reached(good)


def live_states(plant: ReachabilityResult, owners: dict,
                terminal: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(good, reached) of the maximally permissive supervisor that avoids partial deadlocks as well as dead
    states: the live states in the sense :func:`blocked_forever` checks (and siphon control enforces).

    ``owners`` as for :func:`blocked_forever`. Besides the conditions of :func:`deadlock_avoiding_states`, a
    good state lets every owner that is in one of its unfinished places fire one of its transitions again
    through good states; the greatest such set is found by removing the states that fail and closing the
    rest again, until nothing changes. Inside it a terminal component (of any supervisor admitting a subset
    reachable from m0 within it, this one included) lets every unfinished owner fire: no owner is blocked
    forever. A state left out is one from which some owner can be kept from ever moving again, or an
    uncontrollable firing leads to one, so every supervisor free of partial deadlocks must leave it out too.
    """
    graph = _Graph(plant, terminal)
    index = plant.net.transition_index
    places = plant.net.place_index
    owned = [(np.isin(plant.transition, [index[t] for t in transitions if t in index]),
              plant.markings[:, [places[p] for p in unfinished if p in places]].any(axis=1))
             for transitions, unfinished in owners.values()]
    good = graph.closed((plant.out_degree > 0) | graph.final)
    while True:
        keep = good.copy()
        for fires, waiting in owned:
            keep &= ~waiting | graph.reaches(good, fires)
        keep = graph.closed(keep)
        if np.array_equal(keep, good):
            return good, graph.reached(good)
        good = keep


class _Graph:
    """The plant's firings as arrays, and the fixpoints and searches the supervisors above need."""

    def __init__(self, plant: ReachabilityResult, terminal):
        if not plant.complete:
            raise ValueError("the maximally permissive supervisor needs the complete plant state space")
        self.n = plant.states
        self.src, self.dst = plant.src, plant.dst
        uncontrollable = np.array([not is_controllable(t) for t in plant.net.transitions], dtype=bool)
        self.is_uc = uncontrollable[plant.transition] if plant.firings else np.zeros(0, dtype=bool)
        self.final = np.zeros(self.n, dtype=bool) if terminal is None else terminal & (plant.out_degree == 0)

    def closed(self, good: np.ndarray) -> np.ndarray:
        """The greatest subset of ``good`` closed under uncontrollable firings in which every state but a
        final one keeps a firing."""
        src, dst = self.src, self.dst
        while True:
            dst_good = good[dst]
            bad_uc = np.zeros(self.n, dtype=bool)
            np.logical_or.at(bad_uc, src[self.is_uc & ~dst_good], True)
            has_good = np.zeros(self.n, dtype=bool)
            np.logical_or.at(has_good, src[dst_good], True)
            new = good & ~bad_uc & (has_good | self.final)
            if np.array_equal(new, good):
                return good
            good = new

    def _inside(self, good: np.ndarray, reverse: bool = False):
        from scipy.sparse import csr_matrix

        keep = good[self.src] & good[self.dst]
        rows, cols = (self.dst[keep], self.src[keep]) if reverse else (self.src[keep], self.dst[keep])
        # one extra node (the last) as a source linked to the states a search starts from
        return csr_matrix((np.ones(int(keep.sum()), dtype=np.int8), (rows, cols)), shape=(self.n + 1, self.n + 1))

    def _search(self, graph, starts: np.ndarray) -> np.ndarray:
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import breadth_first_order

        found = np.zeros(self.n, dtype=bool)
        if not starts.size:
            return found
        link = csr_matrix((np.ones(starts.size, dtype=np.int8), (np.full(starts.size, self.n), starts)),
                          shape=(self.n + 1, self.n + 1))
        order = breadth_first_order(graph + link, self.n, directed=True, return_predecessors=False)
        found[order[order < self.n]] = True
        return found

    def reached(self, good: np.ndarray) -> np.ndarray:
        """The good states reachable from the initial marking through good states."""
        if not self.n or not good[0]:
            return np.zeros(self.n, dtype=bool)
        return self._search(self._inside(good), np.array([0]))

    def reaches(self, good: np.ndarray, fires: np.ndarray) -> np.ndarray:
        """The good states from which a firing marked in ``fires`` between good states can be reached
        through good states."""
        starts = np.unique(self.src[fires & good[self.src] & good[self.dst]])
        return self._search(self._inside(good, reverse=True), starts) & good


@dataclass(frozen=True)
class PartialDeadlock:
    """A terminal strongly connected component of the state space in which some owners are blocked."""

    state: int  # the component's first state in breadth-first order (a shortest way in)
    blocked: tuple  # owner labels, in the order given
    members: tuple  # the component's states, in breadth-first order


# networkx's graph costs far more than the arrays it is built from: bytes charged per state and per firing
_GRAPH_STATE_BYTES = 600
_GRAPH_FIRING_BYTES = 300


def blocked_forever(explored: ReachabilityResult, owners: dict,
                    budget: MemoryBudget | None = None) -> list[PartialDeadlock]:
    """Partial deadlocks: for each terminal strongly connected component that is not a single dead state,
    the owners none of whose transitions fires inside it while one of their ``unfinished`` places is marked.

    ``owners``: label -> (transition names, unfinished place names), e.g. a cell's task instances. From a
    marking of a terminal component the search never leaves it, so an owner whose transitions do not fire
    there never moves again; an owner stuck from any reachable marking is stuck in every terminal component
    reachable from it, so these components find every partial deadlock. Dead states (total deadlocks) are
    left to :attr:`ReachabilityResult.deadlock_states`. Needs the complete state space; raises
    :class:`BudgetExceeded` when the graph does not fit ``budget`` (held while it is built, then released).
    """
    if not explored.complete:
        raise ValueError("partial deadlocks need the complete state space")
    graph_bytes = explored.states * _GRAPH_STATE_BYTES + explored.firings * _GRAPH_FIRING_BYTES
    if budget is None:
        return _blocked_forever(explored, owners)
    with budget.reserve(graph_bytes, "the strongly connected components of the state space"):
        return _blocked_forever(explored, owners)


def _blocked_forever(explored: ReachabilityResult, owners: dict) -> list[PartialDeadlock]:
    import networkx as nx

    graph = nx.DiGraph()
    graph.add_nodes_from(range(explored.states))
    graph.add_edges_from(zip(explored.src.tolist(), explored.dst.tolist()))
    condensed = nx.condensation(graph)
    transition_index = explored.net.transition_index
    place_index = explored.net.place_index
    owned = {label: ({transition_index[t] for t in transitions if t in transition_index},
                     sorted(place_index[p] for p in places if p in place_index))
             for label, (transitions, places) in owners.items()}
    component = np.empty(explored.states, dtype=np.int64)
    for node, data in condensed.nodes(data=True):
        component[list(data["members"])] = node
    terminal = np.array([condensed.out_degree(node) == 0 for node in range(len(condensed))], dtype=bool)
    # the firings inside terminal components (every firing from one stays in it), by component; a component
    # without any is a dead state: a total deadlock or a legal final state
    inside = terminal[component[explored.src]]
    pairs = np.unique(np.stack([component[explored.src[inside]], explored.transition[inside]]), axis=1)
    fired: dict = {}
    for node, t in pairs.T.tolist():
        fired.setdefault(node, set()).add(t)
    members: dict = {}
    for state in np.flatnonzero(np.isin(component, list(fired))).tolist():  # breadth-first order
        members.setdefault(int(component[state]), []).append(state)
    out = []
    for node, states in members.items():
        marking = explored.markings[states[0]]
        blocked = tuple(label for label, (transitions, places) in owned.items()
                        if any(marking[p] > 0 for p in places) and fired[node].isdisjoint(transitions))
        if blocked:
            out.append(PartialDeadlock(state=states[0], blocked=blocked, members=tuple(states)))
    return sorted(out, key=lambda d: d.state)
