"""Random cells: the unfolded net behaves as the merged coloured model, simulated directly here.

The simulator below works on the cell description itself, not on the merge:
a resource instance is the list of states of its parts, a task instance its
phase and the instances it holds. A task row fires with a choice of instances
for each link (the held ones, or any ``count`` of them), and each instance
involved reacts as a maximal step: every part that has rows on the event
takes one of them (or stays, when its state has no row on the event), and at
least one part moves. A state test ``B.s`` in a row's condition is met by any
instance of B in state (phase) s, each such instance a firing of its own (the
block's own tests: the same instance only). A completion involving several
instances is heard from each of them on its own, in any order: the task
records whom it has heard (and, in that state, is no longer in its phase for
others' tests) and moves on with the last one. Its reachable graph must be the
net's, marking for marking and firing for firing (with multiplicity), and
every dead state must be reported.
"""

import itertools
import math
from collections import Counter

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cell.cell_texts import TWO_OF_THREE
from pn2plc.analysis.reachability import explore
from pn2plc.cell import parse_cell_yaml
from pn2plc.cell.build import build_cell
from pn2plc.cell.deadlocks import find_deadlocks, unfinished_phase_places
from pn2plc.cell.generator import random_cell_yaml


class Simulator:
    def __init__(self, cell):
        self.cell = cell
        self.inst = cell.instances

    def initial(self):
        resources = tuple((r.name, i, tuple(sorted(r.initial))) for r in self.cell.resources
                          for i in self.inst.get(r.name, ()))
        tasks = tuple((t.name, i, t.initial, (), ()) for t in self.cell.tasks for i in self.inst.get(t.name, ()))
        return resources, tasks

    def _parts(self, resource, state_list):
        """part index -> current state (a timing state belongs to its row's part)."""
        out = {}
        for s in state_list:
            base = s.split("|")[0]
            for k, comp in enumerate(resource.components):
                if base in comp:
                    out[k] = s
        return out

    def reactions(self, resource, event, instance, state):
        """(new states of ``instance``, number of ways) for each way it reacts to ``event`` in ``state``."""
        resources, _ = state
        states = dict(((r, i), s) for r, i, s in resources)[(resource.name, instance)]
        parts = self._parts(resource, states)
        options, any_rows = [], False
        for k, comp in enumerate(resource.components):
            rows = [r for r in resource.rows for alt in r.alternatives
                    if alt.events == (event,) and r.source in comp]
            if not rows:
                continue
            any_rows = True
            here = parts[k]
            firing = [(k, r, ways) for r in rows if r.source == here
                      for ways in [self.ways(r.alternatives, event, resource.name, instance, state)] if ways]
            if firing:
                options.append(firing)
            elif not any(r.source == here for r in rows):
                options.append([(k, None, 1)])
            else:
                return []
        out = []
        for combo in itertools.product(*options):
            if any(r is not None for _, r, _ in combo):
                new = dict(parts)
                for k, r, _ in combo:
                    if r is not None:
                        new[k] = f"{r.source}|{r.index}" if r.delay_ms else r.target
                out.append((tuple(sorted(new.values())), math.prod(w for _, _, w in combo)))
        return out if any_rows else []

    def ways(self, alternatives, event, own_block, own_instance, state):
        """In how many ways the state tests of the alternatives on ``event`` hold: per test, the instances
        of the tested block in that state (of the block itself, only its own instance)."""
        total = 0
        for alt in alternatives:
            if alt.events != (event,):
                continue
            total += math.prod(len(self.witnesses(test, own_block, own_instance, state)) for test in alt.tests)
        return total

    def witnesses(self, test, own_block, own_instance, state):
        block, name = test
        resources, tasks = state
        found = [i for r, i, states in resources if r == block and name in states]
        found += [i for t, i, phase, _, hearing in tasks if t == block and phase == name and not hearing]
        return [i for i in found if block != own_block or i == own_instance]

    def _hear(self, marking, n, row, event, involved, hearing, done, tested):
        """A completion of several instances: each instance's completion is heard on its own, in any order;
        the task is done with the last one (and its state tests are checked then)."""
        resources, tasks = marking
        tname, ti, phase, held, _ = tasks[n]
        pairs = tuple((l.resource, i) for l, i in involved)
        heard = set(hearing[3]) if hearing else set()
        out = []
        for l, i in involved:
            if (l.resource, i) in heard:
                continue
            now = heard | {(l.resource, i)}
            last = len(now) == len(pairs)
            if last and not tested:
                continue
            for new, ways in self.reactions(self.cell.resource(l.resource), l.resource_event, i, marking):
                new_tasks = list(tasks)
                new_tasks[n] = done if last else (tname, ti, phase, held,
                                                   (row.index, event, pairs, tuple(x for x in pairs if x in now)))
                new_r = tuple((r, j, new if (r, j) == (l.resource, i) else s) for r, j, s in resources)
                out += [(new_r, tuple(new_tasks))] * (ways * (tested if last else 1))
        return out

    def successors(self, marking):
        resources, tasks = marking
        rstate = {(r, i): s for r, i, s in resources}
        out = []
        for n, (tname, ti, phase, held, hearing) in enumerate(tasks):
            task = self.cell.block(tname)
            held_map = dict(held)
            for row in task.rows:
                if row.source != phase or (hearing and row.index != hearing[0]):
                    continue
                for alt in row.alternatives:
                    event = alt.events[0] if alt.events else None
                    if hearing and event != hearing[1]:
                        continue
                    tested = math.prod(len(self.witnesses(test, tname, ti, marking)) for test in alt.tests)
                    links = task.links_of(event) if event else ()
                    if hearing:  # the instances were chosen when the first of them was heard
                        choices = [[tuple(i for r, i in hearing[2] if r == l.resource)] for l in links]
                    else:
                        choices = [[held_map[l.resource]] if l.resource in held_map and l.role != "acquire"
                                   else list(itertools.combinations(self.inst[l.resource], l.count)) for l in links]
                    for subsets in itertools.product(*choices):
                        involved = [(l, i) for l, s in zip(links, subsets) for i in s]
                        after = dict(held_map)
                        for l, s in zip(links, subsets):
                            if l.role == "acquire":
                                after[l.resource] = s
                            elif l.role == "release":
                                del after[l.resource]
                        done = (tname, ti, row.target, tuple(sorted(after.items())), ())
                        if links and event not in task.requests and len(involved) > 1:
                            out += self._hear(marking, n, row, event, involved, hearing, done, tested)
                            continue
                        if not tested:
                            continue
                        reacts = [[((l.resource, i), new, ways) for new, ways in self.reactions(
                            self.cell.resource(l.resource), l.resource_event, i, marking)]
                            for l, i in involved]
                        for combo in itertools.product(*reacts):
                            new_r = dict(rstate)
                            new_r.update({key: new for key, new, _ in combo})
                            new_tasks = list(tasks)
                            new_tasks[n] = done
                            ways = tested * math.prod(w for _, _, w in combo)
                            out += [(tuple((r, i, new_r[(r, i)]) for r, i, _ in resources), tuple(new_tasks))] * ways
        linked = {(l.resource, l.resource_event) for t in self.cell.tasks for l in t.links}
        for n, (rname, ri, states) in enumerate(resources):
            resource = self.cell.resource(rname)
            events = {alt.events[0] for r in resource.rows for alt in r.alternatives
                      if alt.events and alt.events[0] not in resource.requests
                      and (rname, alt.events[0]) not in linked}
            for event in sorted(events):
                for new, ways in self.reactions(resource, event, ri, marking):
                    new_r = list(resources)
                    new_r[n] = (rname, ri, new)
                    out += [(tuple(new_r), tasks)] * ways
            for s in states:  # a timed row ends
                if "|" in s:
                    row = resource.rows[int(s.split("|")[1])]
                    new_r = list(resources)
                    new_r[n] = (rname, ri, tuple(sorted([x for x in states if x != s] + [row.target])))
                    out.append((tuple(new_r), tasks))
        return out


