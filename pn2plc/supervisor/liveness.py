"""The maximally permissive deadlock-avoiding supervisor, computed on the plant's state space.

A state is *good* when it is not dead, every uncontrollable firing from it
stays good (no supervisor can stop those) and at least one firing stays
good, or when it is a legal final state (``terminal``: a dead marking where
the work is done, e.g. every task of a cell has finished); the good set is
the greatest such set (a fixpoint, removing states until none fails). The maximally permissive supervisor admits the good
states reachable from the initial marking through good states: the
yardstick for any deadlock-prevention supervisor, which must admit a subset.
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
    if not plant.complete:
        raise ValueError("the maximally permissive supervisor needs the complete plant state space")
    n = plant.states
    uncontrollable = np.array([not is_controllable(t) for t in plant.net.transitions], dtype=bool)
    src, dst = plant.src, plant.dst
    is_uc = uncontrollable[plant.transition] if plant.firings else np.zeros(0, dtype=bool)
    final = np.zeros(n, dtype=bool) if terminal is None else terminal & (plant.out_degree == 0)
    good = (plant.out_degree > 0) | final
    while True:
        dst_good = good[dst]
        bad_uc = np.zeros(n, dtype=bool)
        np.logical_or.at(bad_uc, src[is_uc & ~dst_good], True)
        has_good = np.zeros(n, dtype=bool)
        np.logical_or.at(has_good, src[dst_good], True)
        new = good & ~bad_uc & (has_good | final)
        if np.array_equal(new, good):
            break
        good = new
    reached = np.zeros(n, dtype=bool)
    if n and good[0]:
        from scipy.sparse import csr_matrix
        from scipy.sparse.csgraph import breadth_first_order

        keep = good[src] & good[dst]
        graph = csr_matrix((np.ones(int(keep.sum()), dtype=np.int8), (src[keep], dst[keep])), shape=(n, n))
        reached[breadth_first_order(graph, 0, directed=True, return_predecessors=False)] = True
    return good, reached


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
