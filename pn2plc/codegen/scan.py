"""The scan of the coordination program, shared by both code styles.

One function writes the five steps of the scan contract (SEMANTICS.md) as ST;
a *style* object says how to read the marking, test enabling, fire and flag a
transition (flat: a marking array and inline updates; oop: PN_PLACE and
PN_TRANSITION instances). Work per scan follows change: a transition is
evaluated only while its candidate flag is set, and flags are grouped
(``GROUP_SIZE`` per group, one flag per phase on top) so a quiescent scan tests
a handful of flags plus the change detection of the inputs.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from pn2plc.codegen import iec
from pn2plc.codegen.names import comment_text
from pn2plc.codegen.plan import GROUP_SIZE, NetPlan
from pn2plc.codegen.standard_fbs import write_standard_call
from pn2plc.model import RISING, TIMED, UNCONTROLLABLE, format_duration

PHASE_NAMES = {"U": "uncontrollable", "T": "timed", "C": "controllable"}


class Lines:
    """ST text with 1-based line numbers, so the mapping can point into the body.

    Lines are joined into chunks as they come rather than kept as millions of
    small strings: a 100k-transition body is 3 million lines, and that many live
    objects cost memory and cache misses that made generation grow faster than
    the net."""

    CHUNK = 4096  # lines per joined chunk

    def __init__(self):
        self._chunks: list[str] = []
        self._pending: list[str] = []
        self._count = 0
        self.depth = 0

    def __call__(self, text: str = "") -> int:
        self._pending.append(("    " * self.depth + text) if text else "")
        if len(self._pending) == self.CHUNK:
            self._chunks.append("\n".join(self._pending))
            self._pending = []
        self._count += 1
        return self._count

    def comment(self, text: str) -> int:
        return self(f"(* {comment_text(text)} *)")

    def indent(self):
        self.depth += 1

    @contextmanager
    def block(self, opening: str, closing: str = "END_IF;") -> Iterator[int]:
        """``opening``, the statements written inside the ``with`` one level in, then
        ``closing``; yields the opening's line number."""
        line = self(opening)
        self.indent()
        yield line
        self.dedent()
        self(closing)

    def otherwise(self, text: str = "ELSE") -> None:
        """``ELSE`` (or ``ELSIF ...``) inside a block."""
        self.dedent()
        self(text)
        self.indent()

    def dedent(self):
        self.depth -= 1

    @property
    def next_line(self) -> int:
        return self._count + 1

    def text(self) -> str:
        return "\n".join(self._chunks + (["\n".join(self._pending)] if self._pending else []))


def group_flag(phase: str, group: int) -> str:
    return f"PN_CG_{phase}[{group}]"


def any_flag(phase: str) -> str:
    return f"PN_ANY_{phase}"


