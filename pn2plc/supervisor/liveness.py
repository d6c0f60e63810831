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

import numpy as np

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
