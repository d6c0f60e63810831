"""Where matiec (checked with the 2024-10 snapshot, 6bb2c33) runs the emitted code differently from
the scan contract, found by running it natively. Said up front by ``generate --target iec`` and the
native executor, so that a divergence they will show is no surprise."""

from __future__ import annotations

from pn2plc.model import TIMED


def zero_delay_transitions(net) -> list[str]:
    """Timed transitions with a 0 ms delay: matiec's TON (lib/timer.txt) sets Q at the earliest on the
    call after the one where IN rises, even with PT = T#0s, so compiled by matiec such a transition
    fires one scan later than the net (and the embedded runtime) fire it."""
    return [t.name for t in net.transitions if t.kind == TIMED and t.delay_ms == 0]


def zero_delay_warning(net) -> str | None:
    names = zero_delay_transitions(net)
    if not names:
        return None
    return (f"timed transition{'s' if len(names) > 1 else ''} {', '.join(names)} ha{'ve' if len(names) > 1 else 's'} "
            f"a 0 ms delay: matiec's TON raises Q one call after IN rises even with PT = T#0s, so compiled by "
            f"matiec {'they fire' if len(names) > 1 else 'it fires'} one scan later than the net (a native run "
            f"diverges there); give a delay of at least one scan (--dt) if the PLC's compiler is matiec")
