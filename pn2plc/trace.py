"""Input files and trace files of SEMANTICS.md ("Traces").

Input CSV: header ``scan,<signal>,...``, one row per scan, values 0/1; scans
missing from the file repeat the previous row (all FALSE before the first one,
but ENABLE, which is TRUE when the file has no column for it). Two columns are
directives for one scan, not repeated: ``restart`` (empty, ``warm`` or
``cold``: the PLC restarts before the scan) and ``dt`` (the scan's cycle time
in ms); they reach the engines through :func:`scan_row`.
The separator is ``,`` or, throughout the file, ``;`` (a spreadsheet's CSV in
locales with a decimal comma).
Trace CSV: ``scan,M.<place>...,REQ.<controllable>...,FAULT.<uncontrollable>...``,
then ``PIN.<instance>.<pin>...`` for the execute request pins (their value at the
scan's FB call; SEMANTICS.md, "Request handshakes"), LF line ends, plain integers. Both engines write traces through this module, so
"equivalent" can mean "byte-identical".
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass
from typing import Iterable, Iterator, Mapping, Sequence

from pn2plc.errors import Pn2plcError
from pn2plc.model import CONTROLLABLE, UNCONTROLLABLE, did_you_mean

_SCAN = re.compile(r"[0-9]+")
RESTART = "restart"  # the directive columns (SEMANTICS.md, "Traces")
DT = "dt"
_DIRECTIVES = (RESTART, DT)


def control_columns(net, running: Iterable[str] = ()) -> list[str]:
    """The columns an input file may have besides the net's signals: the program's control
    inputs and ``<instance>.NSERVICES`` (or its busy output) of the FB instances in ``running``
    (those that report running services or commands)."""
    from pn2plc.model.handshakes import running_input
    from pn2plc.semantics import CONTROL_INPUTS

    return [*CONTROL_INPUTS, *(running_input(name, net.instances.get(name)) for name in running)]


def default_value(name: str) -> bool:
    """An input's value where the file gives none: FALSE, but ENABLE (TRUE when unconnected)."""
    return name == "ENABLE"


def scan_row(engine, row: Mapping) -> object:
    """One scan of ``engine`` on an input row: its restart first, then the scan with its dt."""
    restart = row.get(RESTART)
    if restart:
        engine.restart(restart)
    return engine.scan(row, dt_ms=row.get(DT))


@dataclass(frozen=True)
class TraceColumns:
    places: tuple[str, ...]
    requests: tuple[str, ...]
    faults: tuple[str, ...]
    pins: tuple[str, ...] = ()  # execute request pins, ``instance.pin``

    @classmethod
    def for_net(cls, net) -> "TraceColumns":
        from pn2plc.model.handshakes import EXECUTE, request_pins

        return cls(
            places=tuple(p.name for p in net.places),
            requests=tuple(t.name for t in net.transitions if t.kind == CONTROLLABLE),
            faults=tuple(t.name for t in net.transitions if t.kind == UNCONTROLLABLE),
            pins=tuple(pin.name for pin in request_pins(net) if pin.handshake == EXECUTE),
        )

    def header(self) -> list[str]:
        return (["scan"] + [f"M.{p}" for p in self.places] + [f"REQ.{t}" for t in self.requests]
                + [f"FAULT.{t}" for t in self.faults] + [f"PIN.{p}" for p in self.pins])


class TraceWriter:
    """Writes trace rows to a text stream, one call per scan."""

    def __init__(self, stream, columns: TraceColumns):
        self._writer = csv.writer(stream, lineterminator="\n")
        self._writer.writerow(columns.header())
        self._width = 1 + len(columns.places) + len(columns.requests) + len(columns.faults) + len(columns.pins)

    def row(self, scan: int, marking: Sequence[int], requests: Sequence[bool], faults: Sequence[bool],
            pins: Sequence[bool] = ()) -> None:
        values = [scan, *(int(m) for m in marking), *(int(bool(r)) for r in requests),
                  *(int(bool(f)) for f in faults), *(int(bool(p)) for p in pins)]
        if len(values) != self._width:
            raise ValueError("trace row does not match the header")
        self._writer.writerow(values)


def trace_text(columns: TraceColumns, rows: Iterable[tuple]) -> str:
    buffer = io.StringIO()
    writer = TraceWriter(buffer, columns)
    for row in rows:
        writer.row(*row)
    return buffer.getvalue()


