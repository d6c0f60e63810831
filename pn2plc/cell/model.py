"""The cell description as plain data: resources, tasks, links, instances.

Everything here is already checked by :mod:`pn2plc.cell.reader` (names exist,
rows are consistent); ``where`` fields keep the YAML path of each element so
that later stages can still locate their errors in the file.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pn2plc.cell.expressions import Conjunct

DISCRETE = "discrete"
HYBRID = "hybrid"
ACQUIRE = "acquire"
USE = "use"
RELEASE = "release"


@dataclass(frozen=True)
class Row:
    """One row of a transition function: (state, condition, duration, next state)."""

    index: int  # position in the table (0-based)
    source: str
    condition: str  # as written
    target: str
    delay_ms: int = 0
    alternatives: tuple[Conjunct, ...] = ()  # the condition in disjunctive normal form
    where: tuple = ()


@dataclass(frozen=True)
class DataRow:
    event: str
    data: str
    direction: str  # "input" | "output"


@dataclass(frozen=True)
class ActionRow:
    source: str
    target: str
    actions: str
    data: tuple[str, ...] = ()


@dataclass(frozen=True)
class Mode:
    """A continuous mode C_i = (A_i, B_i, Q_i) with its input u."""

    name: str
    states: tuple[str, ...]
    A: tuple[tuple[float, ...], ...]
    B: tuple[tuple[float, ...], ...]
    u: object = 0


@dataclass(frozen=True)
class Continuous:
    variables: tuple[str, ...]
    initial: tuple
    modes: tuple[Mode, ...]


@dataclass(frozen=True)
class Resource:
    name: str
    kind: str  # DISCRETE | HYBRID
    states: tuple[str, ...]
    initial: tuple[str, ...]
    requests: tuple[str, ...]
    completions: tuple[str, ...]
    rows: tuple[Row, ...]
    data: tuple[DataRow, ...] = ()
    actions: tuple[ActionRow, ...] = ()
    conditions: dict = field(default_factory=dict, hash=False, compare=False)
    continuous: Continuous | None = None
    components: tuple[tuple[str, ...], ...] = ()  # concurrent parts: states linked by rows
    label: str | None = None
    where: tuple = ()

    @property
    def is_task(self) -> bool:
        return False

    def component_of(self, state: str) -> int:
        for index, states in enumerate(self.components):
            if state in states:
                return index
        raise KeyError(state)


@dataclass(frozen=True)
class Link:
    """resourceFunction entry: the task event involves ``count`` instances of ``resource``."""

    event: str  # the task's event
    resource: str
    count: int = 1
    role: str = USE
    resource_event: str = ""  # the resource's event it synchronises with
    where: tuple = ()


@dataclass(frozen=True)
class Task:
    name: str
    phases: tuple[str, ...]
    initial: str
    requests: tuple[str, ...]
    completions: tuple[str, ...]
    rows: tuple[Row, ...]
    links: tuple[Link, ...] = ()
    data: tuple[DataRow, ...] = ()
    actions: tuple[ActionRow, ...] = ()
    conditions: dict = field(default_factory=dict, hash=False, compare=False)
    label: str | None = None
    where: tuple = ()
    priority: int = 0  # scan order of its transitions: smaller first

    @property
    def is_task(self) -> bool:
        return True

    def links_of(self, event: str) -> tuple[Link, ...]:
        return tuple(link for link in self.links if link.event == event)


@dataclass(frozen=True, eq=False)
class Cell:
    name: str
    resources: tuple[Resource, ...]
    tasks: tuple[Task, ...]
    instances: dict  # block name -> tuple of instance names
    source: str | None = None

    def block(self, name: str):
        for block in (*self.resources, *self.tasks):
            if block.name == name:
                return block
        raise KeyError(name)

    def resource(self, name: str) -> Resource:
        for block in self.resources:
            if block.name == name:
                return block
        raise KeyError(name)

    @property
    def blocks(self):
        return (*self.resources, *self.tasks)
