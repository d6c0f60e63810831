"""The covering method on nets where the separating constraint lies on a place that is constant over the
legal markings: dropping such places makes a first-met bad marking look like a legal one."""

import numpy as np

from pn2plc.analysis.reachability import explore
from pn2plc.cell.prevention import prevent_deadlocks
from pn2plc.model import PetriNet, Place, Transition
from pn2plc.supervisor.covering import first_met_bad, separating_constraints
from pn2plc.supervisor.liveness import deadlock_avoiding_states


def _key_net():
    """A token y cycles between y and z while the key x is there (read arcs); ``drop`` takes the key away
    and both y and z states are dead without it. Legal: x = 1 always; the bad markings differ from a legal
    one only in x (0 instead of 1)."""
    return PetriNet(name="key", places=[Place("x", 1), Place("y", 1), Place("z")], transitions=[
        Transition("go", pre={"x": 1, "y": 1}, post={"x": 1, "z": 1}),
        Transition("back", pre={"x": 1, "z": 1}, post={"x": 1, "y": 1}),
        Transition("drop", pre={"x": 1}, post={})])


def test_constant_place_separates_the_bad_markings():
    plant = explore(_key_net())
    _, legal = deadlock_avoiding_states(plant)
    markings = plant.markings.astype(np.int64)
    x = plant.net.place_index["x"]
    assert set(markings[legal][:, x]) == {1}  # constant over the legal markings ...
    bad = markings[first_met_bad(plant, legal)]
    assert bad.shape[0] == 2 and set(bad[:, x]) == {0}  # ... and what tells the bad ones apart
    constraints = separating_constraints(plant, legal)
    assert constraints
    for c in constraints:  # an independent check of every constraint on every marking
        values = [sum(w * int(m[plant.net.place_index[p]]) for p, w in c.coeffs.items()) for m in markings]
        assert all(v <= c.bound for v, ok in zip(values, legal) if ok)
    assert all(any(sum(w * int(m[plant.net.place_index[p]]) for p, w in c.coeffs.items()) > c.bound
                   for c in constraints) for m in bad)


def test_covering_supervisor_where_a_constant_place_matters():
    prevention = prevent_deadlocks(_key_net(), method="covering")
    assert prevention.deadlock_free, prevention.reason
    assert prevention.admitted_states == prevention.live_states == 2
    supervised = explore(prevention.supervised)
    assert supervised.complete and supervised.deadlock_states.size == 0
