"""A memory budget in bytes for every search over a state space.

A state count bounds nothing: a marking costs (places x item size) bytes, and
one frontier's successors cost (successors x places) before any of them is
deduplicated. Searches therefore charge what they hold, in bytes, against a
``MemoryBudget`` and stop cleanly when it is reached.

Use::

    budget = MemoryBudget(parse_memory_size("512MiB"))
    try:
        budget.charge(rows * row_bytes, "stored markings")     # kept until the end
        with budget.reserve(successor_bytes, "successors"):    # released on exit
            ...
    except BudgetExceeded as stop:
        complete, reason = False, str(stop)   # report what was not proven

``budget.reached`` stays True once a charge was refused, so a caller that
catches ``BudgetExceeded`` deep inside can still tell afterwards.
``explore(net, budget=...)`` never raises it: it stops, says why in
``result.reason`` and leaves ``result.nbytes`` charged while the caller holds
the result (``budget.release(result.nbytes)`` once it is dropped), so several
searches of one command share one budget honestly.
``budget.rows_that_fit(row_bytes)`` sizes a batch so that it fits the rest.
The budget counts the search's own data (markings, successors, edges); the
interpreter and libraries come on top, so choose the limit with some margin.
"""

from __future__ import annotations

import re
from contextlib import contextmanager

from pn2plc.errors import Pn2plcError

DEFAULT_MAX_MEMORY = 2 * 1024 ** 3  # bytes: 2 GiB

# K/M/G/T and KiB/MiB/GiB/TiB are binary (as in ulimit and container limits); KB/MB/GB/TB decimal.
_UNITS = {"": 1, "b": 1,
          "k": 1024, "kib": 1024, "kb": 1000,
          "m": 1024 ** 2, "mib": 1024 ** 2, "mb": 1000 ** 2,
          "g": 1024 ** 3, "gib": 1024 ** 3, "gb": 1000 ** 3,
          "t": 1024 ** 4, "tib": 1024 ** 4, "tb": 1000 ** 4}
_SIZE = re.compile(r"\s*(\d+(?:\.\d+)?)\s*([a-zA-Z]*)\s*")


def parse_memory_size(text: str, option: str = "--max-memory") -> int:
    """Bytes in ``text``: ``2GiB``, ``512MiB``, ``1G``, ``100M``, ``1.5GB`` or plain bytes (``4096``).

    Raises Pn2plcError naming ``option`` for anything else, or a size below 1 MiB
    (no search can do anything useful in less).
    """
    try:
        return memory_size_bytes(text)
    except ValueError as problem:
        raise Pn2plcError(f"{option}: {problem}") from None


def memory_size_bytes(text: str) -> int:
    """``parse_memory_size`` without the option: ValueError says what is wrong with ``text``."""
    match = _SIZE.fullmatch(text or "")
    unit = match and _UNITS.get(match.group(2).lower())
    if not match or unit is None:
        raise ValueError(f"{text!r} is not a memory size (expected e.g. 2GiB, 512MiB, 1G, 100M or a number "
                         f"of bytes)")
    value = int(float(match.group(1)) * unit)
    if value < 1024 ** 2:
        raise ValueError(f"{text!r} is below the smallest budget, 1MiB")
    available = memory_available()
    if available is not None and value > available:
        # the search would be killed by the system long before it stopped at its budget
        raise ValueError(f"{text!r} is more than the {format_size(available)} of memory this process can have "
                         f"(choose at most that, with a margin for the interpreter)")
    return value


def memory_available() -> int | None:
    """The most memory this process can have: physical RAM, a cgroup (container) limit and an
    address-space rlimit, whichever is smallest; None where none can be read."""
    import os
    import resource

    limits = []
    try:
        limits.append(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"))
    except (ValueError, OSError, AttributeError):  # not a POSIX system that reports it
        pass
    for cgroup in ("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"):
        try:
            with open(cgroup) as f:
                text = f.read().strip()
        except OSError:
            continue
        if text.isdigit() and int(text) < 2 ** 60:  # "max" or a huge number: no limit
            limits.append(int(text))
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft != resource.RLIM_INFINITY:
        limits.append(soft)
    return min(limits) if limits else None


def format_size(nbytes: int) -> str:
    """``2GiB``, ``512MiB``, ``1.5KiB``: the form parse_memory_size reads back."""
    for unit, scale in (("TiB", 1024 ** 4), ("GiB", 1024 ** 3), ("MiB", 1024 ** 2), ("KiB", 1024)):
        if nbytes >= scale:
            value = nbytes / scale
            return f"{value:.0f}{unit}" if value == int(value) else f"{value:.1f}{unit}"
    return f"{nbytes}B"


class BudgetExceeded(Exception):
    """A search needed more memory than its budget allows; callers catch it to stop cleanly."""

    def __init__(self, limit: int, needed: int, what: str):
        super().__init__(f"memory budget of {format_size(limit)} reached ({what}: "
                         f"{format_size(needed)} needed in all)")
        self.limit = limit
        self.needed = needed
        self.what = what


class MemoryBudget:
    """Bytes a search may hold: ``charge`` what is kept, ``reserve`` what is held for a while."""

    def __init__(self, limit: int = DEFAULT_MAX_MEMORY):
        if limit < 1:
            raise ValueError("a memory budget must be at least one byte")
        self.limit = int(limit)
        self.used = 0
        self.peak = 0
        self.reached = False

    @property
    def remaining(self) -> int:
        return max(self.limit - self.used, 0)

    def fits(self, nbytes: int) -> bool:
        """Would ``nbytes`` more fit? (charges nothing)"""
        return self.used + nbytes <= self.limit

    def charge(self, nbytes: int, what: str = "search data") -> None:
        """Count ``nbytes`` as held from now on, or raise BudgetExceeded (and set ``reached``)."""
        nbytes = int(nbytes)
        if self.used + nbytes > self.limit:
            self.reached = True
            raise BudgetExceeded(self.limit, self.used + nbytes, what)
        self.used += nbytes
        self.peak = max(self.peak, self.used)

    def release(self, nbytes: int) -> None:
        self.used = max(self.used - int(nbytes), 0)

    @contextmanager
    def reserve(self, nbytes: int, what: str = "temporary data"):
        """Charge ``nbytes`` for the duration of a ``with`` block (successors in flight)."""
        self.charge(nbytes, what)
        try:
            yield
        finally:
            self.release(nbytes)

    def rows_that_fit(self, row_bytes: int, at_most: int | None = None) -> int:
        """How many rows of ``row_bytes`` fit in what is left (0 when none does)."""
        rows = self.remaining // max(int(row_bytes), 1)
        return int(rows if at_most is None else min(rows, at_most))

    def __repr__(self) -> str:
        return f"MemoryBudget({format_size(self.limit)}, used={format_size(self.used)})"
