"""SFC -> ST, for targets without SFC (``--target st``).

The chart runs as IEC 61131-3 / CODESYS IecSfc does, one cycle per call:

1. Action control, from the steps active at the start of the cycle: N (while
   active), S/R (stored, reset wins), P/P1 (first active cycle), P0 (cycle after
   deactivation), L (while the step time < duration), D (step time >=
   duration). An action runs while its Q is TRUE (or on a pulse) and once more
   in the cycle its Q falls (the final scan); a BOOL variable named as an
   action follows Q.
2. Transitions, in priority order (the order of the model's transitions out of
   a step): one fires when its step is active, no higher-priority transition
   of that step fired in this cycle, and its condition is TRUE. Steps are
   deactivated and activated together at the end of the cycle, so an activated
   step acts from the next cycle.

Step flags become ``SFC_X_<step>`` (conditions may write ``Step.X``; it is
rewritten). SD, DS, SL and step times ``.T`` in conditions are refused.
"""

from __future__ import annotations

import re
from dataclasses import replace

from pn2plc import iec
from pn2plc.codegen.names import Namer, comment_text
from pn2plc.errors import Pn2plcError

BOOL = iec.Elementary("BOOL")
SUPPORTED = {"N", "S", "R", "P", "P1", "P0", "L", "D"}


