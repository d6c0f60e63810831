"""Reading and writing nets: net.yaml (both styles), PNML, and Pre/Post matrices.

``load_net(path)`` picks the reader from the file suffix; ``save_net(net, path)``
writes the canonical arc-style net.yaml atomically. Every problem with an
input file is a :class:`pn2plc.errors.Pn2plcError` naming the file, line,
column and element.
"""

from __future__ import annotations

import re
from pathlib import Path

from pn2plc.errors import Pn2plcError
from pn2plc.gc_pause import paused_gc
from pn2plc.io.yaml_net import dump_net_yaml, parse_net_yaml, read_net_yaml, write_net_yaml
from pn2plc.io.yamldoc import DEFAULT_MAX_BYTES
from pn2plc.io.schema_check import net_schema

YAML_SUFFIXES = (".yaml", ".yml")
PNML_SUFFIXES = (".pnml",)

__all__ = ["load_net", "save_net", "dump_net_yaml", "parse_net_yaml", "read_net_yaml", "net_schema",
           "DEFAULT_MAX_BYTES", "YAML_SUFFIXES", "PNML_SUFFIXES"]


def load_net(path, *, max_bytes: int | None = DEFAULT_MAX_BYTES, supervisor: bool = False, **options):
    """Load a net from ``path``, choosing the reader by suffix.

    - ``.yaml`` / ``.yml``: net.yaml, arc or matrix style. ``max_bytes`` (default
      16 MiB or ``$PN2PLC_MAX_INPUT_BYTES``; ``None`` for no limit) refuses larger
      files before reading them.
    - ``.pnml``, and ``.xml`` whose root element is ``pnml``: PNML through
      :func:`pn2plc.io.pnml.read_pnml`; ``options`` (``net_id``,
      ``uncontrollable``, ``side_file``) and an explicit ``max_bytes`` are
      passed on to it.

    Every net is checked for what a PLC program needs (:func:`pn2plc.validate.validate_net`;
    ``supervisor=True``: and that a supervisor can enforce its constraints).
    Raises Pn2plcError for unreadable or malformed files and unknown suffixes.
    """
    with paused_gc():  # a big net is millions of long-lived objects (see pn2plc.gc_pause)
        return _load_net(Path(path), max_bytes, supervisor, options)


def _load_net(path: Path, max_bytes, supervisor: bool, options: dict):
    suffix = path.suffix.lower()
    if suffix in YAML_SUFFIXES:
        if options:
            raise TypeError(f"net.yaml files take no options {sorted(options)}")
        return read_net_yaml(path, max_bytes=max_bytes, supervisor=supervisor)
    if suffix in PNML_SUFFIXES or (suffix == ".xml" and _is_pnml(path)):
        if max_bytes is not DEFAULT_MAX_BYTES:  # the PNML reader has its own default
            options["max_bytes"] = max_bytes
        return _read_pnml(path, supervisor, **options)
    if suffix == ".xml":
        raise Pn2plcError("this XML file is not PNML (its root element is not 'pnml')", file=str(path))
    raise Pn2plcError(f"unknown net file type {suffix or '(no suffix)'!r}; expected .yaml, .yml or .pnml",
                      file=str(path))


def save_net(net, path) -> None:
    """Write ``net`` to ``path`` atomically: canonical arc-style net.yaml for .yaml/.yml,
    PNML for .pnml. Same net, same bytes; ``load_net(path) == net``.
    """
    suffix = Path(path).suffix.lower()
    if suffix in PNML_SUFFIXES:
        from pn2plc.io.pnml import write_pnml

        write_pnml(net, path)
    elif suffix in (".yaml", ".yml"):
        write_net_yaml(net, path)
    else:
        raise Pn2plcError(f"cannot write a net as {suffix or '(no suffix)'!r}; use .yaml, .yml or .pnml",
                          file=str(path))


def _read_pnml(path, supervisor: bool, **options):
    from pn2plc.errors import ModelError
    from pn2plc.io.pnml import read_pnml
    from pn2plc.validate import validate_net

    net = read_pnml(path, **options)
    try:
        validate_net(net, supervisor=supervisor)  # what the net.yaml reader checks too (PNML elements carry no positions here)
    except ModelError as error:
        raise error.located(file=str(path)) from None
    return net


_ROOT = re.compile(rb"<(?![?!])\s*(?:[\w.-]+:)?([\w.-]+)")


def _is_pnml(path: Path) -> bool:
    """Whether the first element of an XML file is ``pnml`` (looks at the first 64 KiB only)."""
    try:
        with open(path, "rb") as handle:
            head = handle.read(65536)
    except OSError as exc:
        raise Pn2plcError(f"cannot read net file: {exc.strerror or exc}", file=str(path)) from None
    head = re.sub(rb"<!--.*?-->", b"", head, flags=re.S)
    match = _ROOT.search(head)
    return bool(match) and match.group(1).lower() == b"pnml"
