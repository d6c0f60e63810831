"""Drop the occurrences no reachable marking enables.

The unfolding is structural: it has an occurrence for every combination of
resource states a row admits, including ones the tasks never let happen
(moving the watcher while no task holds it). Removing transitions that never
fire in the complete state space changes no reachable behaviour, and the
generated program gets smaller. Without the complete state space nothing is
removed: the caller reports the limit.
"""

from __future__ import annotations

import numpy as np

from pn2plc.analysis.budget import MemoryBudget
from pn2plc.analysis.reachability import explore
from pn2plc.cell.build import BuiltCell
from pn2plc.model import with_places_and_transitions


def prune_dead(built: BuiltCell, *, max_states: int, budget: MemoryBudget | None = None):
    """``(pruned BuiltCell, None)``, or ``(None, reason)`` when the state space is incomplete."""
    result = explore(built.net, max_states=max_states, budget=budget, check_unbounded=False)
    if budget is not None:
        budget.release(result.nbytes)  # only the fired transitions are kept: the next search may have it all
    if not result.complete:
        return None, result.reason
    fired = set(np.unique(result.transition).tolist()) if result.firings else set()
    keep = [t for i, t in enumerate(built.net.transitions) if i in fired]
    dropped = [t.name for i, t in enumerate(built.net.transitions) if i not in fired]
    net = with_places_and_transitions(built.net, transitions=keep)
    cell_map = dict(built.unfolding.cell_map)
    cell_map["transitions"] = {name: info for name, info in cell_map["transitions"].items() if name not in dropped}
    cell_map["pruned_transitions"] = dropped
    unfolding = type(built.unfolding)(net=net, place_of=built.unfolding.place_of,
                                      transition_of=[[n for n in names if n not in set(dropped)]
                                                     for names in built.unfolding.transition_of],
                                      cell_map=cell_map)
    return BuiltCell(cell=built.cell, model=built.model, unfolding=unfolding), None