def write_scan(plan: NetPlan, style, out: Lines, mapping: dict) -> None:
    """The body of the coordination program after the style's own preamble."""
    net = plan.net
    # By index: the line records, looked up once (no hashing of names per firing).
    transition_lines = [mapping["transitions"][t.name]["lines"] for t in net.transitions]
    place_lines = [mapping["places"][p.name]["lines"] for p in net.places]

    def fired(t: int, extra=()):
        """Fire t, then the statements that follow a successful firing."""
        after = list(extra) + style.after_fire(plan, t)
        first, touched = style.fire(plan, t, out, after)
        transition_lines[t]["fire"] = first
        for p, line in touched.items():
            place_lines[p].append(line)

    # --- 0. pulses of the previous scan ----------------------------------------
    if plan.fault_index:
        out.comment("0. FAULT flags are TRUE for one scan only")
        with out.block("IF PN_FAULT_PENDING THEN"):
            out("PN_FAULT_PENDING := FALSE;")
            if len(plan.fault_index) == 1:  # matiec (6bb2c33) runs a FOR k := 1 TO 1 loop zero times
                out("FAULT[1] := FALSE;")
            else:
                with out.block(f"FOR PN_K := 1 TO {len(plan.fault_index)} DO", "END_FOR;"):
                    out("FAULT[PN_K] := FALSE;")

    # --- 1. events: change detection of every BOOL the net reads -----------------
    watched = [s for s in range(len(plan.sources)) if plan.on_rise.get(s) or plan.on_fall.get(s)]
    if watched:
        out.comment("1. events: a changed signal, guard or switch marks the transitions it may fire")
    for start in range(0, len(watched), GROUP_SIZE):
        chunk = watched[start:start + GROUP_SIZE]
        cond = " OR ".join(f"({plan.sources[s].expr} <> PN_MEM[{mapping['_mem'][s]}])" for s in chunk)
        with out.block(f"IF {cond} THEN"):
            for s in chunk:
                src = plan.sources[s]
                mem = f"PN_MEM[{mapping['_mem'][s]}]"
                with out.block(f"IF {src.expr} <> {mem} THEN"):
                    out(f"{mem} := {src.expr};")
                    for condition, targets in ((src.expr, plan.on_rise.get(s)),
                                               (f"NOT {src.expr}", plan.on_fall.get(s))):
                        if targets:  # the transitions this edge may fire or release
                            with out.block(f"IF {condition} THEN"):
                                style.mark(plan, targets, out)

    # --- 2..4. the three phases ----------------------------------------------------
    headings = {"U": "2. uncontrollable phase: triggered and enabled fires; a rising edge that "
                     "finds the transition disabled is a FAULT",
                "T": "3. timed phase: on-delay timer per transition, IN := enabled",
                "C": "4. controllable phase: one pass in priority order; a firing pulses its request"}
    for phase in ("U", "T", "C"):
        groups = plan.groups(phase)
        if not groups:
            continue
        out.comment(headings[phase])
        with out.block(f"IF {any_flag(phase)} THEN"):
            out(f"{any_flag(phase)} := FALSE;")
            for g, members in enumerate(groups, start=1):
                with out.block(f"IF {group_flag(phase, g)} THEN"):
                    out(f"{group_flag(phase, g)} := FALSE;")
                    for t in members:
                        out.comment(plan.arcs_comment(t))
                        write_transition(plan, style, out, t, phase, g, transition_lines[t], fired)

    # --- 5. event-based FB calls ------------------------------------------------------
    calls = [i for i in plan.instances if i.call != "never"]
    if calls:
        out.comment("5. FB calls: a service FB runs when one of its requests is TRUE or a service is running")
    for inst in calls:
        if inst.standard is not None:
            mapping["instances"][inst.original]["line"] = write_standard_call(inst, out)
            continue
        pins: dict[str, list] = {}
        for pin, req in inst.requests:
            pins.setdefault(pin, []).append(req)
        args = ", ".join(f"{pin} := {' OR '.join(reqs)}" for pin, reqs in pins.items())
        call = f"{inst.name}({args});"
        line_info = mapping["instances"][inst.original]
        if inst.call == "always" or not inst.requests:
            line_info["line"] = out(call)
            continue
        terms = list(dict.fromkeys(r for _p, r in inst.requests))
        if inst.has_nservices:
            terms.append(f"({inst.name}.NSERVICES > 0)")
        with out.block(f"IF {' OR '.join(terms)} THEN"):
            line_info["line"] = out(call)