def lower_sfc(pou: iec.Pou) -> iec.Pou:
    """The same POU with its SFC body replaced by equivalent ST (and the variables it needs)."""
    body = pou.body
    if not isinstance(body, iec.SfcBody):
        return pou
    used = [v.name for vl in pou.var_lists for v in vl.variables]
    namer = Namer()
    for name in used + [a.name for a in pou.actions]:
        if not namer.taken(name):
            namer.reserve(name)
    steps = [s.name for s in body.steps]
    x = {s: namer.unique(f"SFC_X_{s}") for s in steps}
    on = {s: namer.unique(f"SFC_ON_{s}") for s in steps}
    off = {s: namer.unique(f"SFC_OFF_{s}") for s in steps}
    taken = {s: namer.unique(f"SFC_TAKEN_{s}") for s in steps}
    actions = {a.name: a for a in pou.actions}
    targets: list[str] = []
    for s in body.steps:
        for a in s.actions:
            if a.qualifier not in SUPPORTED:
                raise Pn2plcError(f"SFC of {pou.name}: qualifier {a.qualifier} has no ST lowering yet "
                                  f"(supported: {', '.join(sorted(SUPPORTED))})", element=f"step '{s.name}'")
            if a.qualifier in ("L", "D") and not a.duration:
                raise Pn2plcError(f"qualifier {a.qualifier} needs a duration", element=f"step '{s.name}'")
            if a.name not in targets:
                targets.append(a.name)
    bools = {v.name for vl in pou.var_lists for v in vl.variables if v.type == BOOL}
    for a in targets:
        if a not in actions and a not in bools:
            raise Pn2plcError(f"SFC of {pou.name}: action '{a}' is neither an action of the POU nor a BOOL "
                              f"variable (FB instances as actions have no ST lowering yet)")
    q = {a: namer.unique(f"SFC_Q_{a}") for a in targets}
    qn = {a: namer.unique(f"SFC_QN_{a}") for a in targets}
    qp = {a: namer.unique(f"SFC_QP_{a}") for a in targets}
    stored = {a: namer.unique(f"SFC_S_{a}") for a in targets}
    reset = {a: namer.unique(f"SFC_R_{a}") for a in targets}
    qprev = {a: namer.unique(f"SFC_QPREV_{a}") for a in targets}
    timers = {}
    for s in body.steps:
        for k, a in enumerate(s.actions):
            if a.qualifier in ("L", "D"):
                timers[(s.name, k)] = namer.unique(f"SFC_TMR_{s.name}_{k + 1}")
    fire = [namer.unique(f"SFC_FIRE_{k + 1}") for k in range(len(body.transitions))]

    def cond_text(text: str) -> str:
        """ST of a condition or an action body, with step flags ``Step.X`` renamed."""
        for s in steps:
            text = re.sub(rf"\b{re.escape(s)}\.X\b", x[s], text, flags=re.IGNORECASE)
            if re.search(rf"\b{re.escape(s)}\.T\b", text, flags=re.IGNORECASE):
                raise Pn2plcError(f"SFC of {pou.name}: step times ({s}.T) have no ST lowering yet")
        return text

    out: list[str] = ["(* SFC lowered to ST: 1. action control *)"]
    for a in targets:
        out += [f"{qn[a]} := FALSE;", f"{qp[a]} := FALSE;", f"{reset[a]} := FALSE;"]
    for s in body.steps:
        if not s.actions:
            continue
        out.append(f"(* step {comment_text(s.name)} *)")
        for k, a in enumerate(s.actions):
            if (s.name, k) in timers:
                tmr = timers[(s.name, k)]
                # the step time restarts at every activation, also when a step re-enters itself
                out.append(f"IF {on[s.name]} THEN {tmr}(IN := FALSE, PT := {a.duration}); END_IF;")
                out.append(f"{tmr}(IN := {x[s.name]}, PT := {a.duration});")
        live = [(k, a) for k, a in enumerate(s.actions) if a.qualifier != "P0"]
        if live:
            out.append(f"IF {x[s.name]} THEN")
            for k, a in live:
                n = a.name
                if a.qualifier == "N":
                    out.append(f"    {qn[n]} := TRUE;")
                elif a.qualifier == "S":
                    out.append(f"    {stored[n]} := TRUE;")
                elif a.qualifier == "R":
                    out.append(f"    {reset[n]} := TRUE;")
                elif a.qualifier in ("P", "P1"):
                    out.append(f"    IF {on[s.name]} THEN {qp[n]} := TRUE; END_IF;")
                elif a.qualifier == "L":
                    out.append(f"    IF NOT {timers[(s.name, k)]}.Q THEN {qn[n]} := TRUE; END_IF;")
                elif a.qualifier == "D":
                    out.append(f"    IF {timers[(s.name, k)]}.Q THEN {qn[n]} := TRUE; END_IF;")
            out.append("END_IF;")
        for k, a in enumerate(s.actions):
            if a.qualifier == "P0":
                out.append(f"IF {off[s.name]} THEN {qp[a.name]} := TRUE; END_IF;")
    for a in targets:
        out.append(f"IF {reset[a]} THEN {stored[a]} := FALSE; END_IF;")
        out.append(f"{q[a]} := {qn[a]} OR {stored[a]};")
        if a in actions:
            text = cond_text(actions[a].body.text)  # actions may read step flags too
            out.append(f"IF {q[a]} OR {qp[a]} OR {qprev[a]} THEN")
            out.append(f"    (* action {comment_text(a)} *)")
            out += ["    " + line if line else "" for line in text.split("\n")]
            out.append("END_IF;")
        else:
            out.append(f"{a} := {q[a]} OR {qp[a]};")
        out.append(f"{qprev[a]} := {q[a]};")
    out.append("(* 2. transitions, in priority order; steps change together at the end *)")
    for s in steps:
        out.append(f"{taken[s]} := FALSE;")
    for k, tr in enumerate(body.transitions):
        out.append(f"{fire[k]} := FALSE;")
        out.append(f"IF {x[tr.source]} AND NOT {taken[tr.source]} THEN")
        out.append(f"    IF {cond_text(tr.condition)} THEN")
        out.append(f"        {taken[tr.source]} := TRUE;")
        out.append(f"        {fire[k]} := TRUE;")
        out.append("    END_IF;")
        out.append("END_IF;")
    for s in steps:
        out.append(f"{off[s]} := {taken[s]};")
        out.append(f"{on[s]} := FALSE;")
        out.append(f"IF {taken[s]} THEN {x[s]} := FALSE; END_IF;")
    for k, tr in enumerate(body.transitions):
        out.append(f"IF {fire[k]} THEN")
        out.append(f"    IF NOT {x[tr.target]} THEN")
        out.append(f"        {x[tr.target]} := TRUE;")
        out.append(f"        {on[tr.target]} := TRUE;")
        out.append("    END_IF;")
        out.append(f"    {off[tr.target]} := FALSE;")
        out.append("END_IF;")

    initial = {s.name for s in body.steps if s.initial}
    variables = []
    for s in steps:
        flag = "TRUE" if s in initial else None
        variables += [iec.Variable(x[s], BOOL, flag, comment_text(f"step {s} active")),
                      iec.Variable(on[s], BOOL, flag), iec.Variable(off[s], BOOL), iec.Variable(taken[s], BOOL)]
    for a in targets:
        variables += [iec.Variable(v[a], BOOL) for v in (q, qn, qp, stored, reset, qprev)]
    variables += [iec.Variable(name, iec.Derived("TON")) for name in timers.values()]
    variables += [iec.Variable(name, BOOL) for name in fire]
    lists = tuple(pou.var_lists) + (iec.VarList("VAR", tuple(variables)),)
    kept = tuple(a for a in pou.actions if a.name not in targets)
    return replace(pou, var_lists=lists, body=iec.StBody("\n".join(out)), actions=kept)
