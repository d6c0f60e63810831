"""The merged coloured model of a cell, section 4.2.2.

Every task transition synchronised with a service event is merged with the
transitions of the resources the event involves (step 1.1). Its occurrence
colours (step 1.2) are the choices of ``w`` instances out of the ``v`` of each
resource involved (the columns of M_R: ``C(v, w)`` of them) times the task's
own colours. Inside an influenced subnet (definition 4) the task's places
carry the instances it holds, so the colour refinement (step 2) is the
holding of :mod:`pn2plc.cell.holding`: a task place's colours are (task
instance, instances held of each resource held in that phase).

A service completion involving more than one resource instance (``count: 2``,
or links to several resources) is heard from every one of them: the
completion is not one event but one per instance, each on that instance's
own completion output and in any order. Its merged transition therefore has
*hearing* occurrences: each takes one instance's completion (that instance's
rows on the event) and moves the task from its phase, or from a hearing place
saying which instances it has heard so far, to the next hearing place, or to
the row's target phase when it hears the last one (the row's state tests are
checked then). With a single instance the completion is one occurrence, as
in the thesis.

Resources with several concurrent parts (the watcher's service part and its
motion part, started in ``idle`` and ``stopped``) take part in a service event
with one row of every part that has rows on that event, all firing at once;
rows of one part on the same event are alternatives. Internal events (events
the resource does not declare, and conditions with no event at all, such as
a continuous state reaching a threshold) fire row by row.

The result lists coloured places and merged transitions, each transition with
its occurrences; :mod:`pn2plc.cell.unfold` names one place per (place, colour)
and one transition per occurrence.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from pn2plc.cell.blocks import delay_place_name
from pn2plc.cell.holding import holdings
from pn2plc.cell.model import ACQUIRE, RELEASE, Cell
from pn2plc.errors import Pn2plcError

REQUEST = "request"  # a task's service request: controllable, drives resource FB inputs
COMPLETION = "completion"  # a service completion: uncontrollable, listens to an FB output
TASK_INTERNAL = "task"  # a task event involving no resource: the program decides
RESOURCE_INTERNAL = "internal"  # a resource's own event: uncontrollable
DELAY = "delay"  # the end of a timed row


@dataclass(frozen=True)
class ColouredPlace:
    block: str
    key: str  # state or phase name, or the delay place of a timed row
    kind: str  # "state" | "phase" | "delay"
    colours: tuple  # resource: (instance,); task: (instance, ((resource, (instances...)), ...))
    hearing: dict | None = None  # a hearing place: its row, event, those heard, per colour those involved


@dataclass(frozen=True)
class Move:
    """A resource row taking part in an occurrence."""

    resource: str
    instance: str
    row: int
    conjunct: int


@dataclass
class Occurrence:
    colour: tuple  # the binding: (task instance, held colour) or (resource instance,)
    instances: dict  # resource -> instances involved
    moves: tuple  # Moves of resource rows
    pre: dict  # (block, key, colour) -> weight
    post: dict
    reads: tuple = ()  # (block, key, colour) tested, not consumed
    hears: tuple | None = None  # a completion heard from one of several instances: (resource, instance)
    heard: tuple = ()  # the (resource, instance) pairs heard before this occurrence


@dataclass
class MergedTransition:
    block: str  # the task (merged) or resource (internal, delay) it belongs to
    row: int
    conjunct: int
    kind: str  # REQUEST | COMPLETION | TASK_INTERNAL | RESOURCE_INTERNAL | DELAY
    event: str | None  # the block's event, or None
    source: str
    target: str
    links: tuple = ()  # the task's links for the event
    comparisons: tuple = ()
    condition: str = ""
    delay_ms: int = 0
    occurrences: list = field(default_factory=list)

    @property
    def colour_count(self) -> int:
        """Occurrence colours (step 1.2): the occurrences, the hearing ones of one binding counted once."""
        hearing = {(o.colour, tuple(sorted(o.instances.items()))) for o in self.occurrences if o.hears}
        return sum(1 for o in self.occurrences if not o.hears) + len(hearing)


@dataclass
class ColouredModel:
    cell: Cell
    places: dict  # (block, key) -> ColouredPlace
    transitions: list  # MergedTransition
    initial: dict  # (block, key, colour) -> tokens
    holdings: dict  # task -> phase -> holding
    unused_rows: list  # (resource, row index, event): requests no task sends

    def place_colours(self, block: str, key: str) -> tuple:
        return self.places[(block, key)].colours


def build_coloured_model(cell: Cell) -> ColouredModel:
    return _Builder(cell).build()


def _error(cell, block, message, where=None) -> Pn2plcError:
    line, column = where if where else (None, None)
    noun = "task" if block.is_task else "resource"
    return Pn2plcError(message, file=cell.source, line=line, column=column, element=f"{noun} '{block.name}'")


class _Builder:
    def __init__(self, cell: Cell):
        self.cell = cell
        self.instances = {name: cell.instances.get(name, ()) for name in (b.name for b in cell.blocks)}
        self.places: dict = {}
        self.transitions: list = []
        self.initial: dict = {}
        self.holdings = {task.name: holdings(task) for task in cell.tasks}
        self.linked = {(link.resource, link.resource_event) for task in cell.tasks for link in task.links}

    # ------------------------------------------------------------------ places
    def build(self) -> ColouredModel:
        cell = self.cell
        for resource in cell.resources:
            colours = tuple((i,) for i in self.instances[resource.name])
            for state in resource.states:
                self.places[(resource.name, state)] = ColouredPlace(resource.name, state, "state", colours)
                if state in resource.initial:
                    for colour in colours:
                        self.initial[(resource.name, state, colour)] = 1
            for row in resource.rows:
                if row.delay_ms:
                    key = delay_place_name(row)
                    self.places[(resource.name, key)] = ColouredPlace(resource.name, key, "delay", colours)
        for task in cell.tasks:
            held = self.holdings[task.name]
            for phase in task.phases:
                colours = tuple((t, h) for t in self.instances[task.name] for h in self._held_colours(held[phase]))
                self.places[(task.name, phase)] = ColouredPlace(task.name, phase, "phase", colours)
            for t in self.instances[task.name]:
                self.initial[(task.name, task.initial, (t, ()))] = 1
        unused = []
        for task in cell.tasks:
            for row in task.rows:
                for k, conjunct in enumerate(row.alternatives):
                    self._task_transition(task, row, k, conjunct)
        for resource in cell.resources:
            self._resource_transitions(resource, unused)
        return ColouredModel(cell=cell, places=self.places, transitions=self.transitions, initial=self.initial,
                             holdings=self.holdings, unused_rows=unused)

    def _held_colours(self, holding) -> list:
        """Every colour of a held set: per resource held, a choice of ``count`` of its instances."""
        choices = [[(name, subset) for subset in itertools.combinations(self.instances[name], count)]
                   for name, count in holding]
        return [tuple(combo) for combo in itertools.product(*choices)]

    # ------------------------------------------------------------------ tests (read arcs)
    def _test_alternatives(self, tests, own_block: str, own_instance: str) -> list:
        """Per state test, the places that satisfy it; the product gives the alternatives."""
        options = []
        for block, key in tests:
            colours = self.places[(block, key)].colours
            if block == own_block:
                colours = tuple(c for c in colours if c[0] == own_instance)
            options.append([(block, key, c) for c in colours])
        return [tuple(combo) for combo in itertools.product(*options)]

    # ------------------------------------------------------------------ task transitions
    def _task_transition(self, task, row, k, conjunct):
        event = conjunct.events[0] if conjunct.events else None
        links = task.links_of(event) if event else ()
        if not links:
            kind = TASK_INTERNAL
        else:
            kind = REQUEST if event in task.requests else COMPLETION
        merged = MergedTransition(block=task.name, row=row.index, conjunct=k, kind=kind, event=event,
                                  source=row.source, target=row.target, links=links,
                                  comparisons=conjunct.comparisons, condition=row.condition)
        held_before = self.holdings[task.name][row.source]
        for link in links:
            if not self._reacting_parts(self.cell.resource(link.resource), link.resource_event):
                resource = link.resource
                raise _error(self.cell, task, f"transitions[{row.index + 1}]: '{link.event}' needs '{resource}' "
                                              f"but no row of '{resource}' reacts to '{link.resource_event}'",
                             link.where or row.where)
        for t in self.instances[task.name]:
            for held in self._held_colours(held_before):
                held_map = dict(held)
                per_link = []
                for link in links:
                    if link.resource in held_map and link.role != ACQUIRE:
                        per_link.append([held_map[link.resource]])
                    else:
                        per_link.append(list(itertools.combinations(self.instances[link.resource], link.count)))
                for subsets in itertools.product(*per_link):
                    after = dict(held_map)
                    for link, subset in zip(links, subsets):
                        if link.role == ACQUIRE:
                            after[link.resource] = subset
                        elif link.role == RELEASE:
                            del after[link.resource]
                    colour_after = tuple(sorted(after.items()))
                    reactions = [self._reactions(self.cell.resource(link.resource), link.resource_event, instance)
                                 for link, subset in zip(links, subsets) for instance in subset]
                    task_tests = self._test_alternatives(conjunct.tests, task.name, t)
                    involved = tuple((link.resource, i) for link, subset in zip(links, subsets) for i in subset)
                    if kind == COMPLETION and len(involved) > 1:
                        self._hearing(merged, task, row, (t, held), (t, colour_after), links, subsets, involved,
                                      task_tests)
                        continue
                    for combo in itertools.product(task_tests, *reactions):
                        reads, moves = list(combo[0]), []
                        for reaction_moves, reaction_reads in combo[1:]:
                            moves.extend(reaction_moves)
                            reads.extend(reaction_reads)
                        pre = {(task.name, row.source, (t, held)): 1}
                        post = {(task.name, row.target, (t, colour_after)): 1}
                        self._add_moves(moves, pre, post)
                        read_set = tuple(dict.fromkeys(reads))
                        _add_reads(read_set, pre, post)
                        merged.occurrences.append(Occurrence(
                            colour=(t, held), instances={l.resource: s for l, s in zip(links, subsets)},
                            moves=tuple(moves), pre=pre, post=post, reads=read_set))
        self.transitions.append(merged)

    def _hearing(self, merged, task, row, colour, colour_after, links, subsets, involved, task_tests):
        """The occurrences of a completion heard from each of the ``involved`` instances, in any order."""
        event = merged.event
        resource_event = {link.resource: link.resource_event for link in links}
        chosen = any(link.resource not in dict(colour[1]) or link.role == ACQUIRE for link in links)

        def place(heard: tuple) -> tuple:
            if not heard:
                return (task.name, row.source, colour)
            names = "+".join(i for _, i in heard)
            key = f"{row.source}.{event}{self._row_tag(task, row)}.heard_{names}"
            if chosen:  # the instances were chosen at this completion: the place says which
                key += ".of_" + "+".join(i for _, i in involved)
            if (task.name, key) not in self.places:
                info = {"row": row.index, "conjunct": merged.conjunct, "event": event, "phase": row.source,
                        "heard": heard, "involved": {}}  # colour -> the instances involved
                self.places[(task.name, key)] = ColouredPlace(task.name, key, "hearing", (), info)
            cp = self.places[(task.name, key)]
            if colour not in cp.colours:
                cp.hearing["involved"][colour] = involved
                self.places[(task.name, key)] = ColouredPlace(task.name, key, "hearing", cp.colours + (colour,),
                                                              cp.hearing)
            return (task.name, key, colour)

        instances = {link.resource: subset for link, subset in zip(links, subsets)}
        for size in range(len(involved)):
            for heard in itertools.combinations(involved, size):
                for resource, instance in involved:
                    if (resource, instance) in heard:
                        continue
                    after = tuple(x for x in involved if x in heard or x == (resource, instance))
                    last = len(after) == len(involved)
                    source = place(heard)
                    target = (task.name, row.target, colour_after) if last else place(after)
                    reactions = self._reactions(self.cell.resource(resource), resource_event[resource], instance)
                    for tests, (moves, reaction_reads) in itertools.product(task_tests if last else [()],
                                                                          reactions):
                        pre, post = {source: 1}, {target: 1}
                        self._add_moves(moves, pre, post)
                        read_set = tuple(dict.fromkeys(list(tests) + list(reaction_reads)))
                        _add_reads(read_set, pre, post)
                        merged.occurrences.append(Occurrence(
                            colour=colour, instances=dict(instances), moves=tuple(moves), pre=pre, post=post,
                            reads=read_set, hears=(resource, instance), heard=heard))

    @staticmethod
    def _row_tag(task, row) -> str:
        """``.r<n>`` when another row of the task leaves the same phase on the same condition."""
        same = [r for r in task.rows if r.source == row.source and r.condition == row.condition]
        return f".r{row.index + 1}" if len(same) > 1 else ""

    # ------------------------------------------------------------------ how a resource reacts to an event
    def _reacting_parts(self, resource, event) -> dict:
        """part index -> [(row, conjunct)] of the rows reacting to ``event`` in that part."""
        parts: dict[int, list] = {}
        for r in resource.rows:
            for k, alt in enumerate(r.alternatives):
                if alt.events == (event,):
                    parts.setdefault(resource.component_of(r.source), []).append((r, k))
        return dict(sorted(parts.items()))

    def _reactions(self, resource, event, instance) -> list:
        """The ways ``instance`` reacts to ``event``: (moves, reads) pairs.

        Every part that can react does (maximal step): per part, one of its rows
        on the event, or, when the part is in a state with no row on the event
        (or waiting in a timed row), it stays there (a read arc says so). At least
        one part moves; otherwise the event does not happen.
        """
        colour = (instance,)
        options = []
        for part, rows in self._reacting_parts(resource, event).items():
            choices = []
            for r, k in rows:
                alt = r.alternatives[k]
                for reads in self._test_alternatives(alt.tests, resource.name, instance):
                    choices.append(((Move(resource.name, instance, r.index, k),), reads))
            reacting = {r.source for r, _ in rows}
            idle = [s for s in resource.components[part] if s not in reacting]
            idle += [delay_place_name(r) for r in resource.rows if r.delay_ms and resource.component_of(r.source) == part]
            choices += [((), ((resource.name, key, colour),)) for key in idle]
            options.append(choices)
        out = []
        for combo in itertools.product(*options):
            moves = tuple(m for c in combo for m in c[0])
            if moves:
                out.append((moves, tuple(p for c in combo for p in c[1])))
        return out

    def _add_moves(self, moves, pre, post):
        for move in moves:
            resource = self.cell.resource(move.resource)
            row = resource.rows[move.row]
            colour = (move.instance,)
            _bump(pre, (resource.name, row.source, colour))
            target = delay_place_name(row) if row.delay_ms else row.target
            _bump(post, (resource.name, target, colour))

    # ------------------------------------------------------------------ resource transitions
    def _resource_transitions(self, resource, unused):
        """A resource's own events (internal ones, and completions no task waits for), then its timed rows."""
        events = []
        for row in resource.rows:
            for alt in row.alternatives:
                event = alt.events[0] if alt.events else None
                if event is None:
                    raise _error(self.cell, resource, f"transitions[{row.index + 1}]: '{row.condition}' names no "
                                                      f"event; a resource row reacts to an event or to a "
                                                      f"condition of its table", row.where)
                if event in resource.requests:
                    if (resource.name, event) not in self.linked and (resource.name, row.index, event) not in unused:
                        unused.append((resource.name, row.index, event))
                    continue
                if event in resource.completions and (resource.name, event) in self.linked:
                    continue
                if event not in events:
                    events.append(event)
        for event in events:
            parts = self._reacting_parts(resource, event)
            first, k = next(iter(parts.values()))[0]
            alt = first.alternatives[k]
            merged = MergedTransition(block=resource.name, row=first.index, conjunct=k, kind=RESOURCE_INTERNAL,
                                      event=event, source=first.source, target=first.target,
                                      comparisons=alt.comparisons, condition=event)
            for instance in self.instances[resource.name]:
                for moves, reads in self._reactions(resource, event, instance):
                    pre, post = {}, {}
                    self._add_moves(moves, pre, post)
                    read_set = tuple(dict.fromkeys(reads))
                    _add_reads(read_set, pre, post)
                    merged.occurrences.append(Occurrence(colour=(instance,), instances={resource.name: (instance,)},
                                                         moves=moves, pre=pre, post=post, reads=read_set))
            self.transitions.append(merged)
        for row in resource.rows:
            if row.delay_ms:
                merged = MergedTransition(block=resource.name, row=row.index, conjunct=0, kind=DELAY, event=None,
                                          source=row.source, target=row.target, condition=row.condition,
                                          delay_ms=row.delay_ms)
                key = delay_place_name(row)
                for instance in self.instances[resource.name]:
                    colour = (instance,)
                    merged.occurrences.append(Occurrence(colour=colour, instances={resource.name: (instance,)},
                                                         moves=(), pre={(resource.name, key, colour): 1},
                                                         post={(resource.name, row.target, colour): 1}))
                self.transitions.append(merged)


def _bump(arcs: dict, key, weight: int = 1):
    arcs[key] = arcs.get(key, 0) + weight


def _add_reads(reads, pre, post):
    """A test is a self-loop, unless the transition consumes the place anyway."""
    for place in reads:
        if place in pre:
            continue
        pre[place] = 1
        _bump(post, place)


__all__ = ["build_coloured_model", "ColouredModel", "MergedTransition", "Occurrence", "ColouredPlace",
           "REQUEST", "COMPLETION", "TASK_INTERNAL", "RESOURCE_INTERNAL", "DELAY"]