def _marking(built, state):
    """The simulator's state as the net's marking, through the map's names."""
    places = built.unfolding.cell_map["places"]
    by_meaning = {}
    for name, info in places.items():
        if info["kind"] == "phase":
            hearing = info.get("hearing")
            key = (info["block"], info["instance"], info["phase"],
                   tuple(sorted((r, tuple(i)) for r, i in info["holds"].items())),
                   (hearing["row"] - 1, hearing["event"], tuple(map(tuple, hearing["involved"])),
                    tuple(map(tuple, hearing["heard"]))) if hearing else ())
        elif info["kind"] == "state":
            key = (info["block"], info["instance"], info["state"])
        else:
            row = int(info["row_delay"].split(".r")[1].split(".")[0]) - 1
            source = built.cell.resource(info["block"]).rows[row].source
            key = (info["block"], info["instance"], f"{source}|{row}")
        by_meaning[key] = name
    resources, tasks = state
    marked = Counter()
    for r, i, states in resources:
        for s in states:
            marked[by_meaning[(r, i, s)]] += 1
    for task in tasks:
        marked[by_meaning[task]] += 1
    return tuple(sorted(marked.items()))


def _net_graph(built, result):
    names = built.net.place_names

    def marking(s):
        return tuple(sorted((names[p], int(v)) for p, v in enumerate(result.markings[s]) if v))

    edges = Counter((marking(int(s)), marking(int(d))) for s, d in zip(result.src, result.dst))
    return {marking(s) for s in range(result.states)}, edges


