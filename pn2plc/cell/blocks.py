"""The net of one block, section 4.2.1: before merging and before colours.

A place per state (phase), an immediate transition per row of the transition
function synchronised with its condition, and for a row with a duration an
extra place and a timed transition. A hybrid resource adds its continuous
place and one continuous transition per mode, with self-loops on the
continuous place and on the states where the mode is admissible; these are
annotations (the P/T pipeline carries them, nothing fires them).
"""

from __future__ import annotations

from dataclasses import dataclass

from pn2plc.model import CONTROLLABLE, TIMED, UNCONTROLLABLE, PetriNet, Place, Transition


@dataclass(frozen=True)
class ContinuousPart:
    place: str  # p_c
    initial: tuple
    variables: tuple
    transitions: tuple  # (mode, self-loop discrete places, "A x + B u")


@dataclass(frozen=True)
class BlockNet:
    block: str
    net: PetriNet  # discrete part, one instance, uncoloured
    row_transitions: tuple  # per row: the name of its immediate transition
    delay_places: dict  # row index -> extra place name
    continuous: ContinuousPart | None = None

    @property
    def discrete_places(self) -> int:
        return len(self.net.places)

    @property
    def discrete_transitions(self) -> int:
        return sum(1 for t in self.net.transitions if t.kind != TIMED)

    @property
    def timed_transitions(self) -> int:
        return sum(1 for t in self.net.transitions if t.kind == TIMED)


def delay_place_name(row) -> str:
    return f"{row.source}_{row.target}.r{row.index + 1}.timing"


def block_net(block) -> BlockNet:
    states = block.phases if block.is_task else block.states
    initial = (block.initial,) if block.is_task else block.initial
    places = [Place(name=s, marking=1 if s in initial else 0) for s in states]
    transitions, row_names, delays = [], [], {}
    for row in block.rows:
        name = f"t{row.index + 1}"
        row_names.append(name)
        kind = CONTROLLABLE if block.is_task or _is_request(block, row) else UNCONTROLLABLE
        label = row.condition
        if row.delay_ms:
            extra = delay_place_name(row)
            delays[row.index] = extra
            places.append(Place(name=extra))
            transitions.append(Transition(name=name, kind=kind, pre={row.source: 1}, post={extra: 1}, label=label))
            transitions.append(Transition(name=f"{name}*", kind=TIMED, delay_ms=row.delay_ms, pre={extra: 1},
                                          post={row.target: 1}))
        else:
            transitions.append(Transition(name=name, kind=kind, pre={row.source: 1}, post={row.target: 1},
                                          label=label))
    continuous = None
    if not block.is_task and block.continuous is not None:
        spec = block.continuous
        continuous = ContinuousPart(
            place="pc", initial=spec.initial, variables=spec.variables,
            transitions=tuple((mode.name, mode.states, f"A_{mode.name} x + B_{mode.name} u (u = {mode.u})")
                              for mode in spec.modes))
    return BlockNet(block=block.name, net=PetriNet(name=block.name, places=places, transitions=transitions),
                    row_transitions=tuple(row_names), delay_places=delays, continuous=continuous)


def _is_request(block, row) -> bool:
    return any(event in block.requests for alt in row.alternatives for event in alt.events)
