"""Which resources a task holds in each phase: the influenced subnets of definition 4.

A resource R is held from the phase after an ``acquire`` of R to the phase
before its ``release``: these phases are the influenced subnet IS(T, R, t_f,
t_l), and inside it the task's places carry the colour of the instances
acquired. The holding must not depend on the path that led to a phase (a
phase reached holding R one way and not another would need two colour sets).
"""

from __future__ import annotations

from collections import deque

from pn2plc.cell.model import ACQUIRE, RELEASE, USE, Task
from pn2plc.errors import Pn2plcError

Holding = tuple  # ((resource, count), ...) sorted by resource name


def holdings(task: Task) -> dict[str, Holding]:
    """phase -> the resources held there with their counts (phases never reached hold nothing)."""
    held: dict[str, Holding] = {task.initial: ()}
    queue = deque([task.initial])
    while queue:
        phase = queue.popleft()
        for row in task.rows:
            if row.source != phase:
                continue
            for alternative in row.alternatives:
                after = step(task, row, alternative, dict(held[phase]))
                if row.target not in held:
                    held[row.target] = after
                    queue.append(row.target)
                elif held[row.target] != after:
                    raise _error(task, row, f"phase '{row.target}' is reached holding {_text(after)} here but "
                                            f"{_text(held[row.target])} on another path; a phase must hold the same "
                                            f"resources whichever way it is reached")
    for phase in task.phases:
        held.setdefault(phase, ())
    return held


def step(task: Task, row, alternative, holding: dict) -> Holding:
    for event in alternative.events:
        for link in task.links_of(event):
            if link.role == ACQUIRE:
                if link.resource in holding:
                    raise _error(task, row, f"'{event}' acquires '{link.resource}', which the task already holds "
                                            f"in phase '{row.source}'")
                holding[link.resource] = link.count
            elif link.role == RELEASE:
                if link.resource not in holding:
                    raise _error(task, row, f"'{event}' releases '{link.resource}', which the task does not hold "
                                            f"in phase '{row.source}'")
                if holding[link.resource] != link.count:
                    raise _error(task, row, f"'{event}' releases {link.count} of '{link.resource}' but the task "
                                            f"holds {holding[link.resource]}")
                del holding[link.resource]
            elif link.role == USE and link.resource in holding and holding[link.resource] != link.count:
                raise _error(task, row, f"'{event}' uses {link.count} of '{link.resource}' but the task holds "
                                        f"{holding[link.resource]}")
    return tuple(sorted(holding.items()))


def _text(holding: Holding) -> str:
    return ", ".join(f"{count} {name}" for name, count in holding) if holding else "nothing"


def _error(task, row, message) -> Pn2plcError:
    line, column = row.where if row.where else (None, None)
    return Pn2plcError(f"transitions[{row.index + 1}]: {message}", line=line, column=column,
                       element=f"task '{task.name}'")