cells = st.builds(lambda k, m, v, seed, ti: random_cell_yaml(k, m, v, seed=seed, max_count=2, task_instances=ti),
                  st.integers(1, 3), st.integers(1, 3), st.integers(1, 2), st.integers(0, 10_000), st.integers(1, 2))
MAX_STATES = 4_000  # the simulator is plain Python: larger cells are left to the bench


def _same_as_simulation(text) -> bool:
    """Check the unfolded net of ``text`` against the simulator; False when the net is too large to compare."""
    built = build_cell(parse_cell_yaml(text, "random.yaml"))
    result = explore(built.net, max_states=MAX_STATES)
    if not result.complete:
        return False
    simulator = Simulator(built.cell)
    start = simulator.initial()
    seen, frontier, edges, dead = {start}, [start], Counter(), []
    while frontier:
        state = frontier.pop()
        following = simulator.successors(state)
        if not following:
            dead.append(state)
        for nxt in following:
            edges[(_marking(built, state), _marking(built, nxt))] += 1
            if nxt not in seen:
                seen.add(nxt)
                frontier.append(nxt)
    states, net_edges = _net_graph(built, result)
    assert {_marking(built, s) for s in seen} == states
    assert edges == net_edges
    report = find_deadlocks(built, max_states=MAX_STATES)
    total = [d for d in report.deadlocks if not d.partial]  # partial ones: tests/cell/test_cell_partial.py
    assert len(total) + report.terminations == len(dead)
    blocked = {frozenset((t, i, p) for t, i, p, *_ in s[1] if built.cell.block(t).rows) for s in dead}
    assert {frozenset((v.task, v.instance, v.phase) for v in d.tasks) for d in total} <= blocked
    return True


@settings(max_examples=20)
@given(cells)
def test_unfolding_equals_direct_coloured_simulation(text):
    assume(_same_as_simulation(text))


@pytest.mark.parametrize("seed", [5, 11, 23])
def test_tests_of_other_blocks_states_against_the_simulation(seed):
    """Every task's first acquisition and restart test another block's state or phase (read arcs on any of
    its instances): the net must fire them exactly when, and as often as, the simulator does."""
    text = random_cell_yaml(3, 2, 2, seed=seed, cross_tests=1.0, task_instances=1)
    assert " and R" in text and " and T" in text
    assert _same_as_simulation(text)


def test_generated_cells_deadlock_and_are_reported():
    """Two tasks taking two machines in opposite orders: the generator finds such a cell, and the report
    names the circular wait (the property above checks the count on every random cell)."""
    for seed in range(200):
        text = random_cell_yaml(2, 2, 1, seed=seed, max_acquired=2, two_parts=0.0, timed=0.0, cross_tests=0.0)
        built = build_cell(parse_cell_yaml(text, "random.yaml"))
        report = find_deadlocks(built)
        if report.deadlocks:
            break
    else:
        raise AssertionError("no deadlocking cell among 200 seeds")
    assert report.deadlocks[0].circular_wait




def test_a_service_of_two_of_three_instances_hears_both_completions():
    """Job runs a service on 2 of the 3 machines: the completion is heard from each of the two, on its own
    completion output, in either order, and only then is the job finished."""
    assert _same_as_simulation(TWO_OF_THREE)
    built = build_cell(parse_cell_yaml(TWO_OF_THREE, "two_of_three.yaml"))
    info = built.unfolding.cell_map["transitions"]
    completions = [t for t in built.net.transitions if info[t.name]["block"] == "Job"
                   and info[t.name]["event"] == "end"]
    assert len(completions) == 3 * 4  # C(3, 2) pairs, each heard first from either, then from the other
    for t in completions:
        moved = {row["instance"] for row in info[t.name]["rows"]}
        assert moved == {info[t.name]["hears"][1]} and t.event == f"{moved.pop()}.done"
    heard = {}
    for t in completions:
        pair = tuple(info[t.name]["resources"]["Press"])
        heard.setdefault(pair, set()).add(t.event)
    assert heard == {pair: {f"{i}.done" for i in pair} for pair in [("m1", "m2"), ("m1", "m3"), ("m2", "m3")]}
    # after one machine's completion the job waits for the other: reported in the cell's words
    waiting = next(name for name, p in built.unfolding.cell_map["places"].items() if p.get("hearing"))
    assert built.unfolding.cell_map["places"][waiting]["phase"] == "running"
    assert waiting in unfinished_phase_places(built)
