"""The shipped IEC library (``library/**/*.st``) in the IEC model.

The files are read by the runtime's own ST parser (:mod:`pn2plc.iec.from_st`), so
what the generator ships is exactly what the runtime and a PLC compile. A file
that does not parse, or declares what the model cannot hold, is a located
error naming its file, line and column.
"""

from __future__ import annotations

from functools import lru_cache

from pn2plc import iec
from pn2plc.errors import Pn2plcError
from pn2plc.iec.from_st import read_declarations_file
from pn2plc.resources import library_dir


@lru_cache(maxsize=None)
def net_runtime() -> tuple:
    """(data types, POUs) of the net runtime used by the oop style, in dependency order."""
    folder = library_dir() / "net"
    types, pous = [], []
    for name in ("ARC", "LINK", "PLACE", "TRANSITION"):
        for item in read_declarations_file(folder / f"{name}.st"):
            (pous if isinstance(item, iec.Pou) else types).append(item)
    return tuple(types), tuple(pous)


@lru_cache(maxsize=None)
def fb_catalog() -> dict:
    """FB types shipped under library/ (any folder): upper-case name -> {inputs, outputs, pou}.

    Every file must parse: one that does not is a bug of the shipped library
    (RuntimeError, never its types silently treated as external)."""
    catalog = {}
    root = library_dir()
    for path in sorted(root.rglob("*.st")):
        try:
            items = read_declarations_file(path)
        except Pn2plcError as error:
            raise RuntimeError(f"the shipped FB library is broken: {error}") from error
        for item in items:
            if isinstance(item, iec.Pou):
                ins = [v.name for vl in item.var_lists if vl.kind == "VAR_INPUT" for v in vl.variables]
                outs = [v.name for vl in item.var_lists if vl.kind == "VAR_OUTPUT" for v in vl.variables]
                catalog[item.name.upper()] = {"inputs": ins, "outputs": outs, "pou": item,
                                              "path": str(path.relative_to(root)), "items": tuple(items)}
    return catalog


def units_for(types) -> tuple[tuple, tuple]:
    """(data types, POUs) to ship for the FB types in ``types``: the files that declare
    them, and recursively their base FBs (EXTENDS), each unit once, dependencies first."""
    catalog = fb_catalog()
    data_types, pous, seen_files = [], [], set()

    def add(type_name: str):
        entry = catalog.get(type_name.upper())
        if entry is None or entry["path"] in seen_files:
            return
        seen_files.add(entry["path"])
        if entry["pou"].extends:
            add(entry["pou"].extends)
        for item in entry["items"]:
            (pous if isinstance(item, iec.Pou) else data_types).append(item)

    for name in types:
        add(name)
    return tuple(data_types), tuple(pous)