def inputs_text(inputs: Sequence[str], rows: Sequence[Mapping[str, bool]]) -> str:
    """The input CSV of ``rows`` (scans 0..len-1), as read_inputs reads it back: a row is written
    when it differs from the one before or has a restart or a dt, and the last one always (it sets
    the run's length). The restart and dt columns are written when some row has them."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    directives = [d for d in _DIRECTIVES if d not in inputs and any(row.get(d) for row in rows)]
    writer.writerow(["scan", *inputs, *directives])
    before = {name: default_value(name) for name in inputs}
    for scan, row in enumerate(rows):
        values = {name: bool(row.get(name, default_value(name))) for name in inputs}
        once = [row.get(d) or "" for d in directives]
        if values != before or any(once) or scan == len(rows) - 1:
            writer.writerow([scan, *(int(values[name]) for name in inputs), *once])
        before = values
    return buffer.getvalue()


def read_inputs(path, known_inputs: Sequence[str], scans: int | None = None,
                max_scans: int | None = None) -> Iterator[dict[str, bool]]:
    """Read an input CSV: one {input: bool} mapping per scan, produced lazily.

    Unknown columns are errors (a typo would otherwise silently hold an input FALSE);
    inputs without a column are FALSE in every scan. The file is checked whole
    before the first row is handed out. Without ``scans`` the run lasts up to the
    last row; a file whose last row would make it longer than ``max_scans`` is
    refused at that row (a stray scan number must not start a run of days).
    """
    from pn2plc.io.yamldoc import read_text

    text = read_text(path, what="input file")
    return parse_inputs(text, known_inputs, scans=scans, max_scans=max_scans, file=str(path))


def parse_inputs(text: str, known_inputs: Sequence[str], scans: int | None = None,
                 file: str = "<inputs>", max_scans: int | None = None) -> Iterator[dict[str, bool]]:
    from pn2plc.io.csv_separator import separator_of

    separator = separator_of(((n, line) for n, line in enumerate(text.splitlines(), start=1)), file)
    rows = list(csv.reader(io.StringIO(text), delimiter=separator))
    lines = [i + 1 for i, r in enumerate(rows)]
    numbered = [(n, r) for n, r in zip(lines, rows) if any(cell.strip() for cell in r)]
    if not numbered:
        raise Pn2plcError("the input file is empty (expected a header 'scan,<signal>,...')", file=file, line=1)
    header_line, header = numbered[0]
    header = [h.strip() for h in header]
    if not header or header[0] != "scan":
        raise Pn2plcError("the first column must be 'scan'", file=file, line=header_line, column=1)
    known = set(known_inputs)
    seen: set[str] = set()
    for col, name in enumerate(header[1:], start=2):
        if name in seen:
            raise Pn2plcError(f"duplicate column '{name}'", file=file, line=header_line, column=col)
        seen.add(name)
        if name not in known and name not in _DIRECTIVES:
            hint = did_you_mean(name, known) or (
                f" (the net's inputs are: {', '.join(known_inputs)})" if known_inputs else " (the net has no inputs)")
            raise Pn2plcError(f"column '{name}' is not an input of the net{hint}",
                              file=file, line=header_line, column=col)
    signals = header[1:]
    by_scan: list[tuple[int, dict[str, bool]]] = []
    last = -1
    for line, row in numbered[1:]:
        if len(row) != len(header):
            raise Pn2plcError(f"expected {len(header)} values, found {len(row)}", file=file, line=line)
        cell = row[0].strip()
        if not _SCAN.fullmatch(cell):
            raise Pn2plcError(f"scan number must be a non-negative integer, not {cell!r}",
                              file=file, line=line, column=1)
        scan = int(cell)
        if scan <= last:
            raise Pn2plcError(f"scan {scan} does not come after scan {last}", file=file, line=line, column=1)
        last, last_line = scan, line
        values = {}
        for col, (signal, value) in enumerate(zip(signals, row[1:]), start=2):
            value = value.strip()
            if signal not in known:
                directive = _directive(signal, value, file=file, line=line, column=col)
                if directive is not None:
                    values[signal] = directive
                continue
            if value not in ("0", "1"):
                raise Pn2plcError(f"column '{signal}': value {value!r} is not 0 or 1",
                                  file=file, line=line, column=col)
            values[signal] = value == "1"
        by_scan.append((scan, values))
    total = scans if scans is not None else (last + 1 if by_scan else 0)
    if scans is None and max_scans is not None and total > max_scans:
        raise Pn2plcError(f"the last row is scan {last}: a run of {total} scans, more than the limit of "
                          f"{max_scans} (give --scans N to run fewer, or raise --max-scans)",
                          file=file, line=last_line, column=1)
    if total < 0:
        raise Pn2plcError("the number of scans must not be negative", file=file)
    return _expand(by_scan, known_inputs, total)


def _directive(name: str, value: str, *, file: str, line: int, column: int):
    """The value of a restart or dt cell (None when empty)."""
    if not value:
        return None
    if name == RESTART:
        if value not in ("warm", "cold"):
            raise Pn2plcError(f"column 'restart': value {value!r} is not empty, 'warm' or 'cold'",
                              file=file, line=line, column=column)
        return value
    if not _SCAN.fullmatch(value) or int(value) == 0:
        raise Pn2plcError(f"column 'dt': value {value!r} is not a positive whole number of milliseconds",
                          file=file, line=line, column=column)
    return int(value)


def _expand(by_scan, known_inputs, total: int) -> Iterator[dict[str, bool]]:
    """Rows for scans 0..total-1: a scan missing from the file repeats the previous row, but not
    its restart or dt (they happen once)."""
    defaults = {s: default_value(s) for s in known_inputs}
    current = dict(defaults)
    pending = iter(by_scan)
    upcoming = next(pending, None)
    for k in range(total):
        row = dict(current)
        if upcoming is not None and upcoming[0] == k:
            row = {**defaults, **upcoming[1]}
            current = {s: v for s, v in row.items() if s not in _DIRECTIVES}
            upcoming = next(pending, None)
        yield row