def write_transition(plan: NetPlan, style, out: Lines, t: int, phase: str, g: int, entry: dict, fired) -> None:
    """Evaluate one candidate transition of its phase; ``entry`` records the lines."""
    tr = plan.net.transitions[t]
    cand = style.candidate(plan, t)
    if tr.kind == TIMED:
        k = plan.timer_index[t]
        pt = format_duration(tr.delay_ms)
        timer = style.timer(plan, k)
        with out.block(f"IF {cand} OR PN_TIMING[{k}] THEN") as entry["evaluate"]:
            out(f"{cand} := FALSE;")
            out(f"PN_TIMING[{k}] := {style.enabled(plan, t)};")
            out(f"{timer}(IN := PN_TIMING[{k}], PT := {pt});")
            with out.block(f"IF {timer}.Q THEN"):
                out(f"{timer}(IN := FALSE, PT := {pt});")
                out(f"PN_TIMING[{k}] := FALSE;")
                fired(t)
            with out.block(f"IF PN_TIMING[{k}] THEN"):  # still running: evaluate again next scan
                out(f"{group_flag(phase, g)} := TRUE;")
                out(f"{any_flag(phase)} := TRUE;")
        return
    with out.block(f"IF {cand} THEN") as entry["evaluate"]:
        out(f"{cand} := FALSE;")
        if tr.kind == UNCONTROLLABLE and tr.edge == RISING:
            with out.block(f"IF {style.enabled(plan, t)} THEN"):
                fired(t)
                out.otherwise()
                entry["fault"] = out(f"FAULT[{plan.fault_index[t]}] := TRUE;")
                out("FAULT_COUNT := FAULT_COUNT + 1;")
                out("PN_FAULT_PENDING := TRUE;")
        elif tr.kind == UNCONTROLLABLE:  # level
            sig = plan.sources[plan.signal_source[t]].expr
            with out.block(f"IF {sig} AND {style.enabled(plan, t)} THEN"):
                fired(t)
        else:  # controllable
            req = plan.requests[t]
            out(f"{req} := FALSE;")
            cond = style.enabled(plan, t)
            if t in plan.guard_source:
                cond = f"{plan.sources[plan.guard_source[t]].expr} AND {cond}"
            with out.block(f"IF {cond} THEN"):
                fired(t, extra=[f"{req} := TRUE;"])


def write_pointer_bindings(plan: NetPlan, instances, out: Lines) -> None:
    """Pointer bindings as assignments at the top of every scan: the same value each
    time, so an online change that moves an instance cannot leave a pointer stale
    (an initialiser runs only once)."""
    lines = [f"{inst.name}.{pin} := {value};" for inst in instances for pin, value in inst.bindings
             if pin in inst.pointers]
    if not lines:
        return
    why = "portable compilers lack reference initialisers" if plan.pointers_in_body else \
        "an online change may move an instance"
    out.comment(f"pointer bindings of the FB instances, every scan ({why})")
    for line in lines:
        out(line)


def timer_element(k: int) -> str:
    return f"PN_TMR[{k}]"


def timer_array(plan: NetPlan) -> list:
    """One on-delay timer per timed transition, as an ARRAY OF TON."""
    return [iec.Variable("PN_TMR", iec.Array(((1, len(plan.timer_index)),), iec.Derived("TON")), None,
                         "one on-delay timer per timed transition")]


def flag_declarations(plan: NetPlan) -> list:
    """(name, size, initial) of the candidate machinery shared by both styles."""
    out = []
    for phase in ("U", "T", "C"):
        n = len(plan.groups(phase))
        if n:
            out.append((any_flag(phase), None, "TRUE"))
            out.append((f"PN_CG_{phase}", n, f"[{n}(TRUE)]" if n > 1 else "[TRUE]"))
    return out


def run_length(values) -> str:
    """``[1, 3(0), 2]``: IEC array initialiser with repetition factors."""
    items = []
    values = list(values)
    i = 0
    while i < len(values):
        j = i
        while j < len(values) and values[j] == values[i]:
            j += 1
        n = j - i
        items.append(f"{n}({values[i]})" if n > 1 else str(values[i]))
        i = j
    return "[" + ", ".join(items) + "]"


def mark_statements(plan: NetPlan, targets, flag) -> list:
    """Statements that set the candidate flags of ``targets`` plus their group and phase flags."""
    lines = []
    groups, phases = [], []
    for t in dict.fromkeys(targets):
        lines.append(f"{flag(t)} := TRUE;")
        phase, g = plan.group_of[t]
        if (phase, g) not in groups:
            groups.append((phase, g))
        if phase not in phases:
            phases.append(phase)
    lines += [f"{group_flag(p, g)} := TRUE;" for p, g in groups]
    lines += [f"{any_flag(p)} := TRUE;" for p in phases]
    return lines


__all__ = ["Lines", "write_scan", "write_pointer_bindings", "timer_array", "timer_element", "flag_declarations", "run_length", "mark_statements", "PHASE_NAMES"]
